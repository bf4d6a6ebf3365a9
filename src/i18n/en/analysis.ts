/** The analysis area's words in English. */
export const analysis = {};
