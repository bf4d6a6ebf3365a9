// The peer of `kinelab solve --targets` in bench/solve-cli.bench.ts: a plain Node
// script that runs three.js's CCDIKSolver (ik.iteration = 100) on a chain of N unit
// bones (3-DOF, along +x) for every x,y,z line of a CSV file, each from the straight
// rest pose, and prints one JSON line per target like kinelab does (status, error,
// effector, and each bone's rotation as XYZ Euler angles in degrees).
// Usage: node bench/ccdik-targets.mjs BONES FILE.csv
import { readFileSync } from 'node:fs';
import { Bone, BufferGeometry, Euler, MeshBasicMaterial, Skeleton, SkinnedMesh, Vector3 } from 'three';
import { CCDIKSolver } from 'three/examples/jsm/animation/CCDIKSolver.js';

const n = Number(process.argv[2]);
const lines = readFileSync(process.argv[3], 'utf8').split('\n');
const bones = [];
for (let i = 0; i <= n; i++) {
  const b = new Bone();
  if (i > 0) {
    b.position.set(1, 0, 0);
    bones[i - 1].add(b);
  }
  bones.push(b);
}
const target = new Bone();
const mesh = new SkinnedMesh(new BufferGeometry(), new MeshBasicMaterial());
mesh.add(bones[0]);
mesh.add(target);
mesh.bind(new Skeleton([...bones, target]));
const links = [];
for (let i = n - 1; i >= 0; i--) links.push({ index: i });
const solver = new CCDIKSolver(mesh, [{ target: n + 1, effector: n, links, iteration: 100 }]);
const tip = new Vector3();
const euler = new Euler();
const deg = 180 / Math.PI;
const out = [];
let size = 0;
for (const line of lines) {
  const t = line.split(',').map(Number);
  if (t.length !== 3 || !t.every(Number.isFinite)) continue;
  for (const b of bones) b.quaternion.identity();
  target.position.set(t[0], t[1], t[2]);
  mesh.updateMatrixWorld(true);
  solver.update();
  tip.setFromMatrixPosition(bones[n].matrixWorld);
  const error = Math.hypot(tip.x - t[0], tip.y - t[1], tip.z - t[2]);
  const dofs = {};
  for (let i = 0; i < n; i++) {
    euler.setFromQuaternion(bones[i].quaternion, 'XYZ');
    dofs[`bone${i}.Xrotation`] = euler.x * deg;
    dofs[`bone${i}.Yrotation`] = euler.y * deg;
    dofs[`bone${i}.Zrotation`] = euler.z * deg;
  }
  const text = `${JSON.stringify({ status: error <= 1e-6 ? 'converged' : 'max-iterations', error, effector: [tip.x, tip.y, tip.z], dofs })}\n`;
  out.push(text);
  size += text.length;
  if (size > 1 << 20) {
    process.stdout.write(out.join(''));
    out.length = 0;
    size = 0;
  }
}
process.stdout.write(out.join(''));
