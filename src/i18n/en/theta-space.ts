/** The theta-space area's words in English. */
export const thetaSpace = {};
