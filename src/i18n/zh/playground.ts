import type { Messages } from '../messages';
import { thenChinese } from './latin-space';
import { playgroundLinks } from './playground-links';
import { playgroundEditors } from './playground-editors';
import { playgroundJacobians } from './playground-jacobians';

export const playground: Messages['playground'] = {
  chains: {
    arm2: '平面机械臂，2 节',
    arm3: '平面机械臂，3 节',
    arm4: '平面机械臂，4 节，带限位（±120°）',
    ball3: '空间关节链，3 个球关节',
    chain20: '空间关节链，20 个铰链关节',
  },
  customChain: (bones) => `自定义关节链，${bones} 根骨骼`,
  overlays: {
    frames: '局部坐标系（RGB 轴）',
    'hinge-axes': '铰链轴与限位',
    workspace: '可达工作空间',
    jacobian: 'J 的各列',
    residual: '残差 r',
    ghost: '虚影：Δθ 的另一端',
    manipulability: '可操作度椭球（J Jᵀ）',
    labels: '关节名称',
  },
  stage: '3D 视图',
  mode: '模式',
  modeIk: 'IK：拖动目标点',
  modeIkTitle: '逆向运动学：拖动目标点，求解器随之求解',
  modeFk: 'FK：设置关节',
  modeFkTitle: '正向运动学：每个关节一个滑块',
  plots: '曲线图',
  joints: '关节',
  explainFk: '正向运动学做了什么',
  explainIk: '求解器做了什么',
  keyhintFk: '拖动右侧的关节滑块。拖动空白处可旋转视角。',
  keyhintPlanar: '先点击视图，再用方向键移动目标点。拖动空白处可旋转视角。',
  keyhintSpatial: '先点击视图，再用方向键移动目标点（PageUp/PageDown：z）。拖动空白处可旋转视角。',
  fkExplain:
    '正向运动学从根到叶逐个计算：每个关节的朝向是父关节的朝向再转过该关节自身的旋转；' +
    '每个关节的位置是父关节的位置加上父关节的骨骼（转到世界坐标系中）。',
  noTrace: '尚未记录求解过程。',
  error: (e) => `误差 ${e}`,
  orientationError: (a) => `朝向误差 ${a} rad`,
  iterationOf: (i, n) => `第 ${i} / ${n} 次迭代`,
  drag: (error, n) => `拖动中 · ${error}，本帧 ${n} 次迭代`,
  fkAt: (x, y, z) => `FK · 末端位于 (${x}, ${y}, ${z})`,
  noTraceShort: '无求解记录',
  event: '事件',
  couldNotSolve: (m) => `无法求解：${m}`,
  chainFallback: (error, id) => `${error}；改为显示 ${id}`,
  solverCannot: (label, reason) => thenChinese(label, `无法求解这个问题：${reason}`),
  legend: {
    effector: '末端执行器 f(θ)',
    target: '目标点 x̃',
    residual: '−r = x̃ − f(θ)',
    columns: 'J 的各列',
    ghost: '虚影：步长 Δθ 的另一端',
    ccdE: 'e：关节 → 末端',
    ccdT: 't：关节 → 目标点',
    ellipsoid: (step) => `椭球：f + JΔθ（‖Δθ‖ ≤ ${step} rad）`,
    reachable: '可达环带',
    unreachable: '不可达（外侧与内部空洞）；未考虑关节限位',
  },
  rotate: '旋转目标（R）',
  rotateTitle: 'R：操纵器改为旋转目标点（改变其朝向），而不是移动它',
  rotateOn: '旋转模式：拖动操纵器的圆环来旋转目标朝向（按 R：改为移动目标点）。',
  rotateOff: '移动模式：拖动操纵器来移动目标点（按 R：改为旋转）。',
  positionOnly: { ccd: 'CCD', 'two-joint': '两关节解析 IK' },
  cannotAim: (who) => thenChinese(who, '无法对准朝向：请选择梯度下降、高斯-牛顿法或 LM'),
  clearOrientation: '清除朝向',
  cannotAimExplain:
    'CCD 每次转动一个关节，把末端点移到目标点上；两关节解析 IK 用余弦定理确定一个点的位置：' +
    '两者都没有可以减小的旋转残差。梯度下降、高斯-牛顿法和 LM 把旋转残差 ω = log(Q Q̃ᵀ) ' +
    '叠在 r 的位置行之下，因此 J 有六行。',
  pinvForms: { left: '左伪逆', right: '右伪逆', 'truncated-svd': '截断 SVD' },
  pinvFallback: (reason) => `高斯-牛顿法：${reason}，因此这一步改用截断 SVD 伪逆（舍去 σ 极小的方向）。`,
  pinvSingular: '高斯-牛顿法遇到奇异的 J：这一步使用了截断 SVD 伪逆（舍去 σ 极小的方向）。',
  thetaLabel: 'θ 空间',
  thetaHeading: 'θ 空间：F(θ) = ½‖f(θ) − x̃‖²',
  thetaSliceOne: (name) =>
    `过起始姿态 θ₀ 的一个切片：${name} 固定在 θ₀，所以它一动，路径就会离开切片。点击：从那里开始。`,
  thetaSliceMany: (count) =>
    `过起始姿态 θ₀ 的一个切片：其余 ${count} 个自由度固定在 θ₀，所以它们一动，路径就会离开切片。点击：从那里开始。`,
  thetaWhole: '这条机械臂的完整地形图，记录下的求解过程画成路径。点击：从那里开始。',
  thetaCouldNotLoad: (m) => `θ 空间面板无法加载：${m}`,
  plotGn: (step, cond) => `高斯-牛顿法：每次迭代的步长 ${step} 与 ${cond}（对数）`,
  plotGd: (step, alpha) => `梯度下降：每次迭代的步长 ${step} 及其学习率 ${alpha}（对数）`,
  plotCcd: (phi) => `CCD：每个关节的转角 ${phi}，单位为度（对数）`,
  plotTwoJoint: '两关节 IK 是解析解：一次迭代分三个阶段（弯曲、对准、扭转），没有步长可画。可以按阶段单步查看。',
  links: playgroundLinks,
  editors: playgroundEditors,
  jacobians: playgroundJacobians,
};
