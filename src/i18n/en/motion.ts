/** The motion area's words in English. */
export const motion = {};
