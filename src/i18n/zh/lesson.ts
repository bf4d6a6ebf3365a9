import type { Messages } from '../messages';

export const lesson: Messages['lesson'] = {};
