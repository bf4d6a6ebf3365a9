import type { Messages } from '../messages';

export const race: Messages['race'] = {};
