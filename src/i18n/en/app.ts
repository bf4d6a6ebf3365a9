/** The page shell's words: the top bar, the route names and titles, the page not found. */
export const app = {
  views: 'Views',
  copyLink: 'Copy link',
  copyLinkTitle: 'Copy a link that reopens exactly this view',
  linkCopied: 'Link copied: it reopens this exact view.',
  language: 'Language',
  languageFailed: (message: string) =>
    `The other language's words could not be loaded (${message}); the page stays as it is.`,
  languageTitle: 'Show Kinelab in this language; the step and the view stay where they are',
  /** Each route's name in the top bar and its window title, by route name. */
  routes: {
    home: { label: 'Home', title: 'Kinelab' },
    playground: { label: 'Playground', title: 'Playground · Kinelab' },
    motion: { label: 'Motion', title: 'Motion · Kinelab' },
    race: { label: 'Race', title: 'Race · Kinelab' },
    'theta-space': { label: 'θ-space', title: 'θ-space · Kinelab' },
    basin: { label: 'Basins', title: 'Convergence basins · Kinelab' },
    lesson: { label: 'Lessons', title: 'Lessons · Kinelab' },
    exercise: { label: 'Exercises', title: 'Exercise · Kinelab' },
    handout: { label: 'Handout', title: 'Handout · Kinelab' },
    notation: { label: 'Notation', title: 'Notation · Kinelab' },
  },
  notFoundTitle: 'Not found · Kinelab',
  notFound: 'No such page',
  noView: (path: string) => `Kinelab has no view at "#/${path}". The views are:`,
  viewFailed: (name: string) => `The ${name} view could not start`,
  noMotionView: (bvh: string) => `This build has no motion view to open ${bvh} in.`,
  openedInMotion: (file: string) =>
    `Opened ${file} in the Motion view: a ?bvh= link opens its file there from any view.`,
};
