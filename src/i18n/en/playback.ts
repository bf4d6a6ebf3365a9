/** The playback bar's words in English. */
export const playback = {
  label: 'Playback of the recorded solve',
  start: 'Jump to the start (Home)',
  back: 'Step back (←)',
  play: 'Play / pause (space)',
  forward: 'Step forward (→)',
  end: 'Jump to the end (End)',
  position: 'Trace position',
  speed: 'speed',
  stepBy: 'step by',
  stepByTitle: 'Step by iteration or by the method’s finer events',
  iteration: 'iteration',
};
