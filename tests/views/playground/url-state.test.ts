import { describe, expect, it } from 'vitest';
import { defaultState, readState, writeState } from '../../../src/views/playground/url-state';
import { formatRoute, parseRoute } from '../../../src/ui/route';
import { texNumber, texVector } from '../../../src/explain/tex';

const base = defaultState('arm3', [1.2, 1, 0], [15, 30, 30]);

describe('writeState', () => {
  it('writes a link that readState turns back into the same state', () => {
    const s = {
      ...base,
      solver: 'gd' as const,
      target: [0.1234, -1.5, 0] as [number, number, number],
      theta0Deg: [1.5, -20, 0.01],
      options: { alpha: 0.25, lineSearch: 'none', lambda0: 'auto' },
      limits: false,
      cursor: 7,
      granularity: 'event' as const,
      overlays: ['frames' as const],
    };
    const q = writeState(s, base);
    const { state, problems } = readState(new URLSearchParams(q.toString()), base, 3);
    expect(problems).toEqual([]);
    expect(state).toEqual(s);
  });

  it('writes the θ-space panel only where it differs from the chain’s default, and its DOFs', () => {
    const two = defaultState('arm2', [1, 1, 0], [20, 40], true);
    expect(writeState(two, two).has('ts')).toBe(false);
    const off = writeState({ ...two, thetaSpace: false }, two);
    expect(off.get('ts')).toBe('off');
    const slice = { ...base, thetaSpace: true, thetaDofs: [2, 0] as [number, number] };
    const q = writeState(slice, base);
    expect(q.get('ts')).toBe('on');
    expect(q.get('dofs')).toBe('2,0');
    expect(readState(q, base, 3).state).toEqual(slice);
  });

  it('leaves defaults out of the link', () => {
    expect(writeState(base, base).toString()).toBe('chain=arm3&solver=lm&target=1.2%2C1%2C0');
  });
});

describe('readState', () => {
  it('refuses θ-space DOFs that are not two different indices of the chain', () => {
    for (const bad of ['1', '1,1', '0,3', '0,x', '-1,0']) {
      const { state, problems } = readState(new URLSearchParams(`dofs=${bad}`), base, 3);
      expect(state.thetaDofs).toBeNull();
      expect(problems[0]).toMatch(/^dofs: /);
    }
    expect(readState(new URLSearchParams('ts=maybe'), base, 3).problems).toEqual([
      'ts: expected on or off, got "maybe"',
    ]);
  });

  it('reports each bad field and keeps its default', () => {
    const { state, problems } = readState(
      new URLSearchParams('solver=lmm&target=1,x,0&theta0=1,2&t=-1&show=frames,nope'),
      base,
      3,
    );
    expect(problems).toEqual([
      'solver: unknown solver "lmm" (expected one of two-joint, ccd, gd, gn, lm)',
      'target: "x" is not a number',
      'theta0: expected 3 angles (one per DOF), got 2',
      't: expected an event index ≥ 0, got -1',
      'show: unknown overlay "nope" (expected frames, hinges, workspace, jacobian, residual, ghost, ellipsoid, labels)',
    ]);
    expect(state).toEqual(base);
  });
});

describe('parseRoute', () => {
  it('splits the hash into path segments and merges the page query under the hash query', () => {
    const r = parseRoute('#/lesson/ccd/3?t=4&bvh=b.bvh', '?bvh=a.bvh&x=1');
    expect(r.path).toEqual(['lesson', 'ccd', '3']);
    expect(r.query.get('bvh')).toBe('b.bvh');
    expect(r.query.get('x')).toBe('1');
    expect(r.query.get('t')).toBe('4');
  });

  it('reads back what formatRoute writes, with commas kept readable', () => {
    const q = new URLSearchParams({ target: '1,2,3', chain: 'arm2' });
    const h = formatRoute(['playground'], q);
    expect(h).toBe('#/playground?target=1,2,3&chain=arm2');
    expect(parseRoute(h).query.get('target')).toBe('1,2,3');
  });
});

describe('texNumber', () => {
  it('writes fixed notation for ordinary values and ×10ⁿ for tiny and huge ones, never NaN', () => {
    expect(texNumber(0.123456)).toBe('0.123');
    expect(texNumber(-2.5)).toBe('-2.5');
    expect(texNumber(1.5e-7)).toBe('1.5\\times 10^{-7}');
    expect(texNumber(2e6)).toBe('2\\times 10^{6}');
    expect(texNumber(0)).toBe('0');
    expect(texNumber(Number.NaN)).toBe('\\text{--}');
    expect(texNumber(-Infinity)).toBe('-\\infty');
  });
});

describe('texVector', () => {
  it('elides the middle of a long vector with a row of dots', () => {
    const t = texVector([1, 2, 3, 4, 5, 6, 7, 8, 9, 10], 3, 5);
    expect(t).toBe('\\begin{bmatrix}1\\\\2\\\\\\vdots\\\\9\\\\10\\end{bmatrix}');
  });
});
