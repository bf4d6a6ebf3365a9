import type { Messages } from '../messages';

export const thetaSpace: Messages['thetaSpace'] = {};
