/** The notation area's words in English. */
export const notation = {};
