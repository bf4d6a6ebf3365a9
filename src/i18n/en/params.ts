/** The params area's words in English. */
export const params = {};
