import type { Messages } from '../messages';

export const embed: Messages['embed'] = {
  badLink: (problem) => `嵌入链接有误：${problem}。此嵌入只听从它自己的来源。`,
  noPage: '（无）',
  opaque: '来源不透明的页面（file:、沙盒框架）无法被信任。',
  addParent: (origin) => `在嵌入链接中加上 &parent=${origin}，即可让那个页面控制它。`,
  ignored: (origin, did, trusted, fix) =>
    `来自 ${origin} 的页面${did === 'frames it' ? '嵌入了它' : '向它发送了消息'}，但此嵌入只听从并告知 ${trusted}：${fix}`,
};
