/** The embed's note over its figure, in English (the messages to the embedding page stay English: an interface). */
export const embed = {
  badLink: (problem: string) => `Embed link: ${problem}. This embed obeys only its own origin.`,
  noPage: 'no page',
  opaque: 'a page with an opaque origin (file:, a sandboxed frame) cannot be trusted.',
  addParent: (origin: string) => `add &parent=${origin} to the embed's link to let that page drive it.`,
  /** `did`: 'frames it' or 'sent it a message'. */
  ignored: (origin: string, did: string, trusted: string, fix: string) =>
    `A page at ${origin} ${did === 'frames it' ? 'frames it' : 'sent it a message'}, but this embed obeys and ` +
    `tells only ${trusted}: ${fix}`,
};
