import type { Messages } from '../messages';

export const plots: Messages['plots'] = {};
