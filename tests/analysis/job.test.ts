import { describe, expect, it } from 'vitest';
import { runJob, unitJob } from '../../src/analysis/job';

describe('unitJob', () => {
  it('does the units in order, at most the number asked for and at least one a call', () => {
    const seen: number[] = [];
    const job = unitJob(
      'squares',
      5,
      (k) => seen.push(k),
      () => seen.map((k) => k * k),
    );
    expect(job.advance(2)).toBe(false);
    expect(job.done).toBe(2);
    expect(job.advance(0)).toBe(false);
    expect(seen).toEqual([0, 1, 2]);
    expect(job.advance(99)).toBe(true);
    expect(job.done).toBe(job.total);
    expect(job.result()).toEqual([0, 1, 4, 9, 16]);
    expect(job.advance(1)).toBe(true);
    expect(seen).toHaveLength(5);
  });

  it('refuses its result before the last unit, naming the job', () => {
    const job = unitJob(
      'squares',
      3,
      () => {},
      () => 0,
    );
    job.advance(2);
    expect(() => job.result()).toThrow('squares: result() before the job finished');
    expect(runJob(job)).toBe(0);
  });
});
