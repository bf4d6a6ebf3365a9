/**
 * The words inside the formula panels' TeX (`\text{…}`), as functions of the TeX around
 * them so that each language orders its own words; the symbols they are given are the same
 * in every language.
 */
export const explainTex = {
  turn: (axis: string, angle: string) => `\\text{turn about } a = ${axis} \\text{ by } ${angle}`,
  twist: (angle: string) => `\\text{twist by } ${angle}`,
  thisStep: (conditioning: string) => `\\text{this step's } ${conditioning}`,
  singular: '\\quad\\text{(singular)}',
  accepted: (update: string) => `\\text{accepted: } ${update}`,
  rejectedGrows: (lambda: string) => `\\text{rejected: } \\theta \\text{ stays}, ${lambda} \\text{ grows}`,
  rejected: '\\text{rejected: } \\theta \\text{ stays}',
  then: (error: string) => `\\text{then } ${error}`,
  jTall: '\\text{ (J is tall)}',
  noStep: '\\text{(singular: no step)}',
  newton: (step: string) => `\\text{Newton: } ${step}`,
  gaussNewton: (step: string) => `\\text{Gauss–Newton: } ${step}`,
  lessonForm: (objective: string, constraint: string) =>
    `\\text{lesson: } ${objective} \\ \\text{ s.t. } ${constraint}`,
  lectureForm: (equation: string) => `\\text{lecture: } ${equation}`,
  gnFits: (mu: string) => `\\text{the Gauss–Newton step fits inside } ${mu}`,
  toTolerance: (equation: string, sigma: string) => `${equation} \\text{ to } ${sigma}`,
  muStays: (mu: string, next: string) => `${mu} \\text{ stays } ${next}`,
  atPoseShown: (conditioning: string) => `\\text{at the pose shown: } ${conditioning}`,
  relativeTo: (joint: string) => `(\\text{relative to ${joint}})`,
  rootToLeaf: (check: string) => `\\text{root to leaf: } ${check}`,
  hinge: (column: string) => `\\text{hinge } i:\\ ${column}`,
  /** A race's contestant that has ended, or is still running (the status in the page's language). */
  raceDone: (status: string, iterations: number) =>
    `\\text{(${status} after ${iterations} iteration${iterations === 1 ? '' : 's'})}`,
  raceRunning: (iteration: string) => `\\text{(iteration ${iteration})}`,
  batch: (rate: string, mean: string) => `${rate}\\ \\text{converged, mean } ${mean} \\text{ iterations}`,
  frameOf: (frame: string, last: string) => `\\text{frame } ${frame} \\text{ of } ${last}`,
};
