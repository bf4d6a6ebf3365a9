import type { Messages } from '../messages';

export const handout: Messages['handout'] = {};
