import type { Messages } from '../messages';

export const params: Messages['params'] = {};
