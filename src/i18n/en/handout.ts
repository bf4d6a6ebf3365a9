/** The handout area's words in English. */
export const handout = {};
