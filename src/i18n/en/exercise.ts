/** The exercise area's words in English. */
export const exercise = {};
