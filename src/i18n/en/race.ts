/** The race area's words in English. */
export const race = {};
