import { readdirSync, readFileSync } from 'node:fs';
import katex from 'katex';
import { describe, expect, it } from 'vitest';
import { LECTURE_CORRECTIONS, NOTATION, type LessonRef, type Words } from '../../src/explain/notation';
import { parseLesson } from '../../src/lessons';

/** Every lesson's id with its step ids. */
const lessons = new Map(
  readdirSync('lessons')
    .filter((f) => f.endsWith('.md') && f !== 'README.md')
    .flatMap((f) => {
      const lesson = parseLesson(readFileSync(`lessons/${f}`, 'utf8'), `lessons/${f}`).lesson;
      return lesson ? [[lesson.meta.id, new Set(lesson.steps.map((s) => s.id))] as const] : [];
    }),
);

const missing = (refs: readonly LessonRef[]) =>
  refs.filter((r) => !lessons.has(r.lesson) || (r.step !== undefined && !lessons.get(r.lesson)!.has(r.step)));

const typesets = (tex: string) => () => katex.renderToString(tex, { throwOnError: true, strict: 'error' });

/** A character of a formula written in text: a digit, a subscript, a Greek letter, an operator. */
const MATHS = /[_\d\u0370-\u03ff\u1d40-\u1d6a\u2070-\u209f\u2200-\u22ff\u2016=+−×]/;
/** The formula fragments of an English text ("Qᵢ₋₁", "(JᵀJ)⁻¹Jᵀ", "a_y", "3m"), without the punctuation around them. */
const fragments = (text: string) =>
  text
    .split(/\s+/)
    .map((w) => w.replace(/^[([“‘]+|[)\],.:;’”]+$/g, ''))
    .filter((w) => MATHS.test(w));

/** What is wrong with the words of one entry: a language missing, no Chinese, a formula fragment not kept. */
function wordFaults(words: Words | undefined, what: string): string[] {
  if (!words) return [];
  const faults: string[] = [];
  if (!words.en.trim()) faults.push(`${what}: no English`);
  if (!/[\u4e00-\u9fff]/.test(words.zh)) faults.push(`${what}: no Chinese`);
  for (const f of fragments(words.en)) if (!words.zh.includes(f)) faults.push(`${what}: the Chinese lacks “${f}”`);
  return faults;
}

describe('NOTATION', () => {
  it('has every symbol of the style guide’s table once', () => {
    const lecture = NOTATION.map((n) => n.lecture);
    for (const s of ['R_i', 'Q_i', 'l_i', 'p_i', 'J', '\\lambda', '\\rho', '\\mu', 'D', '\\alpha', '\\tilde{x}']) {
      expect(lecture).toContain(s);
    }
    expect(new Set(lecture).size).toBe(lecture.length);
  });

  it('writes every symbol in TeX that typesets', () => {
    for (const n of NOTATION) {
      expect(typesets(n.lecture)).not.toThrow();
      expect(typesets(n.lessons)).not.toThrow();
    }
  });

  it('points only at lessons and steps that exist', () => {
    expect(NOTATION.flatMap((n) => missing(n.seeIn))).toEqual([]);
  });

  it('gives each meaning and note in English and Chinese, with the same formulas in both', () => {
    const faults = NOTATION.flatMap((n) => [
      ...wordFaults(n.meaning, `${n.lecture} meaning`),
      ...wordFaults(n.note, `${n.lecture} note`),
    ]);
    expect(faults).toEqual([]);
  });
});

describe('LECTURE_CORRECTIONS', () => {
  it('gives each correction a unique id, a correct form that typesets and a lesson that shows it', () => {
    expect(new Set(LECTURE_CORRECTIONS.map((c) => c.id)).size).toBe(LECTURE_CORRECTIONS.length);
    for (const c of LECTURE_CORRECTIONS) {
      expect(typesets(c.correct)).not.toThrow();
      if (c.printed !== null) expect(typesets(c.printed)).not.toThrow();
      expect(c.seeIn.length).toBeGreaterThan(0);
    }
    expect(LECTURE_CORRECTIONS.flatMap((c) => missing(c.seeIn))).toEqual([]);
  });

  it('gives each topic, place and reason in English and Chinese, with the same formulas in both', () => {
    const faults = LECTURE_CORRECTIONS.flatMap((c) => [
      ...wordFaults(c.topic, `${c.id} topic`),
      ...wordFaults(c.where, `${c.id} where`),
      ...wordFaults(c.why, `${c.id} why`),
    ]);
    expect(faults).toEqual([]);
  });

  it('holds the ball joint’s axes and the reachability inequality', () => {
    expect(LECTURE_CORRECTIONS.map((c) => c.id)).toEqual(expect.arrayContaining(['ball-joint-axes', 'reachability']));
  });
});
