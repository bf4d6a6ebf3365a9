/** The a11y area's words in English. */
export const a11y = {};
