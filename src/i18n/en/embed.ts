/** The embed area's words in English. */
export const embed = {};
