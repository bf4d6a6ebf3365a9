/**
 * The analysis core (no DOM, no three.js): landscapes, basin maps, races, batch
 * statistics and conditioning, each runnable in a test, the CLI or a Web Worker.
 */
export * from './objective';
export * from './job';
export * from './grid';
export * from './landscape';
export * from './contours';
export * from './heatmap';
export * from './basin';
export * from './evaluations';
export * from './race';
export * from './batch';
export * from './svd-sorted';
export * from './conditioning';
export * from './status';
export * from './random';
export * from './theta-path';
