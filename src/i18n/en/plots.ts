/** The plots area's words in English. */
export const plots = {};
