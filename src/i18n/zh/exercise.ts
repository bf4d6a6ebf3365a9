import type { Messages } from '../messages';

export const exercise: Messages['exercise'] = {};
