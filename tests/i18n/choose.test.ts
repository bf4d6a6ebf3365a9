import { describe, expect, it } from 'vitest';
import { chooseLanguage, htmlLang, languageOf } from '../../src/i18n/choose';

describe('languageOf', () => {
  it('reads a language from any tag of it', () => {
    for (const tag of ['zh', 'zh-CN', 'zh-Hans-CN', 'ZH_tw']) expect(languageOf(tag)).toBe('zh');
    expect(languageOf('en-GB')).toBe('en');
    expect(languageOf('fr')).toBeUndefined();
    expect(languageOf('')).toBeUndefined();
    expect(languageOf(null)).toBeUndefined();
  });
});

describe('chooseLanguage', () => {
  it('takes the link first, then the stored choice, then the browser, then English', () => {
    expect(chooseLanguage({ param: 'zh', stored: 'en', preferred: ['en-US'] })).toBe('zh');
    expect(chooseLanguage({ param: null, stored: 'zh', preferred: ['en-US'] })).toBe('zh');
    expect(chooseLanguage({ stored: null, preferred: ['fr-FR', 'zh-CN', 'en'] })).toBe('zh');
    expect(chooseLanguage({ preferred: ['de'] })).toBe('en');
    expect(chooseLanguage({})).toBe('en');
  });

  it('ignores a link or stored value that is no language of Kinelab', () => {
    expect(chooseLanguage({ param: 'klingon', stored: 'zh' })).toBe('zh');
    expect(chooseLanguage({ param: 'xx', stored: '???', preferred: ['zh-TW'] })).toBe('zh');
  });
});

describe('htmlLang', () => {
  it('gives the tag screen readers and font matching read', () => {
    expect(htmlLang('zh')).toBe('zh-CN');
    expect(htmlLang('en')).toBe('en');
  });
});
