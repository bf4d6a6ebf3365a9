import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import { lessonFiles } from '../../src/cli/commands/lesson-check';
import { checkLesson, formatIssue, lookupValue, type BvhLoader } from '../../src/lessons';
import { poseAtFrame, readBvh } from '../../src/bvh';
import { lessonSolver } from '../../src/lessons/solvers';
import { inspectNarration, narrationToHtml } from '../../src/explain/markdown';

const files = lessonFiles(['lessons']);

/** BVH files next to the lesson, as the CLI and the page read them (the page also knows the frame time). */
function loaderFor(file: string): BvhLoader {
  return (bvh) => {
    const clip = readBvh(readFileSync(resolve(dirname(file), bvh), 'utf8'));
    return {
      skeleton: clip.skeleton,
      frameCount: clip.frameCount,
      frameTime: clip.frameTime,
      pose: (f) => poseAtFrame(clip, f),
    };
  };
}

describe('the lessons in lessons/', () => {
  const results = files.map((file) => ({
    file,
    ...checkLesson(readFileSync(file, 'utf8'), file, {
      solvers: lessonSolver,
      loadBvh: loaderFor(file),
      inspectNarration,
    }),
  }));

  for (const { file, lesson, issues } of results) {
    it(`${file} has no fault, 5–12 steps, each with a title, narration and presenter notes`, () => {
      expect(issues.map(formatIssue)).toEqual([]);
      expect(lesson!.steps.length).toBeGreaterThanOrEqual(5);
      expect(lesson!.steps.length).toBeLessThanOrEqual(12);
      for (const s of lesson!.steps) {
        expect(s.title, `step ${s.number}`).toBeTruthy();
        expect(s.own.notes?.trim(), `step ${s.number} notes`).toBeTruthy();
        expect(s.narration.text.length, `step ${s.number} narration`).toBeGreaterThan(80);
      }
    });
  }

  for (const { file, lesson, runs } of results) {
    it(`${file} typesets every formula with the live values at each step's cursor`, () => {
      lesson!.steps.forEach((s, i) => {
        const run = runs[i]!;
        const html = narrationToHtml(s.narration.text, (ref) => lookupValue(run.trace, run.cursor, ref.path).value);
        expect(html, `step ${s.number}`).not.toContain('katex-error');
        expect(html, `step ${s.number}`).not.toContain('kl-live-error');
        // Every live value has a value at the step's own cursor.
        expect(html, `step ${s.number}`).not.toMatch(/data-live="[^"]*">—</);
      });
    });
  }

  it('have distinct ids and orders, and file names that start with the order', () => {
    const metas = results.map((r) => ({ file: r.file, ...r.lesson!.meta }));
    expect(new Set(metas.map((m) => m.id)).size).toBe(metas.length);
    expect(new Set(metas.map((m) => m.order)).size).toBe(metas.length);
    for (const m of metas) expect(m.file).toMatch(new RegExp(`^lessons/${String(m.order).padStart(2, '0')}-`));
  });
});
