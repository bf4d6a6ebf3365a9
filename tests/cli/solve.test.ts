import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { afterAll, describe, expect, it } from 'vitest';
import { AnimationMixer, Object3D, Vector3, type Bone } from 'three';
import { BVHLoader } from 'three/examples/jsm/loaders/BVHLoader.js';
import { seededRandom } from '../test-utils';
import { main } from '../../src/cli/main';
import { makeClip, poseAtFrame, readBvh, writeBvh, type BvhJointSpec } from '../../src/bvh';
import { createFkState, forwardKinematics } from '../../src/kinematics';
import { readTargetsCsv } from '../../src/cli/commands/solve';
import { JsonLines, numberText } from '../../src/cli/commands/solve-output';

const FILE = (name: string): string => fileURLToPath(new URL(`../fixtures/bvh/${name}`, import.meta.url));
const WALK = FILE('games105_walk60.bvh');
const dir = mkdtempSync(join(tmpdir(), 'kinelab-solve-'));
afterAll(() => rmSync(dir, { recursive: true, force: true }));

async function run(...args: string[]): Promise<{ code: number; stdout: string; stderr: string }> {
  let stdout = '',
    stderr = '';
  const code = await main(args, {
    stdout: (t) => {
      stdout += t;
    },
    stderr: (t) => {
      stderr += t;
    },
  });
  return { code, stdout, stderr };
}

/** World position of a joint at frame k by three.js alone: its BVHLoader reads the file, its mixer plays it. */
function threePosition(text: string, joint: string, frame: number): Vector3 {
  const { skeleton, clip } = new BVHLoader().parse(text);
  const bones: Bone[] = skeleton.bones;
  const root = new Object3D() as Object3D & { bones: Bone[] };
  root.bones = bones;
  root.add(bones[0]);
  const mixer = new AnimationMixer(root);
  mixer.clipAction(clip).play();
  mixer.setTime(frame * readBvh(text).frameTime);
  root.updateMatrixWorld(true);
  return bones.find((b) => b.name === joint)!.getWorldPosition(new Vector3());
}

const walk = readFileSync(WALK, 'utf8');
const clip = readBvh(walk);
const wristAt = (theta: ArrayLike<number>): number[] => {
  const fk = forwardKinematics(clip.skeleton, theta, createFkState(clip.skeleton));
  const k = clip.skeleton.joints.findIndex((j) => j.name === 'lWrist');
  return Array.from(fk.p.subarray(3 * k, 3 * k + 3));
};

/** θ at frame 0 with the DOFs a solve printed put in by name (rotations in degrees; no positions move without a pinned base). */
const clipPose = (dofs: Record<string, number>): Float64Array => {
  const theta = poseAtFrame(clip, 0);
  for (const [name, v] of Object.entries(dofs))
    theta[clip.skeleton.dofs.findIndex((d) => d.name === name)] = (v * Math.PI) / 180;
  return theta;
};

describe('kinelab solve', () => {
  it('solves with LM by default and prints status, iterations, error, effector and the DOFs by name', async () => {
    const { code, stdout, stderr } = await run('solve', WALK, '--effector', 'lWrist', '--target', '0.3,1.0,0.3');
    expect(stderr).toBe('');
    expect(code).toBe(0);
    expect(stdout.endsWith('\n')).toBe(true);
    const r = JSON.parse(stdout);
    expect(r.status).toBe('converged');
    expect(r.error).toBeLessThan(1e-6);
    expect(r.effector).toBeCloseToArray([0.3, 1.0, 0.3], 1e-6);
    // The path from the root to the wrist turns: root rotations, spine, clavicle, shoulder, elbow, wrist.
    expect(Object.keys(r.dofs)).toContain('RootJoint.Xrotation');
    expect(Object.keys(r.dofs)).toContain('lElbow.Yrotation');
    expect(Object.keys(r.dofs)).not.toContain('RootJoint.Xposition');
    expect(Object.keys(r.dofs)).not.toContain('rHip.Xrotation');
    // The printed degrees, put back into the frame, reach the target.
    const theta = poseAtFrame(clip, 0);
    for (const [name, deg] of Object.entries(r.dofs as Record<string, number>))
      theta[clip.skeleton.dofs.findIndex((d) => d.name === name)] = (deg * Math.PI) / 180;
    expect(wristAt(theta)).toBeCloseToArray([0.3, 1.0, 0.3], 1e-6);
  });

  it('writes the clip back with frame N replaced and every other value untouched, as three.js reads it', async () => {
    const out = join(dir, 'solved.bvh');
    const { code, stdout } = await run(
      'solve',
      WALK,
      '--effector',
      'lWrist',
      '--target',
      '0.35,1.05,0.25',
      '--frame',
      '7',
      '--solver',
      'two-joint',
      '--base',
      'lShoulder',
      '--out',
      out,
    );
    expect(code).toBe(0);
    expect(JSON.parse(stdout).status).toBe('converged');
    const text = readFileSync(out, 'utf8');
    const solved = readBvh(text);
    const C = clip.channelCount;
    let changed = 0;
    for (let i = 0; i < clip.motion.length; i++) {
      if (solved.motion[i] === clip.motion[i]) continue;
      changed++;
      // Only frame 7's shoulder and elbow channels change.
      expect(Math.floor(i / C)).toBe(7);
      expect(
        clip.channels[i % C].joint === clip.skeleton.joints.findIndex((j) => j.name === 'lShoulder') ||
          clip.channels[i % C].joint === clip.skeleton.joints.findIndex((j) => j.name === 'lElbow'),
      ).toBe(true);
    }
    expect(changed).toBeGreaterThan(0);
    expect(changed).toBeLessThanOrEqual(6);
    expect(wristAt(poseAtFrame(solved, 7))).toBeCloseToArray([0.35, 1.05, 0.25], 1e-9);
    // An independent FK: three.js's own loader and mixer, in float32.
    const p = threePosition(text, 'lWrist', 7);
    expect([p.x, p.y, p.z]).toBeCloseToArray([0.35, 1.05, 0.25], 1e-5);
  });

  it('keeps a base that is not an ancestor fixed in the world and moves the root', async () => {
    const out = join(dir, 'pinned.bvh');
    const { code, stdout } = await run(
      'solve',
      WALK,
      '--effector',
      'lWrist',
      '--target',
      '0.3,1.0,0.3',
      '--base',
      'lAnkle',
      '--frame',
      '20',
      '--out',
      out,
    );
    expect(code).toBe(0);
    const r = JSON.parse(stdout);
    expect(r.status).toBe('converged');
    expect(Object.keys(r.dofs)).toContain('RootJoint.Xposition');
    const solved = readBvh(readFileSync(out, 'utf8'));
    const ankle = clip.skeleton.joints.findIndex((j) => j.name === 'lAnkle');
    const before = forwardKinematics(clip.skeleton, poseAtFrame(clip, 20), createFkState(clip.skeleton));
    const after = forwardKinematics(solved.skeleton, poseAtFrame(solved, 20), createFkState(solved.skeleton));
    expect(after.p.subarray(3 * ankle, 3 * ankle + 3)).toBeCloseToArray(
      before.p.subarray(3 * ankle, 3 * ankle + 3),
      1e-9,
    );
    expect(wristAt(poseAtFrame(solved, 20))).toBeCloseToArray([0.3, 1.0, 0.3], 1e-6);
  });

  it('writes the trace of the solve as JSON', async () => {
    const trace = join(dir, 'trace.json');
    const { code, stdout } = await run(
      'solve',
      WALK,
      '--effector',
      'lWrist',
      '--target',
      '0.3,1.0,0.3',
      '--solver',
      'ccd',
      '--max-iter',
      '50',
      '--trace',
      trace,
    );
    expect(code).toBe(0);
    const t = JSON.parse(readFileSync(trace, 'utf8'));
    const r = JSON.parse(stdout);
    expect(t.solver).toBe('ccd');
    expect(t.status).toBe(r.status);
    expect(t.iterations).toBe(r.iterations);
    expect(t.events[0].type).toBe('start');
    expect(t.events.filter((e: { type: string }) => e.type === 'ccd-joint').length).toBeGreaterThan(0);
    expect(t.events.at(-1).error).toBe(r.error);
  });

  it("runs LM in its trust-region form with ball joints on SO(3) by default; --lm-form damped --lm-rotations euler is the lecture's first form", async () => {
    const fast = join(dir, 'fast.json'),
      textbook = join(dir, 'textbook.json');
    const a = await run('solve', WALK, '--effector', 'lWrist', '--target', '0.3,1.0,0.3', '--trace', fast);
    const b = await run(
      'solve',
      WALK,
      '--effector',
      'lWrist',
      '--target',
      '0.3,1.0,0.3',
      '--lm-form',
      'damped',
      '--lm-rotations',
      'euler',
      '--trace',
      textbook,
    );
    for (const [r, file, form] of [
      [a, fast, 'trust-region'],
      [b, textbook, 'damped'],
    ] as const) {
      expect(r.code).toBe(0);
      const out = JSON.parse(r.stdout);
      expect(out.status).toBe('converged');
      expect(wristAt(clipPose(out.dofs))).toBeCloseToArray([0.3, 1.0, 0.3], 1e-6);
      const trials = JSON.parse(readFileSync(file, 'utf8')).events.filter(
        (e: { type: string }) => e.type === 'lm-trial',
      );
      expect(trials.every((e: { form: string }) => e.form === form)).toBe(true);
      expect(
        trials.every((e: { rotations?: string }) => e.rotations === (form === 'damped' ? undefined : 'local')),
      ).toBe(true);
    }
    // A pinned base cannot step on SO(3): auto falls back to the Euler steps, local says why.
    expect(
      JSON.parse(
        (await run('solve', WALK, '--effector', 'lWrist', '--target', '0.3,1.0,0.3', '--base', 'lAnkle')).stdout,
      ).status,
    ).toBe('converged');
    const local = await run(
      'solve',
      WALK,
      '--effector',
      'lWrist',
      '--target',
      '0.3,1.0,0.3',
      '--base',
      'lAnkle',
      '--lm-rotations',
      'local',
    );
    expect(local.code).toBe(2);
    expect(local.stderr).toMatch(/--solver lm: .*rotations 'local'.*base "lAnkle" is pinned/);
  });

  it('stops at --tol (a distance in file units) and --max-iter', async () => {
    const loose = JSON.parse(
      (await run('solve', WALK, '--effector', 'lWrist', '--target', '0.3,1.0,0.3', '--solver', 'ccd', '--tol', '0.01'))
        .stdout,
    );
    expect(loose.status).toBe('converged');
    expect(loose.error).toBeLessThan(0.01);
    expect(loose.error).toBeGreaterThan(1e-4);
    const short = JSON.parse(
      (await run('solve', WALK, '--effector', 'lWrist', '--target', '0.3,1.0,0.3', '--solver', 'gd', '--max-iter', '2'))
        .stdout,
    );
    expect(short.status).toBe('max-iterations');
    expect(short.iterations).toBe(2);
  });

  it('solves several effectors jointly', async () => {
    const { code, stdout } = await run(
      'solve',
      WALK,
      '--effector',
      'lWrist',
      '--target',
      '0.3,1.0,0.3',
      '--effector',
      'rWrist',
      '--target=-0.3,1.1,0.2',
    );
    expect(code).toBe(0);
    const r = JSON.parse(stdout);
    expect(r.status).toBe('converged');
    expect(r.effectors.lWrist).toBeCloseToArray([0.3, 1.0, 0.3], 1e-6);
    expect(r.effectors.rWrist).toBeCloseToArray([-0.3, 1.1, 0.2], 1e-6);
  });

  it('reports an unreachable target with the nearest reachable point', async () => {
    const r = JSON.parse(
      (
        await run(
          'solve',
          WALK,
          '--effector',
          'lWrist',
          '--target',
          '3,1,0.3',
          '--base',
          'lShoulder',
          '--solver',
          'two-joint',
        )
      ).stdout,
    );
    expect(r.status).toBe('unreachable');
    expect(r.nearest).toBeCloseToArray(r.effector, 1e-9);
    expect(r.error).toBeGreaterThan(2);
  });

  it('solves each target of --targets from the same start pose, one JSON line each', async () => {
    const csv = join(dir, 'targets.csv');
    writeFileSync(csv, '# x,y,z\n0.3,1.0,0.3\n\n0.2,1.1,0.2\r\n0.1, 1.2, 0.3\n');
    const { code, stdout } = await run('solve', WALK, '--effector', 'lWrist', '--targets', csv, '--solver', 'ccd');
    expect(code).toBe(0);
    const lines = stdout
      .trim()
      .split('\n')
      .map((l) => JSON.parse(l));
    expect(lines.length).toBe(3);
    expect(lines.map((l) => l.status)).toEqual(['converged', 'converged', 'converged']);
    expect(lines[2].effector).toBeCloseToArray([0.1, 1.2, 0.3], 1e-6);
    // Same start pose: the second line equals a solve of that target alone.
    const alone = JSON.parse(
      (await run('solve', WALK, '--effector', 'lWrist', '--target', '0.2,1.1,0.2', '--solver', 'ccd')).stdout,
    );
    expect(lines[1]).toEqual(alone);
  });

  it("prints and writes each rotation within half a turn of the frame's value, the same pose as the solve found", async () => {
    // A straight 10-bone ball chain: LM's first steps from it turn joints by several radians.
    const specs: BvhJointSpec[] = [];
    for (let i = 0; i < 10; i++)
      specs.push({
        name: `b${i}`,
        parent: i - 1,
        offset: [i === 0 ? 0 : 1, 0, 0],
        channels: ['Xrotation', 'Yrotation', 'Zrotation'],
      });
    specs.push({ parent: 9, offset: [1, 0, 0], endSite: true });
    const file = join(dir, 'chain10.bvh');
    writeFileSync(file, writeBvh(makeClip(specs, new Float64Array(30), 1, 1 / 30)));
    const csv = join(dir, 'chain-targets.csv');
    writeFileSync(csv, '-3.2,4.3,-2.8\n-3.7,2.5,-1.5\n2.2,0.24,0.49\n');
    const out = join(dir, 'chain-solved.bvh');
    const lines = (await run('solve', file, '--effector', 'b9_end', '--targets', csv)).stdout
      .trim()
      .split('\n')
      .map((l) => JSON.parse(l));
    const one = JSON.parse(
      (await run('solve', file, '--effector', 'b9_end', '--target', '-3.2,4.3,-2.8', '--out', out)).stdout,
    );
    const targets = [
      [-3.2, 4.3, -2.8],
      [-3.7, 2.5, -1.5],
      [2.2, 0.24, 0.49],
    ];
    const solved = readBvh(readFileSync(out, 'utf8'));
    const fk = createFkState(solved.skeleton);
    for (const [i, line] of lines.entries()) {
      expect(line.status).toBe('converged');
      const degrees = Object.values(line.dofs as Record<string, number>);
      for (const v of degrees) expect(Math.abs(v)).toBeLessThanOrEqual(180 + 1e-9);
      // The printed angles put the tip on the target: only whole turns were taken out.
      const theta = Float64Array.from(degrees, (v) => (v * Math.PI) / 180);
      forwardKinematics(solved.skeleton, theta, fk);
      const tip = solved.skeleton.jointCount - 1;
      expect(Array.from(fk.p.subarray(3 * tip, 3 * tip + 3))).toBeCloseToArray(targets[i], 1e-6);
    }
    // --out writes those same angles.
    expect(Array.from(solved.motion)).toBeCloseToArray(Object.values(one.dofs as Record<string, number>), 1e-9);
  });

  it('refuses bad input with one line on stderr and exit 2', async () => {
    const cases: [string[], RegExp][] = [
      [['--effector', 'lWristX', '--target', '1,1,1'], /--effector: no joint named "lWristX"/],
      [['--effector', 'lWrist', '--target', '1,1'], /--target must be three numbers x,y,z/],
      [['--effector', 'lWrist', '--target', '1,a,1'], /"a" in "1,a,1" is not a number/],
      [
        ['--effector', 'lWrist', '--target', '1,1,1', '--frame', '182'],
        /--frame 182: the clip has 182 frames, 0 to 181/,
      ],
      [['--effector', 'lWrist', '--target', '1,1,1', '--base', 'lWrist'], /--base "lWrist" is the effector itself/],
      [['--effector', 'lWrist', '--target', '1,1,1', '--base', 'nope'], /--base: no joint named "nope"/],
      [
        ['--effector', 'lWrist', '--target', '1,1,1', '--solver', 'two-joint'],
        /two-joint needs --base to be the effector's grandparent: --base lShoulder/,
      ],
      [['--effector', 'lWrist', '--target', '1,1,1', '--solver', 'newton'], /--solver must be/],
      [['--effector', 'lWrist'], /each --effector needs its --target/],
      [['--target', '1,1,1'], /--effector NAME is required/],
      [['--effector', 'lWrist', '--target', '1,1,1', '--max-iter=-1'], /--max-iter must be at least 0/],
      [['--effector', 'lWrist', '--target', '1,1,1', '--tol', 'x'], /--tol must be a number/],
      [['--effector', 'lWrist', '--targets', 'x.csv', '--out', 'o.bvh'], /cannot be used with --targets/],
      [['--effector', 'lWrist', '--target', '1,1,1', '--lm-form', 'newton'], /--lm-form must be/],
      [['--effector', 'lWrist', '--target', '1,1,1', '--lm-rotations', 'quaternion'], /--lm-rotations must be/],
      [
        ['--effector', 'lWrist', '--target', '1,1,1', '--solver', 'ccd', '--lm-form', 'damped'],
        /--lm-form is for --solver lm/,
      ],
    ];
    for (const [args, message] of cases) {
      const { code, stdout, stderr } = await run('solve', WALK, ...args);
      expect(code, args.join(' ')).toBe(2);
      expect(stdout).toBe('');
      expect(stderr.split('\n').length, stderr).toBe(2);
      expect(stderr).toMatch(message);
    }
  });

  it('reports a bad targets file as FILE:LINE:COLUMN and exit 1', async () => {
    const csv = join(dir, 'bad.csv');
    writeFileSync(csv, '0.1,0.2,0.3\n0.1,,0.3\n');
    const { code, stderr } = await run('solve', WALK, '--effector', 'lWrist', '--targets', csv);
    expect(code).toBe(1);
    expect(stderr).toBe(`${csv}:2:5: "" is not a finite number\n`);
  });
});

describe('readTargetsCsv', () => {
  it('reads one x,y,z per line, skipping blank lines and comments, with a BOM and CRLF', () => {
    expect(readTargetsCsv('t.csv', '\uFEFF1,2,3\r\n# c\n\n-1e-3, .5 ,4\n')).toEqual([
      [1, 2, 3],
      [-0.001, 0.5, 4],
    ]);
    expect(() => readTargetsCsv('t.csv', '1,2,3,4\n')).toThrow(/expected three numbers x,y,z, found 4 fields/);
    expect(() => readTargetsCsv('t.csv', '\n# nothing\n')).toThrow(/no targets/);
  });

  it('reads zeros, spaces and comments with commas the same on its quick and careful paths', () => {
    expect(readTargetsCsv('t.csv', '0,1,2\n 1 , 2,3\r\n  # a,b,c\n-0,0.5,1e2\n')).toEqual([
      [0, 1, 2],
      [1, 2, 3],
      [-0, 0.5, 100],
    ]);
    expect(() => readTargetsCsv('t.csv', '1,2,3\n1, ,3\n')).toThrow(/"" is not a finite number/);
    expect(() => readTargetsCsv('t.csv', '1,2,3\n1,2,x\n')).toThrow(/"x" is not a finite number/);
    expect(() => readTargetsCsv('t.csv', '1,2,3\n1,2,3,\n')).toThrow(/found 4 fields/);
  });
});

describe('numberText', () => {
  it('prints every double as String(x) does: random bit patterns, degrees, decimals, powers of two and ten', () => {
    const rand = seededRandom(7);
    const bits = new Float64Array(1),
      words = new Uint32Array(bits.buffer);
    const values: number[] = [];
    for (let i = 0; i < 60000; i++) {
      words[0] = Math.floor(rand() * 2 ** 32);
      words[1] = Math.floor(rand() * 2 ** 32);
      if (Number.isFinite(bits[0])) values.push(bits[0]);
      values.push((rand() - 0.5) * 1440, (rand() - 0.5) * 10 ** (Math.floor(rand() * 40) - 20));
    }
    for (let i = -1074; i < 1024; i++) values.push(2 ** i, -(2 ** i), 3 * 2 ** (i - 2));
    for (let i = -30; i < 25; i++)
      values.push(10 ** i, Number(`1e${i}`), 1.5 * 10 ** i, Number(`9.999999999999999e${i}`), Number(`123456789e${i}`));
    for (let i = 0; i < 5000; i++) values.push(i, i / 10, i / 3, -i / 7, i * 1e-7, 90 - i / 100);
    values.push(
      0.1,
      0.30000000000000004,
      1e21,
      1e-7,
      5e-324,
      Number.MAX_VALUE,
      Number.MIN_VALUE,
      2 ** 53 + 2,
      1.736314972858099e-8,
      725.2571893202754,
    );
    let mismatches = 0;
    for (const x of values) if (numberText(x) !== String(x)) mismatches++;
    expect(mismatches).toBe(0);
    expect(values.length).toBeGreaterThan(180000);
  });

  it('prints −0 as 0 and NaN and ±Infinity as null, as JSON does', () => {
    expect([numberText(-0), numberText(0), numberText(NaN), numberText(Infinity), numberText(-Infinity)]).toEqual([
      '0',
      '0',
      'null',
      'null',
      'null',
    ]);
  });
});

describe('JsonLines', () => {
  it('hands over whole lines in large chunks and reads back as the JSON it stands for', () => {
    const chunks: string[] = [];
    const out = new JsonLines((t) => chunks.push(t), 256);
    out.notAscii();
    const rand = seededRandom(3);
    const expected: unknown[] = [];
    for (let i = 0; i < 200; i++) {
      const v = [(rand() - 0.5) * 1e3, rand() * 1e-9, -rand()];
      out.text('{"i":');
      out.int(i);
      out.text(',"v":[');
      out.number(v[0]);
      out.byte(44);
      out.number(v[1]);
      out.byte(44);
      out.number(v[2]);
      out.text('],');
      out.bytes(JsonLines.utf8('"naïve":'));
      out.number(-0);
      out.text('}');
      out.endLine();
      expect(out.length).toBeLessThan(256 + 200);
      expected.push({ i, v, naïve: 0 });
    }
    out.flush();
    expect(chunks.length).toBeGreaterThan(20);
    for (const c of chunks) expect(c.endsWith('\n')).toBe(true);
    const text = chunks.join('');
    expect(
      text
        .trim()
        .split('\n')
        .map((l) => JSON.parse(l)),
    ).toEqual(expected);
  });

  it('hands whole chunks to a byte sink and never writes into a chunk it gave away', () => {
    const chunks: Uint8Array[] = [];
    const copies: string[] = [];
    const out = new JsonLines(
      () => {
        throw new Error('text sink used');
      },
      256,
      (b) => {
        chunks.push(b);
        copies.push(Buffer.from(b).toString('utf8'));
      },
    );
    const expected: string[] = [];
    for (let i = 0; i < 100; i++) {
      out.text('{"i":');
      out.int(i);
      out.text(',"x":');
      out.number(i / 7);
      out.bytes(JsonLines.utf8(',"ü":1}'));
      out.endLine();
      expected.push(`{"i":${i},"x":${String(i / 7)},"ü":1}`);
    }
    out.flush();
    expect(chunks.length).toBeGreaterThan(5);
    // Each chunk still holds what it held when handed over: no later line overwrote it.
    expect(chunks.map((b) => Buffer.from(b).toString('utf8'))).toEqual(copies);
    expect(new Set(chunks.map((b) => b.buffer)).size).toBe(chunks.length);
    expect(copies.join('')).toBe(`${expected.join('\n')}\n`);
  });
});
