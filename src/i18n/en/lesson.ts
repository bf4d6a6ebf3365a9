/** The lesson area's words in English. */
export const lesson = {};
