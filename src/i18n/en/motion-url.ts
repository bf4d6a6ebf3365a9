/** Why a `?bvh=` URL cannot be opened (views/motion/bvh-url.ts) and the BVH client's own failures, in English. */
export const motionUrl = {
  takes: '?bvh= takes an http(s) URL or a path relative to this page',
  notUrl: (raw: string, takes: string) => `"${raw}" is not a URL: ${takes}`,
  file: 'a web page may not read file: URLs; open the file with "Open BVH file…" or drop it on the view',
  blob:
    'a blob: URL belongs to the page that made it and cannot be shared in a link; ' +
    'open the file with "Open BVH file…" or drop it on the view',
  javascript: (takes: string) => `a javascript: URL is not a file: ${takes}`,
  data: (takes: string) => `a data: URL is not accepted: ${takes}`,
  scheme: (scheme: string, takes: string) => `the ${scheme} scheme is not supported: ${takes}`,
  credentials: 'the URL holds a user name or password, which fetch refuses; remove them',
  badPort: (port: string) =>
    `browsers refuse to fetch from port ${port} (a port of mail, ssh or similar services); ` +
    'serve the file on another port, such as 8000 or 8080',
  mixed: 'an https page may not fetch an http: URL (mixed content); use the https address of the file',
  /** What an HTTP status means, by status. */
  reasons: {
    400: 'bad request',
    401: 'the server asks for a login',
    403: 'the server refuses access',
    404: 'no file at this address',
    410: 'the file was removed',
    429: 'too many requests; try again later',
    500: 'the server failed',
    502: 'the server failed (bad gateway)',
    503: 'the server is unavailable',
    504: 'the server timed out',
  } as Readonly<Record<number, string>>,
  serverFailed: 'the server failed',
  serverRefused: 'the server refused the request',
  answered: (head: string) => `the server answered ${head}`,
  answeredBecause: (head: string, reason: string) => `the server answered ${head}: ${reason}`,
  unreachable: (host: string, detail: string) =>
    `no server answered at ${host}${detail}: check the address, and that the host is up`,
  cors: (host: string) =>
    `${host} answered but does not let other sites read the file: the host must allow ` +
    'cross-origin requests (CORS: Access-Control-Allow-Origin), or the file must sit beside this page',
  downloadStopped: (message: string) => `the download stopped: ${message}`,
  worker: 'BVH worker',
  workerFailed: 'the worker failed',
  workerWriteFailed: (message: string) => `the BVH worker failed: ${message}`,
  noMessage: 'no message',
  cancelled: 'cancelled',
};
