import type { Messages } from '../messages';

export const playback: Messages['playback'] = {
  label: '回放记录下的求解过程',
  start: '跳到开头（Home）',
  back: '后退一步（←）',
  play: '播放 / 暂停（空格）',
  forward: '前进一步（→）',
  end: '跳到结尾（End）',
  position: '轨迹位置',
  speed: '速度',
  stepBy: '单步',
  stepByTitle: '按迭代单步，或按该方法更细的事件单步',
  iteration: '迭代',
};
