import type { Messages } from '../messages';

export const analysis: Messages['analysis'] = {
  methods: {
    'two-joint': '两关节解析 IK',
    ccd: '循环坐标下降（CCD）',
    gd: '梯度下降',
    gn: '高斯-牛顿法',
    lm: '列文伯格-马夸尔特法（LM）',
  },
  methodsShort: { ccd: 'CCD', gd: '梯度下降', gn: '高斯-牛顿', lm: 'LM', 'two-joint': '两关节' },
  statuses: {
    running: '求解中',
    converged: '已收敛',
    stalled: '停滞',
    diverged: '发散',
    'max-iterations': '达到迭代上限',
    unreachable: '不可达',
  },
  listSeparator: '、',
  measures: { iteration: '迭代次数', jacobian: '雅可比矩阵求值次数', function: '函数求值次数' },
  notNumbers: (key, raw) => `链接：${key}=${raw} 必须是用逗号分隔的数字`,
  countNumbers: (key, raw, count, got) => `链接：${key}=${raw} 需要 ${count} 个数字，实际为 ${got} 个`,
  workerError: (message) => `分析线程出错：${message}`,
  workerFailed: (message) => `分析线程失败：${message}`,
  workerNoStart: '无法启动',
};
