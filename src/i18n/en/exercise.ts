/**
 * The exercise pages' words in English: the list, the page (statement, hints, editor, toolbar),
 * the result of a check, and the links to a lesson's exercises. The grader's own sentence is
 * rebuilt from its parts (result), so English reads exactly as the CLI prints it.
 */
export const exercise = {
  list: {
    heading: 'Exercises',
    intro: 'Write the lecture’s code yourself: each exercise checks your function on fixed and random cases.',
  },
  notFound: 'No such exercise',
  noSuch: (id: string, ids: string) => `There is no exercise “${id}”. The exercises are: ${ids}.`,
  crumbsAll: 'Exercises',
  fromLesson: ' · from ',
  lessonLink: (lesson: string) => `the lesson “${lesson}”`,
  hints: 'Hints',
  showHint: (k: string, n: string) => `Show a hint (${k} of ${n})`,
  noMoreHints: 'No more hints',
  toolbar: 'Your code',
  check: 'Check',
  reset: 'Reset to starter',
  download: 'Download',
  upload: 'Upload…',
  uploadLabel: 'Upload a .js file',
  resetDone: 'Reset to the starter code (Ctrl-Z brings yours back).',
  unreadable: (file: string, message: string) => `${file}: could not be read (${message})`,
  loadingEditor: 'Loading the editor…',
  editorLabel: (id: string) => `Your code: ${id}.js`,
  editorFailed: (message: string) => `The editor could not be loaded: ${message}`,
  pressCheck: 'Press Check to run your function on every case.',
  /** The hidden frame the submission runs in. */
  sandboxTitle: 'exercise sandbox',
  keys:
    'Keys in the editor: Tab and Shift-Tab indent; to leave the editor with the keyboard, press Escape, then Tab. ' +
    'Ctrl-Enter (⌘-Enter) checks. Ctrl-Z undoes, Ctrl-F searches, Ctrl-/ comments a line.',
  scene: {
    caseLabel: (name: string) => `Case “${name}”: `,
    reference: 'reference',
    yours: 'yours',
    and: ' and ',
    asGhost: ' as a ghost over it.',
    noChain: ' (your function returned no chain to draw) ',
  },
  result: {
    checking: (n: string) => `Checking ${n} cases…`,
    couldNotRun: (message: string) => `The check could not run: ${message}`,
    passed: (n: string) => `Passed: all ${n} cases passed.`,
    failed: (k: string, n: string) => `Failed: ${k} of ${n} cases failed.`,
    firstFailureOf: (name: string) => `First failure, case “${name}”: `,
    firstFailure: 'First failure: ',
    everyCase: 'Every case',
    casePassed: 'passed',
    caseFailed: 'failed',
  },
  /** The grader's sentence for a wrong value, from its parts (values formatted as the grader shows them). */
  failure: {
    difference: (label: string, expected: string, got: string) => `${label}: expected ${expected}, got ${got}`,
    row: (name: string, row: string) => `${name} row ${row}`,
    /** An entry's name as the exercise gives it ("J column 2", "p_Hips, frame 1"). */
    entryName: (name: string) => name,
    /** The grader's words for a value that is not a number. */
    listOf: (n: string) => `a list of ${n}`,
    entries: (n: string) => `${n} entries`,
    rowMajor: '9 numbers, row-major',
    objectWith: (key: string) => `an object with ${key}`,
    anObject: 'an object',
    nothing: 'nothing',
    /** An error of the submission at its line; the JavaScript message is quoted as it is. */
    atLine: (line: string, column: string, message: string) => `line ${line}${column ? `:${column}` : ''}: ${message}`,
    timeout: (seconds: string) => `stopped after ${seconds} s: the function did not return (an endless loop?)`,
    noResult: 'no result',
    /** Any other message of the grader or the sandbox, quoted as it is. */
    other: (message: string) => message,
  },
  /** A case's name as the exercise gives it. */
  caseName: (name: string) => name,
  links: {
    ofLesson: 'Exercises of this lesson',
    one: 'Exercise',
    numbered: (k: string) => `Exercise ${k}`,
    titled: (title: string) => `Exercise: ${title}`,
  },
};
