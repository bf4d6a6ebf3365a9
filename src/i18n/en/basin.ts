/** The basin area's words in English. */
export const basin = {};
