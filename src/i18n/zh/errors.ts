import type { Messages } from '../messages';

export const errors: Messages['errors'] = {
  at: (where) => `位置：${where}`,
  stillWorks: 'Kinelab 的其他部分仍可使用：',
  home: '回到首页',
  orReload: '，或重新加载页面。',
  toastAt: (message, where) => `${message}（位置：${where}）`,
};
