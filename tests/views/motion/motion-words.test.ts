import { afterEach, describe, expect, it } from 'vitest';
import { useLanguage } from '../../../src/i18n';
import { describeHttpStatus, refuseBvhUrl } from '../../../src/views/motion/bvh-url';
import { motionDisplayName } from '../../../src/views/motion/display-name';
import { viewKeysLabel } from '../../../src/views/motion/keyboard';

afterEach(() => useLanguage('en'));

const PAGE = 'https://kinelab.example/index.html#/motion';

describe('describeHttpStatus', () => {
  it('says in Chinese what the status means, the status itself as the server sent it', () => {
    useLanguage('zh');
    expect(describeHttpStatus(404, 'Not Found')).toBe('服务器返回 HTTP 404 Not Found：这个地址上没有文件');
    expect(describeHttpStatus(418, '')).toBe('服务器返回 HTTP 418：服务器拒绝了请求');
    expect(describeHttpStatus(204, '')).toBe('服务器返回 HTTP 204');
  });
});

describe('refuseBvhUrl', () => {
  it('names the cause in Chinese, with the port and the parameter as they are', () => {
    useLanguage('zh');
    expect(refuseBvhUrl('https://data.example:22/walk.bvh', PAGE)).toMatch(/^浏览器拒绝从端口 22 读取/);
    expect(refuseBvhUrl('ftp://files.example/walk.bvh', PAGE)).toBe(
      '不支持 ftp: 协议：?bvh= 需要一个 http(s) URL，或相对于本页的路径',
    );
    expect(refuseBvhUrl('https://data.example/walk.bvh', PAGE)).toBeNull();
  });
});

describe('viewKeysLabel', () => {
  it('reads the keys in the language chosen when it is asked', () => {
    expect(viewKeysLabel()).toMatch(/^3D view of the character/);
    useLanguage('zh');
    expect(viewKeysLabel()).toMatch(/^角色的 3D 视图/);
    expect(viewKeysLabel()).toContain('A 和 D');
  });
});

describe('motionDisplayName', () => {
  it('names a built-in clip in the page’s language and a file as it is', () => {
    expect(motionDisplayName('Walk (built in)')).toBe('Walk (built in)');
    useLanguage('zh');
    expect(motionDisplayName('Walk (built in)')).toBe('行走（内置）');
    expect(motionDisplayName('walk.bvh')).toBe('walk.bvh');
  });
});
