import type { Messages } from '../messages';

export const playback: Messages['playback'] = {};
