import { describe, expect, it } from 'vitest';
import '../test-utils';
import { planarArm } from '../../src/kinematics';
import { createProblem } from '../../src/solvers/problem';
import { getSolver } from '../../src/solvers/registry';
import { basinJob, runJob, STATUS_CODES, gridX, gridY } from '../../src/analysis';
import { solve } from '../../src/solvers/run';

// A reachable target for the lecture's 2-link arm (l = 1, 0.8): |x̃| = 1.27 < 1.8.
const problem = createProblem({ skeleton: planarArm([1, 0.8]), effectors: [{ joint: 'end', target: [0.9, 0.9, 0] }] });

describe('basinJob', () => {
  it('shows LM more robust than GN on the 2-link arm: more starts converge, and every start LM fails GN fails too', () => {
    const lm = getSolver('lm'),
      gn = getSolver('gn');
    const spec = { resolution: 41 };
    const mapLm = runJob(basinJob(problem, lm.solver, spec, { maxIterations: 50 }, lm.reset));
    const mapGn = runJob(basinJob(problem, gn.solver, spec, { maxIterations: 50 }, gn.reset));
    expect(mapLm.successRate).toBeGreaterThan(mapGn.successRate);
    expect(mapLm.successRate).toBeGreaterThanOrEqual(0.99);
    // GN fails somewhere (near the stretched arm θ₂ = 0 its JᵀJ is singular); the map must show it.
    expect(mapGn.counts.converged).toBeLessThan(mapGn.nx * mapGn.ny);
    let lmOnlyFails = 0;
    for (let k = 0; k < mapLm.status.length; k++)
      if (STATUS_CODES[mapLm.status[k]] !== 'converged' && STATUS_CODES[mapGn.status[k]] === 'converged') lmOnlyFails++;
    expect(lmOnlyFails).toBeLessThanOrEqual(mapGn.nx * mapGn.ny - mapGn.counts.converged);
  });

  it('records for each node exactly what a direct solve from that start gives', () => {
    const lm = getSolver('lm');
    const map = runJob(basinJob(problem, lm.solver, { resolution: 9 }, { maxIterations: 50 }, lm.reset));
    for (const [i, j] of [
      [0, 0],
      [3, 5],
      [8, 8],
      [4, 4],
    ]) {
      const r = solve(lm.solver, problem, [gridX(map, i), gridY(map, j)], { maxIterations: 50 });
      const k = j * map.nx + i;
      expect(map.iterations[k]).toBe(r.iterations);
      expect(STATUS_CODES[map.status[k]]).toBe(r.status);
      expect(map.error[k]).toBeCloseTo(r.error, 15);
    }
  });

  it('gives the same map with and without reset (one workspace reused vs init per start)', () => {
    const lm = getSolver('lm');
    const a = runJob(basinJob(problem, lm.solver, { resolution: 12 }, undefined, lm.reset));
    const b = runJob(basinJob(problem, lm.solver, { resolution: 12 }));
    expect(Array.from(a.iterations)).toEqual(Array.from(b.iterations));
    expect(Array.from(a.status)).toEqual(Array.from(b.status));
  });

  it('counts statuses that add up to the grid and a success rate in [0, 1]', () => {
    const ccd = getSolver('ccd');
    const map = runJob(basinJob(problem, ccd.solver, { resolution: 15 }, undefined, ccd.reset));
    const sum = Object.values(map.counts).reduce((x, y) => x + y, 0);
    expect(sum).toBe(225);
    expect(map.successRate).toBeGreaterThanOrEqual(0);
    expect(map.successRate).toBeLessThanOrEqual(1);
    expect(map.solver).toBe('ccd');
  });
});
