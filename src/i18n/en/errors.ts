/** The errors area's words in English. */
export const errors = {};
