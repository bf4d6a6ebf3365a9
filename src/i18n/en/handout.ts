/** The handout's words in English. */
export const handout = {
  noSuchTitle: 'No such handout · Kinelab',
  oneTitle: (title: string) => `Handout: ${title} · Kinelab`,
  allTitle: 'Handout: every lesson · Kinelab',
  cannotDraw: (message: string) => `The handout cannot draw the lessons: ${message}`,
  drawing: (drawn: string, total: string) => `Drawing the stills: ${drawn} of ${total}…`,
  ready: (total: string) => `${total} steps, ready to print.`,
  print: 'Print',
  printTitle: 'Print the handout (A4)',
  allLessons: 'All lessons',
  backToLesson: 'Back to the lesson',
  everyLesson: 'Handout of every lesson',
  formula: 'The formula at the step',
  still: (n: string, title: string) => `The scene of step ${n}: ${title}`,
  stepFallback: (n: string) => `Step ${n}`,
  open: 'open',
  /** The lesson's `lecture:` line, as the source writes it. */
  lecture: (text: string) => text,
};
