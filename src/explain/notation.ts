/**
 * The lecture's notation beside the lessons' (#/notation): which symbol means what,
 * how the lessons and the code write it, where a lesson introduces it; and the places
 * where the lecture's printed formula is wrong, with the correct form and the lesson
 * step that shows or checks it. Both are plain data so that they can grow: add an
 * entry where a lesson notes a difference, its words in every language (tests/explain/notation.test.ts
 * checks that every TeX typesets, that each language's words keep the English's symbols, and that
 * every lesson and step named exists).
 */

import type { Language } from '../i18n';

/** A text in every language of the page; the TeX beside it is one, the same in all. */
export type Words = Readonly<Record<Language, string>>;

/** A lesson, or one step of it by its id, where an entry is shown or checked. */
export interface LessonRef {
  readonly lesson: string;
  readonly step?: string;
}

export interface NotationEntry {
  /** The lecture's symbol, TeX. */
  readonly lecture: string;
  /** How the lessons write it (TeX): the same as the lecture unless they differ. */
  readonly lessons: string;
  readonly meaning: Words;
  /** The name in src/kinematics and src/solvers. */
  readonly code?: string;
  /** Where a lesson introduces or uses it. */
  readonly seeIn: readonly LessonRef[];
  /** What a reader should watch for: a second meaning, another letter in one place. */
  readonly note?: Words;
}

export interface LectureCorrection {
  readonly id: string;
  /** What the formula is about. */
  readonly topic: Words;
  /** Where in the lecture. */
  readonly where: Words;
  /** What the lecture prints (TeX), or null while it is not transcribed here. */
  readonly printed: string | null;
  /** The correct form (TeX). */
  readonly correct: string;
  /** Why the printed form is wrong, or what to look for in a copy of the slides. */
  readonly why: Words;
  readonly seeIn: readonly LessonRef[];
}

export const NOTATION: readonly NotationEntry[] = [
  {
    lecture: 'R_i',
    lessons: 'R_i',
    meaning: {
      en: "rotation of joint i relative to its parent (local): what the joint's angle sets",
      zh: '关节 i 相对父关节的旋转（局部）：由关节角决定',
    },
    code: 'R',
    seeIn: [{ lesson: 'fk-chain' }, { lesson: 'rotations-orientations', step: 'recover' }],
  },
  {
    lecture: 'Q_i',
    lessons: 'Q_i',
    meaning: {
      en: 'orientation of joint i in the world, Qᵢ = Qᵢ₋₁ Rᵢ',
      zh: '关节 i 在世界坐标系中的朝向，Qᵢ = Qᵢ₋₁ Rᵢ',
    },
    code: 'Q',
    seeIn: [{ lesson: 'fk-chain' }, { lesson: 'rotations-orientations' }],
  },
  {
    lecture: 'l_i',
    lessons: 'l_i',
    meaning: {
      en: "the bone from joint i to joint i+1, in joint i's own frame",
      zh: '从关节 i 到关节 i+1 的骨骼，在关节 i 自己的坐标系中',
    },
    code: 'l',
    note: {
      en: 'In the code a tree keeps it as each joint’s offset.',
      zh: '代码中的树把它存为每个关节的偏移（offset）。',
    },
    seeIn: [{ lesson: 'fk-chain' }, { lesson: 'character-tree' }],
  },
  {
    lecture: 'p_i',
    lessons: 'p_i',
    meaning: {
      en: 'position of joint i in the world, pᵢ₊₁ = pᵢ + Qᵢ lᵢ',
      zh: '关节 i 在世界坐标系中的位置，pᵢ₊₁ = pᵢ + Qᵢ lᵢ',
    },
    code: 'p',
    seeIn: [{ lesson: 'fk-chain' }, { lesson: 'fk-leaf-to-root' }],
  },
  {
    lecture: '\\theta,\\ \\Delta\\theta',
    lessons: '\\theta,\\ \\Delta\\theta',
    meaning: {
      en: "the pose's parameters (every joint's angles) and a solver's step in them",
      zh: '姿态参数（所有关节的角度），以及求解器在其中走的一步',
    },
    code: 'theta, dTheta',
    seeIn: [{ lesson: 'gradient-descent' }, { lesson: 'gauss-newton' }],
  },
  {
    lecture: 'f(\\theta)',
    lessons: 'f(\\theta),\\ x',
    meaning: {
      en: 'the end effector’s position at the pose θ (forward kinematics)',
      zh: '姿态 θ 下末端执行器的位置（正向运动学）',
    },
    code: 'f',
    seeIn: [{ lesson: 'ccd' }, { lesson: 'jacobians' }],
    note: {
      en: 'CCD and the Jacobian lesson write the effector’s position x where the solver lessons write f(θ).',
      zh: 'CCD 和雅可比矩阵的课程把末端位置写作 x，求解器的课程则写作 f(θ)。',
    },
  },
  {
    lecture: '\\tilde{x}',
    lessons: '\\tilde{x}',
    meaning: { en: 'the target the effector should reach', zh: '末端应当到达的目标点' },
    code: 'target',
    seeIn: [{ lesson: 'two-joint' }, { lesson: 'ccd' }],
  },
  {
    lecture: 'F(\\theta)',
    lessons: 'F(\\theta) = \\tfrac12 \\lVert f(\\theta) - \\tilde{x} \\rVert^2',
    meaning: { en: 'the objective every iterative solver lowers', zh: '每个迭代求解器都在减小的目标函数' },
    seeIn: [{ lesson: 'gradient-descent' }, { lesson: 'gauss-newton' }],
  },
  {
    lecture: 'r',
    lessons: 'r = f(\\theta) - \\tilde{x}',
    meaning: { en: 'the residual: from the target to the effector', zh: '残差：从目标点指向末端' },
    seeIn: [{ lesson: 'gradient-descent' }, { lesson: 'gauss-newton' }, { lesson: 'levenberg-marquardt' }],
    note: {
      en: 'The Jacobian lesson also writes r for the lever x − pᵢ from a joint to the effector, as in aᵢ × r.',
      zh: '雅可比矩阵的课程也用 r 表示从关节到末端的力臂 x − pᵢ，如 aᵢ × r 中的 r。',
    },
  },
  {
    lecture: 'J',
    lessons: 'J = \\partial f / \\partial \\theta',
    meaning: {
      en: 'the Jacobian, 3m × n for m effectors and n parameters; a column per parameter',
      zh: '雅可比矩阵，m 个末端、n 个参数时为 3m × n；每个参数一列',
    },
    code: 'J',
    seeIn: [{ lesson: 'jacobians' }],
  },
  {
    lecture: 'a_i',
    lessons: 'a_i',
    meaning: {
      en: "joint i's rotation axis in the world; a hinge's column of J is aᵢ × (x − pᵢ)",
      zh: '关节 i 在世界坐标系中的旋转轴；铰链关节在 J 中的列是 aᵢ × (x − pᵢ)',
    },
    seeIn: [
      { lesson: 'jacobians', step: 'geometric' },
      { lesson: 'jacobians', step: 'ball-joint' },
    ],
  },
  {
    lecture: 'a_x,\\ a_y,\\ a_z',
    lessons: 'a_x,\\ a_y,\\ a_z',
    meaning: {
      en: "a ball joint's three axes, each carried by the rotations before it (see the corrections)",
      zh: '球关节的三个轴，每个轴都被它之前的旋转带动（见下方的勘误）',
    },
    seeIn: [{ lesson: 'jacobians', step: 'ball-joint' }],
  },
  {
    lecture: 'e,\\ t',
    lessons: 'e = x - p_i,\\ t = \\tilde{x} - p_i',
    meaning: {
      en: "CCD's effector vector and target vector, from the joint being turned",
      zh: 'CCD 的末端向量和目标向量，都从正在转动的关节出发',
    },
    seeIn: [{ lesson: 'ccd', step: 'first-joint' }],
  },
  {
    lecture: '\\alpha',
    lessons: '\\alpha',
    meaning: {
      en: "gradient descent's step length (fixed, or found by a line search)",
      zh: '梯度下降的步长（固定，或由线搜索确定）',
    },
    code: 'alpha',
    seeIn: [{ lesson: 'gradient-descent', step: 'line-search' }],
  },
  {
    lecture: 'J^{+}',
    lessons: 'J^{+}',
    meaning: {
      en: "the pseudoinverse in Gauss–Newton's step Δθ = −J⁺r: (JᵀJ)⁻¹Jᵀ on a tall J, Jᵀ(JJᵀ)⁻¹ on a wide one",
      zh: '高斯-牛顿法一步 Δθ = −J⁺r 中的伪逆：J 为高矩阵时是 (JᵀJ)⁻¹Jᵀ，为宽矩阵时是 Jᵀ(JJᵀ)⁻¹',
    },
    seeIn: [
      { lesson: 'gauss-newton', step: 'left-pseudoinverse' },
      { lesson: 'gauss-newton', step: 'right-pseudoinverse' },
    ],
  },
  {
    lecture: '\\lambda',
    lessons: '\\lambda',
    meaning: {
      en: 'the Levenberg–Marquardt damping: large is a short gradient step, small is Gauss–Newton',
      zh: '列文伯格-马夸尔特法的阻尼：大时是一小步梯度下降，小时就是高斯-牛顿法',
    },
    code: 'lambda',
    seeIn: [{ lesson: 'levenberg-marquardt', step: 'lambda-shrinks' }],
  },
  {
    lecture: '\\rho',
    lessons: '\\rho',
    meaning: {
      en: 'the gain ratio: the actual decrease of F over the decrease the linear model predicted',
      zh: '增益比：F 的实际下降量与线性模型预测的下降量之比',
    },
    code: 'rho',
    seeIn: [{ lesson: 'levenberg-marquardt', step: 'first-trial' }],
  },
  {
    lecture: '\\mu',
    lessons: '\\mu',
    meaning: {
      en: 'the trust region’s radius: the step must satisfy ‖DΔθ‖ ≤ μ',
      zh: '信赖域的半径：一步必须满足 ‖DΔθ‖ ≤ μ',
    },
    code: 'mu',
    seeIn: [{ lesson: 'levenberg-marquardt', step: 'trust-region' }],
  },
  {
    lecture: 'D',
    lessons: 'D',
    meaning: {
      en: "the scaling of the parameters; Marquardt's D² = diag(JᵀJ)",
      zh: '参数的缩放；马夸尔特缩放取 D² = diag(JᵀJ)',
    },
    code: 'D',
    seeIn: [{ lesson: 'levenberg-marquardt', step: 'marquardt' }],
  },
];

export const LECTURE_CORRECTIONS: readonly LectureCorrection[] = [
  {
    id: 'ball-joint-axes',
    topic: {
      en: "A ball joint's axes for the Jacobian, with Rᵢ = Rₓ R_y R_z",
      zh: '雅可比矩阵中球关节的轴，Rᵢ = Rₓ R_y R_z',
    },
    where: { en: 'Lecture 3, the Jacobian of a ball joint', zh: '第 3 讲，球关节的雅可比矩阵' },
    printed: null,
    correct: 'a_x = Q_{i-1} e_x,\\quad a_y = Q_{i-1} R_x\\, e_y,\\quad a_z = Q_{i-1} R_x R_y\\, e_z',
    why: {
      en:
        'The slide’s rows for a_y and a_z carry the wrong rotations. Each axis is turned by the rotations ' +
        'applied before it in Rₓ R_y R_z, starting from the parent’s frame Qᵢ₋₁: none before x, Rₓ ' +
        'before y, Rₓ R_y before z. With a wrong axis the column a × r no longer matches the measured one.',
      zh:
        '课件中 a_y 和 a_z 两行带的旋转不对。从父关节的坐标系 Qᵢ₋₁ 出发，每个轴都要被 Rₓ R_y R_z 中在它之前的' +
        '旋转转过：x 之前没有旋转，y 之前是 Rₓ，z 之前是 Rₓ R_y。轴错了，a × r 这一列就和数值测得的列对不上。',
    },
    seeIn: [{ lesson: 'jacobians', step: 'ball-joint' }],
  },
  {
    id: 'reachability',
    topic: { en: 'Which targets a two-link arm reaches', zh: '两连杆手臂能到达哪些目标点' },
    where: { en: 'Lecture 3, the reachable workspace (figure 9)', zh: '第 3 讲，可达工作空间（图 9）' },
    printed: null,
    correct: '\\lvert l_0 - l_1 \\rvert \\le \\lVert \\tilde{x} - p_0 \\rVert \\le l_0 + l_1',
    why: {
      en:
        'The printed inequality is wrong. The lower bound needs the absolute value (the shorter bone may ' +
        'come first), and both bounds are included: on the outer sphere only the straight arm reaches the ' +
        'target, on the inner one only the fully folded arm.',
      zh:
        '课件印的不等式有误。下界要取绝对值（较短的骨骼可能在前），而且两端都取等号：在外球面上只有伸直的手臂' +
        '能到达目标点，在内球面上只有完全折叠的手臂能到达。',
    },
    seeIn: [
      { lesson: 'two-joint', step: 'problem' },
      { lesson: 'two-joint', step: 'too-far' },
      { lesson: 'two-joint', step: 'too-close' },
    ],
  },
];
