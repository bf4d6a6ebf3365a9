/**
 * A real BVH file for a test, read where it is: tests/fixtures/bvh/ when the project
 * carries it, else ../shared/data/bvh beside the repository. Nothing is copied.
 */
import { existsSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { readBvh } from '../../src/bvh';
import type { BvhClip } from '../../src/bvh/clip';

const PLACES = ['../fixtures/bvh/', '../../../shared/data/bvh/'];

/** The text of `name` from the first place that has it; throws naming both places otherwise. */
export function bvhText(name: string): string {
  for (const place of PLACES) {
    const path = fileURLToPath(new URL(place + name, import.meta.url));
    if (existsSync(path)) return readFileSync(path, 'utf8');
  }
  throw new Error(`${name} is in neither tests/fixtures/bvh nor ../shared/data/bvh`);
}

/** The clip of `name` (see bvhText). */
export function bvhClip(name: string): BvhClip {
  return readBvh(bvhText(name));
}
