import type { Messages } from '../messages';

export const handout: Messages['handout'] = {
  noSuchTitle: '没有这份讲义 · Kinelab',
  oneTitle: (title) => `讲义：${title} · Kinelab`,
  allTitle: '讲义：全部课程 · Kinelab',
  cannotDraw: (message) => `讲义无法绘制这些课程：${message}`,
  drawing: (drawn, total) => `正在绘制静态图：${drawn} / ${total}……`,
  ready: (total) => `共 ${total} 步，可以打印。`,
  print: '打印',
  printTitle: '打印讲义（A4）',
  allLessons: '全部课程',
  backToLesson: '回到课程',
  everyLesson: '全部课程的讲义',
  formula: '这一步的公式',
  still: (n, title) => `第 ${n} 步的场景：${title}`,
  stepFallback: (n) => `第 ${n} 步`,
  open: '打开',
  // The source's line is English ("GAMES-105 lecture 3, forward kinematics"): its lecture number is what a reader
  // needs, the topic is the lesson's title above it.
  lecture: (text) => text.replace(/^GAMES-105 lecture (\d+)\b.*$/, 'GAMES-105 第 $1 讲'),
};
