/** The words around an error shown in the page (the error's own message stays as it was thrown). */
export const errors = {
  /** Under the message, where it happened ("src/ui/x.ts:3:9"). */
  at: (where: string) => `at ${where}`,
  stillWorks: 'The rest of Kinelab still works: ',
  home: 'go to the home page',
  orReload: ' or reload.',
  /** An uncaught error's toast: its message and where it happened. */
  toastAt: (message: string, where: string) => `${message} (at ${where})`,
};
