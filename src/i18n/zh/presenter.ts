import type { Messages } from '../messages';

export const presenter: Messages['presenter'] = {
  timer: '讲课开始以来的时间',
  restartTimer: '重新计时',
  previous: '← 上一步',
  next: '下一步 →',
  blank: '黑屏（B）',
  following: '正在跟随投影窗口',
  notFound: '找不到投影窗口：请在课程窗口中按 P',
  blanked: ' · 已黑屏',
  count: (title, step, count) => `${title} · 第 ${step} / ${count} 步`,
  stepFallback: (n) => `第 ${n} 步`,
  noNotes: '这一步没有备注。',
  nextStep: (title) => `下一步：${title}`,
  nextFallback: (n) => `第 ${n} 步`,
  lastStep: '这是最后一步。',
  screenBlanked: '已黑屏：按 B 恢复显示',
};
