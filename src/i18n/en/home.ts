/** The home area's words in English. */
export const home = {};
