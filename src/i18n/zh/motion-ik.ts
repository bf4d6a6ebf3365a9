import type { Messages } from '../messages';

/** The GAMES-105 lab presets in Chinese, by id; joint names and numbers as in the English. */
const PRESETS: Readonly<Record<string, { title: string; description: string }>> = {
  'reach-waist-fixed': {
    title: '左手够目标，腰部固定',
    description: '实验 2 第 1 部分（简单）：路径从腰部（RootJoint）到左手（lWrist_end）；目标点 (0.5, 0.75, 0.5)。',
  },
  'reach-foot-planted': {
    title: '左手够目标，左脚踩定',
    description:
      '实验 2 第 1 部分（困难）：基座是左脚趾（lToeJoint_end），路径沿腿向上、经过根关节再沿手臂向下，' +
      '根关节随之移动；目标点 (0.5, 0.5, 0.5)。',
  },
  'hand-height-while-walking': {
    title: '行走时左手保持高度',
    description:
      '实验 2 第 2 部分：从肩关节（lShoulder）到腕关节（lWrist），行走播放时，手在 x 和 z 方向上与根关节' +
      '保持 0.1 和 0.3 的距离，高度保持 1.4。',
  },
  'both-hands': {
    title: '双手同时，左脚踩定',
    description:
      '实验 2 附加题：从踩定的左脚趾出发，联合求解两个末端；左手（lWrist_end）到 (0.5, 0.5, 0.5)，' +
      '右手（rWrist_end）到 (0, 0.5, 0.5)。',
  },
};

export const motionIk: Messages['motion']['ik'] = {
  heading: '角色 IK',
  intro:
    '先暂停，点击一个关节（或在这里选择），再拖动手柄；也可以让 3D 视图获得焦点，按 A/D、S/W、Q/E ' +
    '沿 x、y、z 移动它。被固定的关节保持不动；这次编辑会记入撤销历史。',
  effector: '末端',
  effectorLabel: '末端执行器',
  base: '基座',
  solver: '求解器',
  pins: '固定',
  none: '（无）',
  handsAndFeet: '手和脚',
  otherJoints: '其他关节',
  auto: '自动',
  autoBase: (joint) => `自动（${joint}）`,
  autoPlanted: (joint) => `自动（${joint}，已踩定）`,
  chooseEffector: '请选择一个要拖动的末端。',
  dragWhat: (effector, base) => `拖动 ${effector}；从 ${base} 开始的路径会随之移动。`,
  rangeHeading: '把编辑应用到多帧',
  from: '从',
  to: '到',
  fade: '过渡',
  blend: '混合',
  blendModes: { offset: '作为偏移（动作继续播放）', pose: '作为姿态（保持住）' },
  modeNames: { offset: '偏移', pose: '姿态' },
  applyRange: '把上次编辑应用到范围',
  statuses: {
    running: '求解中',
    converged: '已收敛',
    stalled: '停滞',
    diverged: '发散',
    'max-iterations': '达到最大迭代次数',
    unreachable: '不可达',
  },
  dragStatus: (status, iterations, error, pins, took) =>
    `${status}，${iterations} 次迭代 · 误差 ${error}${pins}${took}`,
  pinsWithin: (error) => ` · 固定点误差在 ${error} 以内`,
  took: (ms) => ` · ${ms} ms`,
  solverFailed: (solver, message) => `${solver}：${message}`,
  theSolver: '求解器',
  nudged: (joint, at, error) => `${joint} 的目标 (${at}) · 误差 ${error} m`,
  editLabel: (joint, frame) => `第 ${frame} 帧对 ${joint} 的 IK`,
  keysEditLabel: (joint, frame) => `第 ${frame} 帧对 ${joint} 的 IK（按键）`,
  rangeEditLabel: (label, first, last) => `${label} → 第 ${first}–${last} 帧`,
  dragFirst: '请先拖动一个末端：范围取最近编辑的那一帧。',
  notFrameEdit: '最近的编辑已不是这一帧的编辑；请重新拖动。',
  applied: (first, last, mode, fade) => `已应用到第 ${first}–${last} 帧（${mode}，过渡 ${fade}）。`,
  keysNeedEffector: '请先选择一个末端：这些键移动它的 IK 手柄。',
  clip: {
    heading: '整段动作上的目标',
    custom: '自定义：上面选的末端',
    customText: '每个轴：固定在世界坐标系中、相对根关节，或取动作中的位置，再加上这个值。',
    presetOption: (title) => `GAMES-105：${title}`,
    presetLabel: '动作目标预设',
    preset: '预设',
    presetWords: (id, title, description) => PRESETS[id] ?? { title, description },
    axisModes: { world: '世界', root: '根 +', clip: '动作 +' },
    axis: (a) => `${a} 轴`,
    value: (a) => `${a} 值`,
    live: ' 播放时实时求解',
    solveClip: '求解整段动作',
    solveTPose: '在 T 姿态上求解',
    onTPose: '与实验中一样，在 T 姿态（θ = 0）上求解，并作为单帧动作打开；当前动作保持不变。',
    everyFrame: '在每一帧上求解，目标跟随根关节。',
    liveFrame: (frame, error, iterations, status) =>
      `第 ${frame} 帧：误差 ${error} m，${iterations} 次迭代（${status}）`,
    chooseEffector: '请先在“角色 IK”中选择一个末端',
    solving: '播放时逐帧求解（不保存：“求解整段动作”会把它变成一次编辑）。',
    tPoseName: (clip, preset) => `${clip} · T 姿态，${preset}`,
    backTo: (clip) => `回到 ${clip}`,
    backed: (clip) => `已回到 ${clip}：各帧保持原样；撤销历史重新开始。`,
    editLabel: (preset) => `动作目标（${preset}）`,
    customName: '自定义',
    solved: (what, frames, ms, iterations, worst) =>
      `${what}用 ${ms} ms 求解了 ${frames} 帧（${iterations} 次迭代），最大误差 ${worst} m。`,
    solvedWhat: (title) => `${title}：`,
    movedTo: (joint, at) => `${joint} 移到 ${at}`,
    and: '，',
    poseTask: (fixed, moved, error, iterations, status) =>
      `在 T 姿态上固定 ${fixed}：把 ${moved}；${iterations} 次迭代后误差 ${error} m（${status}）。`,
  },
};
