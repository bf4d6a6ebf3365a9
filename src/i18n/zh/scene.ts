import type { Messages } from '../messages';

export const scene: Messages['scene'] = {
  viewport: '三维视图。此视图获得焦点时，方向键可移动目标。',
  race: '赛跑：每种方法的姿态。拖动黑色目标可让所有方法重新求解。',
  ghost: '参考关节链（深色）和你的关节链（浅色虚影，叠在上面），显示第一个未通过的用例。拖动可旋转视角。',
  axisOf: (axis, joint) => `${joint} 的 ${axis}`,
  worldX: '世界 x',
  xInWorld: (coords) => `世界坐标系中的 x = (${coords})`,
  xInFrame: (joint, coords) => `${joint} 坐标系中的 x = (${coords})`,
  l0xAxis: 'l₀ₓ 轴',
  swivel: '肘部旋转圆',
  pole: '极向量 h',
  bendAxis: '弯曲轴',
  stretched: (d) => `伸直：${d}`,
  folded: (d) => `折叠：${d}`,
  degrees: (dof) => `${dof}，单位：度`,
  metres: (dof) => `${dof}，单位：米`,
  value: (dof) => `${dof} 的值`,
  jointColumn: '关节',
  positionColumn: 'pᵢ (x, y, z)',
  orientationColumn: 'Qᵢ（轴，角）',
  globalFrames: '全局坐标系',
};
