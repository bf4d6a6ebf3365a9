/** The presenter's words in English: the notes window and the projector's blank screen. */
export const presenter = {
  timer: 'Time since the talk started',
  restartTimer: 'Restart timer',
  previous: '← Previous',
  next: 'Next →',
  blank: 'Blank (B)',
  following: 'following the projector',
  notFound: 'projector not found: press P in the lesson window',
  blanked: ' · screen blanked',
  count: (title: string, step: string, count: string) => `${title} · step ${step} of ${count}`,
  stepFallback: (n: string) => `Step ${n}`,
  noNotes: 'No notes for this step.',
  nextStep: (title: string) => `Next: ${title}`,
  nextFallback: (n: string) => `step ${n}`,
  lastStep: 'This is the last step.',
  screenBlanked: 'Screen blanked: press B to show it again',
};
