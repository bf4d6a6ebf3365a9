import { describe, expect, it } from 'vitest';
import { lessonBvhPath } from '../../src/lessons/bvh-path';

describe('lessonBvhPath', () => {
  it('keeps a relative path to a .bvh file in the lesson folder or below it, without . segments', () => {
    expect(lessonBvhPath('walk.bvh')).toBe('walk.bvh');
    expect(lessonBvhPath('./clips//walk.bvh')).toBe('clips/walk.bvh');
  });

  it('refuses an absolute path, naming it and saying what to give instead', () => {
    for (const file of ['/etc/passwd', '/proc/self/environ', '/dev/zero', '/dev/stdin', '\\\\host\\share\\a.bvh']) {
      expect(() => lessonBvhPath(file)).toThrow(
        `"${file}" is an absolute path: give a path relative to the lesson, e.g. walk.bvh`,
      );
    }
  });

  it('refuses a URL or a drive, as the page would otherwise fetch it', () => {
    for (const file of ['file:///etc/passwd', 'https://example.com/a.bvh', 'javascript:alert(1)//.bvh', 'C:/a.bvh']) {
      expect(() => lessonBvhPath(file)).toThrow(`"${file}" is a URL or a drive`);
    }
  });

  it('refuses .. anywhere, even where it would come back into the folder', () => {
    for (const file of ['../x.bvh', 'a/../../x.bvh', 'a/../x.bvh', '..']) {
      expect(() => lessonBvhPath(file)).toThrow(`"${file}" leaves the lesson's folder (..)`);
    }
  });

  it('refuses a name that is not *.bvh, a backslash and a control character', () => {
    expect(() => lessonBvhPath('passwd')).toThrow('"passwd" is not a .bvh file');
    expect(() => lessonBvhPath('./')).toThrow('"./" is not a .bvh file');
    expect(() => lessonBvhPath('a\\b.bvh')).toThrow('write / between folders');
    expect(() => lessonBvhPath('a\u0000.bvh')).toThrow('the path contains a control character');
  });
});
