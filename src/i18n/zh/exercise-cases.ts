/**
 * The exercises' case names in Chinese. The grader names its cases in English (the CLI prints
 * them); the page shows them through this table: the fixed names one by one, the numbered
 * random ones by their pattern. A name the table does not know is shown as it is, and the
 * unit test names every case that lacks a translation.
 */
const FIXED: Readonly<Record<string, string>> = {
  "the lab's walk60.bvh": '实验中的 walk60.bvh',
  'straight arm': '伸直的手臂',
  'planar arm (30°, 45°, −60° about z)': '平面手臂（绕 z 轴 30°、45°、−60°）',
  'arm in 3D (x, then y, then z)': '三维手臂（先 x，再 y，再 z）',
  'straight arm, target up and left': '伸直的手臂，目标在左上方',
  'planar arm': '平面手臂',
  'arm in 3D': '三维手臂',
  'square J (2 × 2)': '方阵 J（2 × 2）',
  'tall J (3 × 2): left pseudoinverse': '高的 J（3 × 2）：左伪逆',
  'wide J (2 × 3): right pseudoinverse': '宽的 J（2 × 3）：右伪逆',
  'planar arm of hinges about z': '绕 z 轴的铰链组成的平面手臂',
  'hinge in a turned parent frame': '父坐标系转过的铰链',
  'ball joint, R = Rx Ry Rz': '球关节，R = Rx Ry Rz',
  'near the target, small λ': '靠近目标，λ 小',
  'far from the target, large λ': '远离目标，λ 大',
  'a step too long: rejected': '一步太长：被拒绝',
  'walk60.bvh, frames 0 and 90': 'walk60.bvh，第 0 帧和第 90 帧',
  'walk60.bvh, every 20th frame': 'walk60.bvh，每 20 帧取一帧',
  'in reach, elbow up': '可达，肘部向上',
  'in reach, elbow down': '可达，肘部向下',
  'out of reach': '够不到',
  'too close': '太近',
  'in 3D, root moved': '三维，根关节已移动',
};

const SIDE: Readonly<Record<string, string>> = { left: '左', right: '右' };

const PATTERNS: readonly (readonly [RegExp, (...m: string[]) => string])[] = [
  [/^walk60\.bvh, frame (\d+)$/, (f) => `walk60.bvh，第 ${f} 帧`],
  [
    /^walk60\.bvh frame (\d+): (left|right) toes fixed, (left|right) hand$/,
    (f, toes, hand) => `walk60.bvh 第 ${f} 帧：固定${SIDE[toes]}脚趾，${SIDE[hand]}手`,
  ],
  [/^random (\d+) \((\d+) joints\)$/, (k, n) => `随机 ${k}（${n} 个关节）`],
  [/^random (\d+) \((\d+) × (\d+)\)$/, (k, m, n) => `随机 ${k}（${m} × ${n}）`],
  [/^random (\d+) \(arms and a leg, (\d+) frames\)$/, (k, n) => `随机 ${k}（双臂和一条腿，${n} 帧）`],
  [
    /^random (\d+) \(walk60 frame (\d+), (\S+) fixed, (\S+)\)$/,
    (k, f, fixed, end) => `随机 ${k}（walk60 第 ${f} 帧，固定 ${fixed}，末端 ${end}）`,
  ],
  [/^random (\d+)$/, (k) => `随机 ${k}`],
];

/** The case's name in Chinese, or the name as it is when the table has none. */
export function caseNameZh(name: string): string {
  const fixed = FIXED[name];
  if (fixed !== undefined) return fixed;
  for (const [re, words] of PATTERNS) {
    const m = re.exec(name);
    if (m) return words(...m.slice(1));
  }
  return name;
}
