import type { Messages } from '../messages';

export const basin: Messages['basin'] = {};
