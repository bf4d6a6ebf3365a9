import type { Messages } from '../messages';

export const basin: Messages['basin'] = {
  cancel: '取消',
  mapSolver: (map) => `第 ${map} 张图的求解器`,
  clickCell: '点击一个起始姿态，在演练场中打开它',
  axis: (dof) => `起始 ${dof}`,
  mapLabel: (method) => `${method}：从每个起始姿态出发收敛所需的迭代次数`,
  computing: '计算中…',
  done: (pct, fails, seconds) => `${pct} % 收敛${fails ? ` · ${fails}` : ''} · ${seconds} s`,
  failCount: (status, count) => `${status} ${count}`,
  cancelled: '已取消',
  legendScale: (top) => `收敛所需迭代次数，对数刻度：0 … ${top}（越深越快）`,
  badSolver: (key, v) => `链接：${key}=${v} 必须是 ccd、gd、gn、lm 之一`,
  badRes: (res) => `链接：res=${res} 必须是 [2, 400] 内的整数`,
  badMaxIterations: (v) => `链接：maxIterations=${v} 必须是正整数`,
};
