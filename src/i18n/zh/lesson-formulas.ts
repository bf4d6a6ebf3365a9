import type { Messages } from '../messages';

const units: Readonly<Record<string, string>> = {
  iteration: '次迭代',
  jacobian: '次雅可比求值',
  function: '次函数求值',
};

export const lessonFormulas: Messages['lesson']['formulas'] = {
  rootToLeaf: '从根到叶：每个关节由其父关节得到',
  fkStartExplain: '姿态 θ 已给定；正向运动学从根关节开始，由它算出每个关节的朝向 Q 和位置 p。',
  fkRoot: (j, name) => `关节 ${j}，${name}：根关节`,
  fkJoint: (j, name, k, parent) => `关节 ${j}，${name}；它的父关节是关节 ${k}，${parent}`,
  fkRootExplain: '根关节的父坐标系是世界坐标系：它的朝向就是它自己的旋转。',
  fkJointExplain:
    '父关节的朝向把骨骼转到世界坐标轴上；再加上父关节的位置，就得到这个关节的位置。朝向的复合是父关节在左。',
  leafStart: (name) => `从叶到根：${name} 坐标系中的点 x₀`,
  leafStartExplain: '从点所在关节自己的坐标系出发，每个关节向上移一个坐标系，直到根关节。',
  leafStep: (j, name, into) => `关节 ${j}，${name}：变换到${into === null ? '世界坐标系' : ` ${into} 的坐标系`}`,
  leafStepExplain: '每一步先用该关节自己的旋转转动这个点，再加上通向它的骨骼：此时点已在父关节的坐标系中。',
  outsideReach: '目标在可达范围之外：不可达。',
  insideHole: '目标在内部空洞之中：不可达。',
  inBand: '目标在可达的环带内。',
  finiteDifferences: (mode, h) => `有限差分，${mode}，h = ${h}`,
  autodiff: '自动微分',
  geometric: '几何法',
  jacobianAt: (iteration, method) => `第 ${iteration} 次迭代开始时的雅可比矩阵（${method}）`,
  geometricExplain: '每一列表示某个关节每转 1 弧度时末端移动得多快：对铰链关节，就是转轴 a 叉乘从关节到末端的力臂。',
  fdExplain: '有限差分：把一个自由度改变一个小量 h，重新做一次 FK，再把末端的变化除以 h。',
  adExplain: '自动微分：在对偶数上运行一次 FK，就能精确得到每一列。',
  raceAfter: (x, align) => `赛跑：每种方法各完成 ${x} ${units[align] ?? align}之后`,
  raceRanking: (ranking, align) =>
    `排名：${ranking}（先列收敛的，按收敛所需的${(units[align] ?? align).replace(/^次/, '')}次数；其余按最终误差）。`,
  raceExplain: '每种方法都从同一姿态出发、追同一个目标；光标处每种方法所做的工作量相同。',
  batchStart: (count) => `一批 ${count} 个随机的可达目标`,
  batchAfter: (k, count) => `${count} 个目标中的前 ${k} 个之后`,
  batchExplain: '每种方法都从同一初始姿态求解每个目标；累计成功率统计到目前为止收敛的求解次数。',
  clipExplain: 'MOTION 段的每一帧是一个姿态 θ：角色由该行的正向运动学画出。',
  newtonExplain: '牛顿法用真正的黑塞矩阵最小化 F 的二次模型；高斯-牛顿法只保留 JᵀJ，即只需要一阶导数的那一部分。',
  trustRegionExplain:
    '信赖域形式在区域 ‖DΔθ‖ ≤ μ 内最小化线性模型；它的 λ 是使阻尼步恰好到达边界的那个值。增益比 ρ 随后增大或缩小 μ。',
};
