import type { Messages } from '../messages';

export const a11y: Messages['a11y'] = {
  noTrace: '没有轨迹',
  start: '开始',
  endOfSolve: '求解结束',
  joint: (index) => `关节 ${index}`,
  jointNamed: (name) => name,
  iteration: (n) => `第 ${n} 次迭代`,
  angle: (deg) => `角度 ${deg}°`,
  error: (e) => `误差 ${e}`,
  accepted: '这一步被接受',
  rejected: '这一步被拒绝',
  position: (p) => `位置 ${p}`,
  line: (head, bits, index, last) => `${head}${bits.length ? `：${bits.join('，')}` : ''}（事件 ${index} / ${last}）`,
};
