/** The home page's words in English: the lead, the starting points, and the lessons, exercises and motion sections. */
export const home = {
  lead:
    'Character kinematics made visible (GAMES-105, lecture 3): forward kinematics of ' +
    'chains, and inverse kinematics by CCD, gradient descent, Gauss–Newton and Levenberg–Marquardt, each solve ' +
    'played back step by step with its formulas and their numbers.',
  startHere: 'Start here',
  /** The starting points' cards, by their key in views/home/view.ts. */
  starts: {
    arm: {
      title: 'Drag a 3-link arm',
      text: 'Levenberg–Marquardt re-solves as you drag the target. Then play the solve back trial by trial.',
    },
    fk: {
      title: 'Forward kinematics',
      text: 'A slider per joint; watch Qᵢ = Qᵢ₋₁Rᵢ and pᵢ₊₁ = pᵢ + Qᵢlᵢ update.',
    },
    ccd: {
      title: 'CCD, joint by joint',
      text: 'Each step turns one joint so the effector vector lines up with the target vector.',
    },
    gd: {
      title: 'Gradient descent',
      text: 'Δθ = −αJᵀr: slow, zig-zagging convergence, with or without a line search.',
    },
    gn: {
      title: 'Gauss–Newton at the stretched arm',
      text:
        'Near a singular J the pseudoinverse step blows up: watch σₘᵢₙ, cond(J) and the flattened ' +
        'manipulability ellipse. Then try LM on the same link.',
    },
    workspace: {
      title: 'The reachable workspace',
      text: 'The unreachable outside, the inner hole, and the band in between (figure 9).',
    },
    chain20: {
      title: '20 joints in 3D',
      text: 'A long spatial chain solved live with LM, every frame.',
    },
  },
  lessons: {
    heading: 'Lessons',
    intro:
      'The lecture step by step: each lesson walks through one topic with its formulas, ' +
      'their numbers and a figure. Press → to move on; instructors can present them (P opens the presenter window).',
    failed: (message: string) => `The lessons could not be loaded: ${message}`,
    handout: 'Handout',
    handoutTitle: 'The whole lesson on one page to print',
    handoutAll: 'Handout of every lesson (to print)',
    notation: 'Notation: the lecture’s symbols, the lessons’ and the lecture’s typos',
  },
  exercises: {
    heading: 'Exercises',
    intro:
      'Write the lecture’s code yourself, in the page: each exercise checks your function on fixed and random ' +
      'cases, shows the first wrong value and draws your chain over the right one.',
    lesson: 'lesson',
    /** Around the lesson link after an exercise's title. */
    lessonOpen: ' (',
    lessonClose: ')',
    failed: (message: string) => `The exercises could not be loaded: ${message}`,
  },
  motion: {
    heading: 'Motion',
    text:
      'A character walking, made by Kinelab itself: play it, open your own BVH file, drag a hand with IK while the ' +
      'feet stay pinned, and export the result.',
    open: 'Open the motion view',
    after: '.',
  },
};
