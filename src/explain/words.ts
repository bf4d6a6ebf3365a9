/**
 * Words the page shows for values that are words: a solve's status, a method's name,
 * a joint's name, yes and no. Each is read from the catalogue when it is shown (the
 * language changes at run time); a value the catalogue does not know (a BVH file's
 * joint name, a status added later) is shown as it is.
 */
import { t } from '../i18n';
import type { SolverKind } from '../trace/trace';

/** "converged" → "收敛" in Chinese; an unknown status as it is. */
export function statusWord(status: string): string {
  return t().explain.status[status] ?? status;
}

/** The method's name by kind (menus, titles, rankings): "Levenberg–Marquardt". */
export function methodName(kind: SolverKind | string): string {
  return t().explain.methods[kind] ?? kind;
}

/** The method's name inside a sentence: "gradient descent". */
export function methodInText(kind: SolverKind | string): string {
  return t().explain.methodsInText[kind] ?? kind;
}

/** A joint of the lessons' chains in the page's language ("elbow" → "肘关节"); any other name as it is. */
export function jointName(name: string): string {
  const words = t().explain;
  const known = words.joints[name];
  if (known !== undefined) return known;
  const numbered = /^joint(\d+)$/.exec(name);
  return numbered ? words.numberedJoint(numbered[1]) : name;
}

export function yesNo(v: boolean): string {
  return v ? t().explain.yes : t().explain.no;
}

/**
 * A live value that is a word, in the page's language: a status, a method's kind (a race's
 * ranking), a joint's name; anything else (an Euler order, a file's name) as it is. English
 * shows each as the trace holds it ("converged", "lm", "elbow").
 */
export function valueWord(v: string): string {
  return t().explain.liveWords[v] ?? jointName(v);
}
