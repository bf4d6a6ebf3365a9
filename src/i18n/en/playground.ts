/** The playground area's words in English. */
export const playground = {};
