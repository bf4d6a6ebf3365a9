import type { Messages } from '../messages';

export const presenter: Messages['presenter'] = {};
