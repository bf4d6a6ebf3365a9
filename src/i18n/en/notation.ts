/** The notation page's words in English (the symbols' meanings are in src/explain/notation.ts, in every language). */
export const notation = {
  heading: 'Notation',
  lead:
    'The lecture’s symbols and how the lessons write them, and the places where the lecture prints a formula ' +
    'wrong, with the correct form and the lesson step that shows it.',
  symbols: 'Symbols',
  symbolsCaption: 'The lecture’s symbols and the lessons’',
  symbolHeads: { lecture: 'lecture', lessons: 'lessons', meaning: 'meaning', code: 'in code', see: 'see' },
  same: 'the same',
  corrections: 'The lecture’s typos and their corrections',
  correctionsCaption: 'Where the lecture prints a formula wrong',
  correctionHeads: { formula: 'formula', printed: 'the lecture prints', correct: 'correct', see: 'see' },
  compareSlides: 'compare your copy of the slides',
  /** Between two lesson links. */
  separator: ', ',
};
