import type { Messages } from '../messages';

export const notation: Messages['notation'] = {};
