import type { Messages } from '../messages';

export const app: Messages['app'] = {
  views: '视图',
  copyLink: '复制链接',
  copyLinkTitle: '复制一个能原样重新打开此视图的链接',
  linkCopied: '链接已复制：打开它会回到这个视图。',
  language: '语言',
  languageFailed: (message) => `无法加载另一种语言的文字（${message}）；页面保持不变。`,
  languageTitle: '切换 Kinelab 的显示语言；当前步骤和视图保持不变',
  routes: {
    home: { label: '首页', title: 'Kinelab' },
    playground: { label: '演练场', title: '演练场 · Kinelab' },
    motion: { label: '动作', title: '动作 · Kinelab' },
    race: { label: '赛跑', title: '赛跑 · Kinelab' },
    'theta-space': { label: 'θ 空间', title: 'θ 空间 · Kinelab' },
    basin: { label: '收敛域', title: '收敛域 · Kinelab' },
    lesson: { label: '课程', title: '课程 · Kinelab' },
    exercise: { label: '练习', title: '练习 · Kinelab' },
    handout: { label: '讲义', title: '讲义 · Kinelab' },
    notation: { label: '符号表', title: '符号表 · Kinelab' },
  },
  notFoundTitle: '未找到 · Kinelab',
  notFound: '没有这个页面',
  noView: (path) => `Kinelab 没有 “#/${path}” 这个视图。现有的视图：`,
  viewFailed: (name) => `${name} 视图无法启动`,
  noMotionView: (bvh) => `此版本没有可以打开 ${bvh} 的动作视图。`,
  openedInMotion: (file) => `已在动作视图中打开 ${file}：任何视图里的 ?bvh= 链接都会在那里打开它的文件。`,
};
