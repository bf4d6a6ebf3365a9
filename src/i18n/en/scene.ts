/** The scene area's words in English. */
export const scene = {};
