/** The playback area's words in English. */
export const playback = {};
