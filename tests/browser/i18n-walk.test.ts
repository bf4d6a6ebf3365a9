/**
 * Every route in Chinese shows no English word a reader would have to read, and in
 * English no Chinese: the page's text and its announced attributes are walked for
 * words of the other language. Exempt are what is the same in both languages or is
 * not prose: formulas (KaTeX), code, keys, text marked `translate="no"` (names from a
 * file) or written in another language (`lang`, the language switch), the English term
 * in parentheses after its Chinese one at first use, and the few names and units below.
 */
import { readdirSync, readFileSync } from 'node:fs';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright-core';
import { launch, newPage, serveDist, TEST_TIMEOUT, watchProblems, type Site } from './helpers';
import { parseLesson } from '../../src/lessons';
import { humanoidSkeleton } from '../../src/motion/humanoid';

const lessons = readdirSync('lessons')
  .filter((f) => /^\d+-.*\.md$/.test(f))
  .map((f) => parseLesson(readFileSync(`lessons/${f}`, 'utf8'), `lessons/${f}`).lesson!);
const exercises = readdirSync('lessons/exercises').filter((d) => d !== 'data');

/**
 * Words that read the same in a Chinese text: names (the project's, people's, the built-in
 * humanoid's joints), keys as printed on a keyboard, BVH's keywords, values a reader types
 * (auto) and units. Acronyms and identifiers (all capitals, CamelCase, with a dot, an
 * underscore or a digit: XYZ, LeftUpLeg, shoulder.Zrotation, walk60) are names too.
 */
const SAME_IN_BOTH = new Set([
  ...'Kinelab kinelab GAMES WebGL autograd auto'.split(' '),
  ...'Levenberg Marquardt Nielsen Armijo Moré Madsen Tingleff Rodrigues Newton Gauss Jacobi Euler Shepperd'.split(' '),
  ...'Shift Ctrl Alt Tab Enter Escape Esc Home End Space PageUp PageDown Backspace'.split(' '),
  ...'End Site Frames Frame Time'.split(' '),
  ...'rad deg fps sin cos tan atan atan2 arg min max exp log det diag rank cond'.split(' '),
  ...humanoidSkeleton().joints.map((j) => j.name),
]);

interface Found {
  readonly where: string;
  readonly text: string;
}

/** Runs in the page: every text node and announced attribute with a word of the other language. */
function walk(args: { lang: 'zh' | 'en'; same: string[] }): Found[] {
  const SKIP =
    'script, style, code, pre, kbd, samp, .katex, .katex-display, .katex-error, [translate="no"], .cm-editor, noscript';
  const same = new Set(args.same);
  const out: { where: string; text: string }[] = [];
  const otherLang = (el: Element) => {
    const tagged = el.closest('[lang]');
    return tagged ? !tagged.getAttribute('lang')!.startsWith(args.lang) : false;
  };
  const where = (el: Element) => {
    const parts: string[] = [];
    for (let e: Element | null = el; e && parts.length < 3; e = e.parentElement)
      parts.unshift(
        e.tagName.toLowerCase() +
          (e.className && typeof e.className === 'string' ? '.' + e.className.split(' ')[0] : ''),
      );
    return parts.join(' > ');
  };
  // A name: an acronym, CamelCase, a BVH channel, or with a dot, an underscore or a digit.
  const isName = (w: string) =>
    same.has(w) ||
    /^[A-Z]{2,}s?$/.test(w) ||
    /\p{Ll}\p{Lu}/u.test(w) ||
    /^[XYZ](position|rotation)$/.test(w) ||
    /[._\d]/.test(w);
  const offends = (text: string): boolean => {
    if (/\b(undefined|NaN)\b|\[object Object\]/.test(text)) return true;
    if (args.lang === 'en') return /[\u3400-\u9fff\u3000-\u303f\uff00-\uffef]/.test(text);
    // Glosses are wanted: the English term in full-width parentheses, or in parentheses after a Chinese
    // word, at its first use. What the page quotes (a link, an input) is the reader's own.
    const prose = text
      .replace(/（[^）]*）/g, '')
      .replace(/([\u3400-\u9fff])\s*\([^)]*\)/g, '$1')
      .replace(/“[^”]*”/g, '');
    const tokens = prose.match(/[A-Za-z\u00c0-\u024f\d._'’-]+/g) ?? [];
    return tokens.some((token) => {
      const w = token.replace(/^['’-]+|[.'’-]+$/g, '');
      if (isName(w)) return false;
      return w.split('-').some((part) => /[A-Za-z\u00c0-\u024f]{3,}/.test(part) && !isName(part));
    });
  };
  // A sentence is judged whole (its bold words and links are in other text nodes), without its
  // formulas and code, which stand in as a neutral character.
  const BLOCK =
    'p, li, h1, h2, h3, h4, h5, h6, td, th, dt, dd, caption, figcaption, legend, summary, label, button, option, a';
  const blocks = new Map<Element, string>();
  const walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
  for (let n = walker.nextNode(); n; n = walker.nextNode()) {
    const el = n.parentElement;
    if (!el || otherLang(el)) continue;
    const block = el.closest(BLOCK) ?? el;
    const text = el.closest(SKIP) ? '·' : (n.textContent ?? '');
    // Text nodes apart: a legend's "x", "y", "z" are three words, not "xyz".
    blocks.set(block, (blocks.get(block) ?? '') + ' ' + text);
  }
  for (const [block, text] of blocks) {
    const t = text.replace(/\s+/g, ' ').trim();
    if (t && offends(t)) out.push({ where: where(block), text: t.slice(0, 160) });
  }
  for (const el of document.body.querySelectorAll('*')) {
    if (el.closest(SKIP) || otherLang(el)) continue;
    for (const a of ['title', 'aria-label', 'aria-description', 'aria-roledescription', 'placeholder', 'alt']) {
      const v = el.getAttribute(a)?.trim();
      if (v && offends(v)) out.push({ where: `${where(el)} [${a}]`, text: v.slice(0, 120) });
    }
  }
  if (offends(document.title)) out.push({ where: 'document.title', text: document.title });
  return out;
}

const ROUTES = [
  '#/',
  '#/playground',
  '#/playground?chain=arm3&solver=lm&jac=on',
  '#/motion',
  '#/race',
  '#/theta-space',
  '#/basin',
  '#/lesson',
  '#/notation',
  '#/exercise',
  '#/no-such-page',
  ...lessons.map((l) => `#/lesson/${l.meta.id}`),
  ...lessons.map((l) => `#/handout/${l.meta.id}`),
  ...exercises.map((id) => `#/exercise/${id}`),
];

let site: Site;
let browser: Browser;
const pages = {} as Record<'zh' | 'en', Page>;
let problems: string[];
/** Each language's findings, walked in parallel on a page of its own. */
let findings: Promise<Record<'zh' | 'en', Found[]>>;

beforeAll(async () => {
  [site, browser] = await Promise.all([serveDist(), launch()]);
  pages.zh = await newPage(browser, { width: 1280, height: 720 });
  pages.en = await newPage(browser, { width: 1280, height: 720 });
  problems = [...watchProblems(pages.zh), ...watchProblems(pages.en)];
  const all = async (lang: 'zh' | 'en') => {
    const found: Found[] = [];
    for (const route of ROUTES) found.push(...(await visit(pages[lang], route, lang)));
    return found;
  };
  findings = Promise.all([all('zh'), all('en')]).then(([zh, en]) => ({ zh, en }));
  // A rejection is seen by the tests that await it.
  findings.catch(() => {});
}, TEST_TIMEOUT);
afterAll(async () => {
  await browser?.close();
  await site?.close();
});

async function visit(page: Page, route: string, lang: 'zh' | 'en'): Promise<Found[]> {
  // A fresh page for every route: a hash change alone would update the view in place.
  await page.goto('about:blank');
  await page.goto(`${site.url}?lang=${lang}${route}`, { waitUntil: 'load' });
  await page.waitForSelector('main.view > *');
  if (route.startsWith('#/handout/'))
    await page.waitForSelector('.handout[data-state="ready"]', { timeout: TEST_TIMEOUT });
  // Views fill in after their first frame (solves, workers): give them a moment.
  await page.waitForTimeout(500);
  expect(await page.evaluate(() => document.documentElement.lang)).toBe(lang === 'zh' ? 'zh-CN' : 'en');
  const found = await page.evaluate(walk, { lang, same: [...SAME_IN_BOTH] });
  return found.map((f) => ({ where: `${route} ${f.where}`, text: f.text }));
}

const listed = (found: Found[]) => found.map((f) => `${f.where}: ${f.text}`);

describe('the page in Chinese', () => {
  it(
    'shows no English word on any route, in its text, tooltips, labels and title',
    async () => {
      expect(listed((await findings).zh)).toEqual([]);
      expect(problems).toEqual([]);
    },
    TEST_TIMEOUT * 4,
  );
});

describe('the page in English', () => {
  it(
    'shows no Chinese on any route (but the switch to it)',
    async () => {
      expect(listed((await findings).en)).toEqual([]);
    },
    TEST_TIMEOUT * 4,
  );
});
