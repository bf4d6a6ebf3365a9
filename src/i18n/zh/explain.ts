import type { Messages } from '../messages';
import { analysis } from './analysis';
import { explainTex } from './explain-tex';

// One name per status and method on every view: the analysis area's.
const status = analysis.statuses;
const methods = analysis.methods;
const joints = {
  base: '基座',
  root: '根关节',
  shoulder: '肩关节',
  elbow: '肘关节',
  wrist: '腕关节',
  hand: '手',
  finger: '手指',
  tip: '末端',
  end: '末端',
  hip: '髋关节',
  knee: '膝关节',
  ankle: '踝关节',
  foot: '脚',
  toe: '脚趾',
  neck: '颈',
  head: '头',
};

/** A joint's kind (JointKind), as `{{ jointKind }}` shows it. */
const jointKinds = {
  fixed: '固定关节',
  hinge: '铰链关节',
  ball: '球关节',
  free: '六自由度关节',
  stretch: '可伸缩关节',
  custom: '自定义关节',
};

export const explain: Messages['explain'] = {
  tex: explainTex,
  rendererFailed: (message) => `公式渲染器无法加载：${message}`,
  // The common reason, a converged solve's, in Chinese; any other stays the solver's words, quoted as they are.
  reason: (text) =>
    text.replace(/^error (\S+) ≤ tolerance(?: (\S+))?$/, (_m, e: string, tol?: string) =>
      tol ? `误差 ${e} ≤ 容差 ${tol}` : `误差 ${e} ≤ 容差`,
    ),
  yes: '是',
  no: '否',
  status,
  methods,
  methodsInText: {
    'two-joint': '两关节解析 IK',
    ccd: 'CCD',
    gd: '梯度下降',
    gn: '高斯-牛顿法',
    lm: '列文伯格-马夸尔特法',
  },
  eventNames: {
    ccd: '关节',
    lm: '试探',
    gd: '求值',
    gn: '求值',
    'two-joint': '阶段',
  },
  event: '事件',
  joints,
  liveWords: { ...status, ...methods, ...joints, ...jointKinds },
  numberedJoint: (n) => `关节 ${n}`,
  startPose: '初始姿态 θ₀',
  end: '结束',
  joint: (j) => j,
  trial: (accepted) => `试探${accepted ? '被接受' : '被拒绝'}`,
  lineSearch: (alpha) => `线搜索 α = ${alpha}`,
  phase: (phase) => `${phase}阶段`,
  phases: { align: '对齐', bend: '弯曲', twist: '扭转' },
  orders: { 'leaf-to-root': '从叶到根', 'root-to-leaf': '从根到叶' },
  eventTypes: { 'gd-iteration': '梯度下降步', 'gn-iteration': '高斯-牛顿步' },
  iterations: (n) => `${n} 次迭代`,
  startExplain: (method, event) => `初始姿态 θ₀。${method}求解从这里开始；向前单步（→）查看它的第一个${event}。`,
  startRow: '初始姿态 θ₀',
  endExplain: (status, reason, iterations) => `求解结束：${status}${reason ? `（${reason}）` : ''}，共 ${iterations}。`,
  endRow: (status, iterations) => `结果：${iterations}后${status}`,
  ccdExplain: (order, joint) =>
    `CCD 每次只转动一个关节（${order}）：${joint}绕其转轴 a 旋转，使指向末端的向量 e 对准指向目标的向量 t。`,
  ccdRow: (iteration, joint, clamped) => `第 ${iteration} 次迭代，${joint}${clamped ? '（停在限位）' : ''}`,
  twoJointRow: (phase, joint) => `两关节 IK，${phase}阶段：${joint}`,
  twoJointBend: '第 1 步：弯曲中间关节，使基座到末端的距离等于基座到目标的距离（余弦定理）。',
  twoJointAlign: '第 2 步：转动基座关节，使基座到末端的连线指向目标。',
  twoJointTwist: '第 3 步：绕基座到目标的连线扭转，把肘部转向极向量；末端不动。',
  lineSearchExplain: '线搜索：沿 −g 试探步长 α，只有 F 下降得足够多（Armijo 条件）时才接受；否则缩小 α 再试。',
  lineSearchRow: (iteration, evaluation, accepted) =>
    `第 ${iteration} 次迭代，第 ${evaluation} 次求值：${accepted ? '接受' : '拒绝'}`,
  iterationRow: (iteration, label) => `第 ${iteration} 次迭代：${label}`,
  gdExplain:
    '梯度下降沿 F = ½‖r‖² 的梯度 g = Jᵀr 的反方向走一步，按 α 缩放：计算便宜，但在狭长的谷中收敛慢、来回振荡。',
  gnRightExplain: '自由度多于残差的高斯-牛顿法：右伪逆给出使线性化残差为零的最小步长。J 接近奇异时，步长会急剧变大。',
  gnLeftExplain: '高斯-牛顿法用左伪逆精确求解线性化问题。J 接近奇异时，步长会急剧变大。',
  lmExplain:
    '列文伯格-马夸尔特法用 λ 对高斯-牛顿步加阻尼。增益比 ρ（F 的实际下降量与预测下降量之比）足够大时接受这次试探，' +
    'λ 随之减小；否则 λ 增大，重新试探。',
  conditioningRow: '当前姿态下 J 的条件数',
  jZero: '这里 J 为零：没有关节能移动末端。',
  jLostRank:
    'J 已降秩：末端完全无法沿椭球的扁平轴移动，因此 (JᵀJ)⁻¹ 不存在。高斯-牛顿步在这里没有定义；LM 的 λ 让它保持有限。',
  nearlySingular: (step) =>
    `接近奇异（手臂接近伸直或折叠）：沿椭球短轴的残差需要 1/σ_min ≈ ${step} rad/m 的关节步长。` +
    '高斯-牛顿法照走并冲过头；LM 的阻尼 λ 限制了它。',
  wellConditioned: (gnSafe) =>
    `条件良好：末端在各个方向上移动得差不多容易${gnSafe ? '，所以这里高斯-牛顿步是安全的' : ''}。`,
  fkJointRow: (i, name, parent, parentName) =>
    `关节 ${i}（${name}）${parent !== null ? `，父关节 ${parent}（${parentName}）` : '，根关节'}`,
  sliderChanged: (dof, i) => `滑块改变了 ${dof}：只有 R_${i} 变了，随之变化的是这个关节及其下所有关节的 Q 和 p。`,
  pickJoint: '拖动滑块（或点击表格的一行）来选择一个关节。',
  ballJointRow: (name, product) => `${name}（球关节）：R = ${product}，其转轴在世界坐标系中`,
  trustRegionRow: (iteration, accepted) =>
    `第 ${iteration} 次迭代：试探${accepted ? '被接受' : '被拒绝'}（信赖域形式）`,
  newtonRow: '在当前姿态对 F(θ) = ½‖r‖² 用牛顿法',
  newtonMin1: '这里 ∇²F > 0：牛顿法的模型有极小值。',
  newtonNoMin1: '这里 ∇²F ≤ 0：牛顿法的模型没有极小值。',
  newtonLarge: 'JᵀJ 在任何姿态下都是半正定的；∇²F 则不一定。',
  newtonIndefinite: (det) =>
    `这里 ∇²F 不定（det = ${det} < 0）：牛顿法的模型是鞍点而非极小值，而 JᵀJ 在任何姿态下都是半正定的。`,
  newtonDefinite: '这里 ∇²F 正定：牛顿法的模型有极小值，JᵀJ 的模型也有。',
  newtonNotDefinite: (det) => `这里 ∇²F 不是正定的（det = ${det}）：牛顿法的模型没有极小值。`,
  gaussNewtonDrops: (error) =>
    '高斯-牛顿法舍去 Σ r_k ∇²r_k：它不需要二阶导数，JᵀJ 永远不会不定，' +
    `而舍去的项随残差减小（这里 ‖r‖ = ${error}），在精确解处为零。`,
};
