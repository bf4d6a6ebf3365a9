import type { Messages } from '../messages';

export const scene: Messages['scene'] = {};
