/** The presenter area's words in English. */
export const presenter = {};
