import type { Messages } from '../messages';

export const home: Messages['home'] = {
  lead:
    '让角色运动学看得见（GAMES-105 第 3 讲）：关节链的正向运动学（forward kinematics），以及用 CCD、梯度下降、' +
    '高斯-牛顿法和列文伯格-马夸尔特法求解的逆向运动学（inverse kinematics）；每次求解都可以一步一步回放，' +
    '配有公式和其中的数值。',
  startHere: '从这里开始',
  starts: {
    arm: {
      title: '拖动三连杆手臂',
      text: '拖动目标点时，列文伯格-马夸尔特法随之重新求解。然后逐次试探地回放这次求解。',
    },
    fk: {
      title: '正向运动学',
      text: '每个关节一个滑块；看 Qᵢ = Qᵢ₋₁Rᵢ 和 pᵢ₊₁ = pᵢ + Qᵢlᵢ 如何更新。',
    },
    ccd: {
      title: 'CCD，一次一个关节',
      text: '每一步转动一个关节，让末端向量对准目标向量。',
    },
    gd: {
      title: '梯度下降',
      text: 'Δθ = −αJᵀr：收敛缓慢、来回折线，可带或不带线搜索。',
    },
    gn: {
      title: '手臂伸直时的高斯-牛顿法',
      text: '在奇异的 J 附近，伪逆给出的步长会暴涨：看 σₘᵢₙ、cond(J) 和被压扁的可操作度椭圆。再在同一条链上试试 LM。',
    },
    workspace: {
      title: '可达工作空间',
      text: '外面不可达，中间有个空洞，两者之间是可达的环带（图 9）。',
    },
    chain20: {
      title: '三维中的 20 个关节',
      text: '一条很长的空间关节链，每帧都用 LM 实时求解。',
    },
  },
  lessons: {
    heading: '课程',
    intro:
      '一步一步讲解课程内容：每节课讲一个主题，配有公式、其中的数值和一张图。按 → 继续；讲师可以演示（按 P 打开演示窗口）。',
    failed: (message) => `课程无法加载：${message}`,
    handout: '讲义',
    handoutTitle: '整节课在一页上，便于打印',
    handoutAll: '所有课程的讲义（打印用）',
    notation: '符号表：课上的符号、课程中的写法，以及课件中的笔误',
  },
  exercises: {
    heading: '练习',
    intro:
      '在页面里亲手写出课上的代码：每个练习都用固定用例和随机用例检查你的函数，指出第一个错误的值，并把你的关节链画在正确的关节链上。',
    lesson: '课程',
    lessonOpen: '（',
    lessonClose: '）',
    failed: (message) => `练习无法加载：${message}`,
  },
  motion: {
    heading: '动作',
    text: '一个由 Kinelab 自己生成的行走角色：播放它，打开你自己的 BVH 动作文件，在双脚固定的同时用 IK 拖动一只手，再导出结果。',
    open: '打开动作视图',
    after: '。',
  },
};
