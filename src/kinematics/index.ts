export * from './units';
export * from './quat';
export * from './rotation';
export * from './skeleton';
export * from './fk';
export * from './fk-steps';
export * from './orientation';
export * from './chains';
