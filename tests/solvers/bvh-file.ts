/** A real BVH file for a test, from tests/fixtures/bvh/ (the files and their licences). */
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { readBvh } from '../../src/bvh';
import type { BvhClip } from '../../src/bvh/clip';

/** The text of tests/fixtures/bvh/`name`. */
export function bvhText(name: string): string {
  return readFileSync(fileURLToPath(new URL(`../fixtures/bvh/${name}`, import.meta.url)), 'utf8');
}

/** The clip of `name` (see bvhText). */
export function bvhClip(name: string): BvhClip {
  return readBvh(bvhText(name));
}
