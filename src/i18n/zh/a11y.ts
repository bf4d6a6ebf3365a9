import type { Messages } from '../messages';

export const a11y: Messages['a11y'] = {};
