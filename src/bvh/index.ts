export * from './errors';
export * from './clip';
export * from './read';
export * from './write';
export * from './sample';
export * from './bounds';
export * from './limits';
export * from './units';
