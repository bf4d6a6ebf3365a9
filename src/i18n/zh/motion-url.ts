import type { Messages } from '../messages';

export const motionUrl: Messages['motion']['url'] = {
  takes: '?bvh= 需要一个 http(s) URL，或相对于本页的路径',
  notUrl: (raw, takes) => `“${raw}” 不是 URL：${takes}`,
  file: '网页不能读取 file: URL；请用“打开 BVH 文件…”打开它，或把它拖到视图上',
  blob: 'blob: URL 只属于创建它的页面，不能通过链接分享；请用“打开 BVH 文件…”打开文件，或把它拖到视图上',
  javascript: (takes) => `javascript: URL 不是文件：${takes}`,
  data: (takes) => `不接受 data: URL：${takes}`,
  scheme: (scheme, takes) => `不支持 ${scheme} 协议：${takes}`,
  credentials: 'URL 中含有用户名或密码，fetch 会拒绝；请删掉它们',
  badPort: (port) =>
    `浏览器拒绝从端口 ${port} 读取（这是邮件、ssh 等服务的端口）；请换一个端口提供文件，比如 8000 或 8080`,
  mixed: 'https 页面不能读取 http: URL（混合内容）；请使用文件的 https 地址',
  reasons: {
    400: '请求有误',
    401: '服务器要求登录',
    403: '服务器拒绝访问',
    404: '这个地址上没有文件',
    410: '文件已被删除',
    429: '请求太多；请稍后再试',
    500: '服务器出错',
    502: '服务器出错（网关错误）',
    503: '服务器暂不可用',
    504: '服务器超时',
  },
  serverFailed: '服务器出错',
  serverRefused: '服务器拒绝了请求',
  answered: (head) => `服务器返回 ${head}`,
  answeredBecause: (head, reason) => `服务器返回 ${head}：${reason}`,
  unreachable: (host, detail) => `${host} 没有服务器应答${detail}：请检查地址，并确认主机在线`,
  cors: (host) =>
    `${host} 有应答，但不允许其他网站读取该文件：主机必须允许跨域请求` +
    '（CORS：Access-Control-Allow-Origin），或者把文件放在本页旁边',
  downloadStopped: (message) => `下载中断：${message}`,
  worker: 'BVH 后台线程',
  workerFailed: '后台线程出错',
  workerWriteFailed: (message) => `BVH 后台线程出错：${message}`,
  noMessage: '没有消息',
  cancelled: '已取消',
};
