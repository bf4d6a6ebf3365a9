/** The explain area's words in English. */
export const explain = {};
