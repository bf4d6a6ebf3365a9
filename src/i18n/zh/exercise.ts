import type { Messages } from '../messages';
import { caseNameZh } from './exercise-cases';

/** The names the exercises give an entry of a list, in Chinese (joint names from files stay as they are). */
function entryNameZh(name: string): string {
  let m = /^J column (\d+)$/.exec(name);
  if (m) return `J 的第 ${m[1]} 列`;
  m = /^(.+), frame (\d+)$/.exec(name);
  if (m) return `${m[1]}（第 ${m[2]} 帧）`;
  m = /^(.+) of joint (\d+)$/.exec(name);
  if (m) return `关节 ${m[2]} 的 ${m[1]}`;
  m = /^(.+) of (\S+)$/.exec(name);
  if (m) return `${m[2]} 的 ${m[1]}`;
  return name;
}

export const exercise: Messages['exercise'] = {
  list: {
    heading: '练习',
    intro: '亲手写出课上的代码：每个练习都会用固定用例和随机用例检查你的函数。',
  },
  notFound: '没有这个练习',
  noSuch: (id, ids) => `没有名为 “${id}” 的练习。现有的练习：${ids}。`,
  crumbsAll: '练习',
  fromLesson: ' · 来自',
  lessonLink: (lesson) => `课程 “${lesson}”`,
  hints: '提示',
  showHint: (k, n) => `显示提示（第 ${k} 条，共 ${n} 条）`,
  noMoreHints: '没有更多提示了',
  toolbar: '你的代码',
  check: '检查',
  reset: '恢复初始代码',
  download: '下载',
  upload: '上传…',
  uploadLabel: '上传一个 .js 文件',
  resetDone: '已恢复为初始代码（按 Ctrl-Z 可以找回你的代码）。',
  unreadable: (file, message) => `${file}：无法读取（${message}）`,
  loadingEditor: '正在加载编辑器…',
  editorLabel: (id) => `你的代码：${id}.js`,
  editorFailed: (message) => `编辑器无法加载：${message}`,
  pressCheck: '按“检查”，在每个用例上运行你的函数。',
  sandboxTitle: '练习的沙箱',
  keys:
    '编辑器中的按键：Tab 和 Shift-Tab 缩进；要用键盘离开编辑器，先按 Escape，再按 Tab。' +
    'Ctrl-Enter（⌘-Enter）检查。Ctrl-Z 撤销，Ctrl-F 查找，Ctrl-/ 注释一行。',
  scene: {
    caseLabel: (name) => `用例 “${name}”：`,
    reference: '参考答案',
    yours: '你的结果',
    and: '，',
    asGhost: '以半透明叠在上面。',
    noChain: '（你的函数没有返回可以画出的关节链）',
  },
  result: {
    checking: (n) => `正在检查 ${n} 个用例…`,
    couldNotRun: (message) => `检查无法运行：${message}`,
    passed: (n) => `通过：全部 ${n} 个用例都通过了。`,
    failed: (k, n) => `未通过：${n} 个用例中有 ${k} 个失败。`,
    firstFailureOf: (name) => `第一个错误，用例 “${name}”：`,
    firstFailure: '第一个错误：',
    everyCase: '全部用例',
    casePassed: '通过',
    caseFailed: '失败',
  },
  failure: {
    difference: (label, expected, got) => `${label}：应为 ${expected}，实际为 ${got}`,
    row: (name, row) => `${name} 第 ${row} 行`,
    entryName: entryNameZh,
    listOf: (n) => `含 ${n} 项的列表`,
    entries: (n) => `${n} 项`,
    rowMajor: '按行排列的 9 个数',
    objectWith: (key) => `含 ${key} 的对象`,
    anObject: '一个对象',
    nothing: '无',
    atLine: (line, column, message) => `第 ${line} 行${column ? `第 ${column} 列` : ''}：${message}`,
    timeout: (seconds) => `${seconds} s 后被停止：函数没有返回（是死循环吗？）`,
    noResult: '没有结果',
    other: (message) => `出错：${message}`,
  },
  caseName: caseNameZh,
  links: {
    ofLesson: '本课程的练习',
    one: '练习',
    numbered: (k) => `练习 ${k}`,
    titled: (title) => `练习：${title}`,
  },
};
