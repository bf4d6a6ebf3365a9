/**
 * The motion view's words in English: the toolbar, loading and its errors, playback, the joint
 * hierarchy and the 3D view's keys; the IK panels' words (motion-ik.ts) and why a URL cannot be
 * opened (motion-url.ts). BVH joint names from files and the files' own errors are not here.
 */
import { motionIk } from './motion-ik';
import { motionUrl } from './motion-url';

export const motion = {
  toolbar: {
    open: 'Open BVH file…',
    openLabel: 'Open a BVH file',
    builtIn: 'built-in…',
    builtInLabel: 'Open a built-in motion',
    builtIns: { walk: 'Walk (built in)', wave: 'Wave (built in)' } as Readonly<Record<string, string>>,
    drop: 'or drop a .bvh file on the view',
    /** Over the view while a file is dragged onto it. */
    dropHere: 'Drop a .bvh file to open it',
    body: ' Body',
    bodyTitle: 'Draw a body around the skeleton (B); the joints stay in front to pick',
    undo: 'Undo',
    redo: 'Redo',
    undoTitle: (edit: string) => `Undo: ${edit} (Ctrl+Z)`,
    redoTitle: (edit: string) => `Redo: ${edit} (Ctrl+Shift+Z)`,
    nothingToUndo: 'Nothing to undo',
    nothingToRedo: 'Nothing to redo',
    export: 'Export BVH',
    exporting: 'Exporting…',
    exportFailed: (message: string) => `export failed: ${message}`,
    summary: (joints: string, dofs: string, frames: string, fps: string) =>
      `${joints} joints, ${dofs} DOFs, ${frames} frames at ${fps} fps`,
  },
  load: {
    parsing: (what: string) => `Parsing ${what}…`,
    reading: (what: string, loaded: string, total: string) => `Reading ${what}: ${loaded} of ${total} MB`,
    opening: (what: string) => `Opening ${what}…`,
    failed: 'The file could not be opened:',
    stillLoaded: (name: string) => `“${name}” is still loaded.`,
    dismiss: 'Dismiss',
    /** The toast of a file that failed: the error as the file's reader gives it. */
    toast: (error: string) => error,
  },
  playback: {
    label: 'Motion playback',
    scrub: 'Frame',
    loop: ' loop',
    follow: ' follow root',
    frame: 'frame',
    describe: (frame: string, last: string, time: string) => `frame ${frame} / ${last} · ${time} s`,
  },
  hierarchy: {
    heading: (joints: string, dofs: string) => `Hierarchy · ${joints} joints, ${dofs} DOFs`,
    dofs: (n: number, channels: string) => `${n} DOF${n === 1 ? '' : 's'}: ${channels}`,
    more: (n: string) => `… and ${n} more joints (click one in the scene to see it above).`,
    clickJoint: 'Click a joint (here or in the scene) to see its Qᵢ and pᵢ.',
    quaternion: 'Qᵢ (x y z w)',
    matrix: 'Qᵢ as R',
  },
  /** The 3D view's accessible name: what its keys do. */
  viewKeys:
    '3D view of the character. Left and right arrows step one frame, Home and End jump, space plays. ' +
    'With an effector chosen, A and D move its IK handle along x, S and W along y, Q and E along z ' +
    '(Shift for a finer step); the new target is announced.',
  ik: motionIk,
  url: motionUrl,
};
