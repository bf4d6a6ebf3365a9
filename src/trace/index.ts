/** Recorded solver traces and the player that moves a cursor over them. */
export * from './trace';
export * from './player';
