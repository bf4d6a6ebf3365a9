import type { Messages } from '../messages';

export const motion: Messages['motion'] = {};
