import type { Messages } from '../messages';

export const playgroundJacobians: Messages['playground']['jacobians'] = {
  folder: '雅可比矩阵',
  compareToggle: '用三种方法计算 J 并比较',
  nullToggle: '零空间',
  objectives: { off: '关闭', rest: '静止姿态 θ = 0', limits: '与关节限位的距离' },
  compareLabel: '三种雅可比矩阵的比较',
  compareIntro:
    '在屏幕上的姿态处用三种方法求 J：几何法 a × (x − p)、以步长 h 对 f(θ) 做有限差分、' +
    '前向模式自动微分（对偶数）。自动微分与几何法的 J 只差舍入误差；有限差分则带有它自身的误差。',
  fdStep: '步长 h ',
  fdStepSlider: '有限差分步长 h（对数刻度）',
  fdModes: { central: '中心差分（h²）', forward: '前向差分（h）' },
  fdDifference: '差分方式',
  columns: {
    entry: 'J 的行与列',
    geometric: '几何法 J：a × (x − p)',
    fd: '步长为 h 的有限差分',
    ad: '自动微分（对偶数）',
    geomMinusFd: '几何法 − 有限差分',
    geomMinusAd: '几何法 − 自动微分',
  },
  entry: '元素',
  tableBox: 'J 的元素，可滚动',
  heading: '三种方法求 J',
  noPose: '拖动目标点时没有可求导的姿态。',
  planarRows: ' · 未显示 z 行（三者均为 0：平面关节链）',
  fdNames: { central: '中心差分', forward: '前向差分' },
  slopes: (mode, trunc, best, round) =>
    `${mode}：在最佳步长 h* ≈ ${best} 以上误差 ∝ h^${trunc}（截断误差），以下误差 ∝ h^${round}（舍入误差 ε/h）。`,
  plotLabel: (central, forward, h) =>
    `有限差分误差随 h 变化（双对数）：中心差分最佳 h = ${central}，前向差分最佳 h = ${forward}；当前 h = ${h}`,
  plotStep: '步长 h',
  plotCentral: '中心差分',
  plotForward: '前向差分',
  plotThis: '当前 h',
  nullLabel: '零空间',
  objectiveMenu: '次要目标',
  nullSlider: '沿零空间移动',
  objective: '目标 ',
  moveAlong: '沿 (I − J⁺J)∇h 移动 ',
  objectiveText: {
    rest: '保持靠近静止姿态：h(θ) = ½‖θ‖²',
    limits: '远离关节限位：h(θ) = 1/(2n) Σ ((θ − c)/range)²',
  },
  nullNoPose: '拖动目标点时没有姿态。',
  noNullSpace: (n, task) =>
    `没有零空间：${n} 个关节对应 ${task} 行的任务，J 的秩为 ${n}，J⁺J = I，所以 (I − J⁺J) = 0。` +
    '任何关节运动都会移动手的位置。',
  flat: (nullity) => `dim null(J) = ${nullity}，但这条关节链没有关节限位：h 处处为 0。`,
  nullSteps: (nullity, objective) =>
    `dim null(J) = n − rank J = ${nullity}。每一步 Δθ = −α(I − J⁺J)∇h，然后 θ ← θ + J⁺(x̃ − f(θ)) ` +
    `把手拉回原处；每一步都重新线性化 J。目标：${objective}。`,
  nullReadout: (k, steps, h, h0, drift, worst) =>
    `第 ${k} / ${steps} 步：h = ${h}（起始 ${h0}）；手的漂移 ‖f(θ) − x̃‖ = ${drift} m（迄今最大 ${worst} m）`,
};
