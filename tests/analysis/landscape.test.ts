import { describe, expect, it } from 'vitest';
import '../test-utils';
import { seededRandom } from '../test-utils';
import { createFkState, forwardKinematics, planarArm, pointToWorld } from '../../src/kinematics';
import { createProblem } from '../../src/solvers/problem';
import {
  gridX,
  gridY,
  isoLevels,
  isoSegments,
  landscapeJob,
  logHeatmap,
  runJob,
  segmentsPathData,
  AnalysisError,
  resolveGrid,
} from '../../src/analysis';

const target: [number, number, number] = [0.6, 0.9, 0];

describe('landscapeJob', () => {
  it("gives F = ½‖f(θ) − x̃‖² by the 2-link arm's trigonometry at every node", () => {
    const l = [1, 0.7];
    const problem = createProblem({ skeleton: planarArm(l), effectors: [{ joint: 'end', target }] });
    const land = runJob(landscapeJob(problem, { resolution: [41, 37] }));
    expect(land.nx).toBe(41);
    expect(land.ny).toBe(37);
    expect(land.ranges[0]).toBeCloseToArray([-Math.PI, Math.PI], 0);
    let worst = 0;
    for (let j = 0; j < land.ny; j++) {
      for (let i = 0; i < land.nx; i++) {
        const t1 = gridX(land, i),
          t2 = gridY(land, j);
        // f(θ) = (l₁ cos θ₁ + l₂ cos(θ₁+θ₂), l₁ sin θ₁ + l₂ sin(θ₁+θ₂))
        const fx = l[0] * Math.cos(t1) + l[1] * Math.cos(t1 + t2);
        const fy = l[0] * Math.sin(t1) + l[1] * Math.sin(t1 + t2);
        const F = 0.5 * ((fx - target[0]) ** 2 + (fy - target[1]) ** 2);
        worst = Math.max(worst, Math.abs(land.values[j * land.nx + i] - F));
      }
    }
    expect(worst).toBeLessThan(1e-14);
    expect(land.min).toBeLessThan(land.max);
  });

  it('slices a 4-link arm through two chosen DOFs, the others held at the base pose, matching direct FK', () => {
    const arm = planarArm([1, 0.8, 0.6, 0.4]);
    const problem = createProblem({ skeleton: arm, effectors: [{ joint: 'end', target: [1, 1, 0], weight: 2 }] });
    const base = [0.3, -0.5, 0.9, 0.2];
    const land = runJob(
      landscapeJob(problem, {
        dofs: [1, 3],
        theta: base,
        resolution: 25,
        ranges: [
          [-1, 2],
          [0, 3],
        ],
      }),
    );
    const fk = createFkState(arm);
    const x = [0, 0, 0];
    const rand = seededRandom(7);
    for (let s = 0; s < 50; s++) {
      const i = Math.floor(rand() * 25),
        j = Math.floor(rand() * 25);
      const theta = [...base];
      theta[1] = -1 + (3 * i) / 24;
      theta[3] = (3 * j) / 24;
      forwardKinematics(arm, theta, fk);
      pointToWorld(fk, 4, [0, 0, 0], x);
      // weighted: F = ½ w² ‖f − x̃‖²
      const F = 0.5 * 4 * ((x[0] - 1) ** 2 + (x[1] - 1) ** 2 + x[2] ** 2);
      expect(land.values[j * 25 + i]).toBeCloseTo(F, 13);
    }
    expect(land.names).toEqual(['joint1.Zrotation', 'joint3.Zrotation']);
  });

  it('reports the grid minimum at a pose that reaches the target', () => {
    const problem = createProblem({ skeleton: planarArm([1, 1]), effectors: [{ joint: 'end', target: [1, 1, 0] }] });
    const land = runJob(landscapeJob(problem, { resolution: 201 }));
    // Exact solutions: (0, π/2) and (π/2, −π/2); the grid has both nodes.
    expect(land.min).toBeCloseTo(0, 12);
    const [a, b] = land.argmin;
    const ok =
      (Math.abs(a) < 1e-9 && Math.abs(b - Math.PI / 2) < 1e-9) ||
      (Math.abs(a - Math.PI / 2) < 1e-9 && Math.abs(b + Math.PI / 2) < 1e-9);
    expect(ok).toBe(true);
  });

  it('advances row by row and refuses a result before the end', () => {
    const problem = createProblem({ skeleton: planarArm([1, 1]), effectors: [{ joint: 'end', target }] });
    const job = landscapeJob(problem, { resolution: 10 });
    expect(job.total).toBe(10);
    expect(job.advance(3)).toBe(false);
    expect(job.done).toBe(3);
    expect(() => job.result()).toThrow(/before the job finished/);
    expect(job.advance(100)).toBe(true);
    expect(job.result().values.every(Number.isFinite)).toBe(true);
  });

  it('traces the iso-lines asked for as more job units, the same as contours gives them from its values', () => {
    const problem = createProblem({ skeleton: planarArm([1, 0.7]), effectors: [{ joint: 'end', target }] });
    const job = landscapeJob(problem, { resolution: 30, isoLevels: 5 });
    expect(job.total).toBe(30 + 5);
    // Row by row, then level by level, with the count of done units never going back.
    const seen: number[] = [];
    while (!job.advance(4)) seen.push(job.done);
    expect(seen).toEqual([4, 8, 12, 16, 20, 24, 28, 32]);
    expect(job.done).toBe(job.total);
    const land = job.result();
    const levels = isoLevels(land.min, land.max, 5);
    expect(land.iso.map((l) => l.level)).toEqual(levels);
    for (const [k, line] of land.iso.entries()) {
      expect(line.segments).toBeInstanceOf(Float64Array);
      expect(line.segments.length).toBeGreaterThan(0);
      expect(Array.from(line.segments)).toEqual(isoSegments(land.values, land.nx, land.ny, levels[k]));
      expect(line.path).toBe(segmentsPathData(line.segments, land.ny));
    }
    expect(land.rgba).toBeNull();
    // Without isoLevels the job has only its rows and no lines.
    const plain = runJob(landscapeJob(problem, { resolution: 30 }));
    expect(plain.iso).toEqual([]);
    expect(Array.from(plain.values)).toEqual(Array.from(land.values));
  });

  it('colours the grid with the table it is given as one more unit, the same bytes as logHeatmap', () => {
    const problem = createProblem({ skeleton: planarArm([1, 0.7]), effectors: [{ joint: 'end', target }] });
    const table = Uint8Array.from({ length: 768 }, (_, i) => (i * 7) % 256);
    const job = landscapeJob(problem, { resolution: 12, isoLevels: 2, colourTable: table });
    expect(job.total).toBe(12 + 2 + 1);
    expect(job.advance(14)).toBe(false);
    expect(job.done).toBe(14);
    expect(job.advance(1)).toBe(true);
    const land = job.result();
    expect(Array.from(land.rgba!)).toEqual(
      Array.from(logHeatmap(new Uint8ClampedArray(4 * 144), land.values, 12, 12, land.min, land.max, table)),
    );
    const bad = [
      new Uint8Array(767),
      Float64Array.from({ length: 768 }, (_, i) => (i === 5 ? 256 : 0)),
      Float64Array.from({ length: 768 }, () => NaN),
    ];
    for (const t of bad)
      expect(() => landscapeJob(problem, { colourTable: t })).toThrow(
        /landscape.colourTable: needs 768 numbers in \[0, 255\]/,
      );
  });

  it('finishes a flat landscape with no iso-lines (no level lies strictly inside it)', () => {
    // The target at the base: F = ½‖f − x̃‖² is constant when both DOFs only turn a zero-length chain.
    const problem = createProblem({ skeleton: planarArm([0, 0]), effectors: [{ joint: 'end', target: [0, 0, 0] }] });
    const job = landscapeJob(problem, { resolution: 6, isoLevels: 3 });
    expect(runJob(job).iso).toEqual([]);
    expect(job.done).toBe(job.total);
  });

  it('rejects an isoLevels that is not a small whole number, naming the field', () => {
    const problem = createProblem({ skeleton: planarArm([1, 1]), effectors: [{ joint: 'end', target }] });
    for (const bad of [-1, 2.5, 65, NaN])
      expect(() => landscapeJob(problem, { isoLevels: bad })).toThrow(
        /landscape.isoLevels: .* must be an integer in \[0, 64\]/,
      );
  });

  it('uses finite DOF limits as the default range', () => {
    const problem = createProblem({
      skeleton: planarArm([1, 1], { min: -1, max: 2 }),
      effectors: [{ joint: 'end', target }],
    });
    const grid = resolveGrid(problem, {});
    expect(grid.ranges[0]).toBeCloseToArray([-1, 2], 0);
  });
});

describe('resolveGrid', () => {
  const problem = createProblem({ skeleton: planarArm([1, 1]), effectors: [{ joint: 'end', target }] });
  it('names what is wrong with a bad spec', () => {
    expect(() => resolveGrid(problem, { dofs: [0, 0] })).toThrow(AnalysisError);
    expect(() => resolveGrid(problem, { dofs: [0, 5] })).toThrow(/no DOF with index 5/);
    expect(() =>
      resolveGrid(problem, {
        ranges: [
          [1, 0],
          [0, 1],
        ],
      }),
    ).toThrow(/ranges\[0\]/);
    expect(() => resolveGrid(problem, { resolution: 1 })).toThrow(/nx = 1/);
    expect(() => resolveGrid(problem, { theta: [0] })).toThrow(/expected 2 values/);
    expect(() => resolveGrid(problem, { theta: [0, NaN] })).toThrow(/theta\[1\]/);
  });
  it('refuses a one-DOF problem with a clear message', () => {
    const one = createProblem({ skeleton: planarArm([1]), effectors: [{ joint: 'end', target: [1, 0, 0] }] });
    expect(() => resolveGrid(one, {})).toThrow(/needs two/);
  });
});
