/**
 * The grader's first failure as a sentence in the page's language, built from its parts: the
 * quantity's entry (its name as the exercise gives it), the matrix row, the expected and the
 * returned value, formatted as the grader formats them, so the numbers are the same in every
 * language. An error of the submission (an exception, a syntax error, a timeout) keeps the
 * JavaScript message as it is, inside a translated frame. In English each sentence is exactly
 * the grader's own (the CLI prints the same).
 */
import { show } from '../../exercises/compare';
import type { FirstFailure } from '../../exercises/grade';
import { t } from '../../i18n';

const EXPECTED = ': expected ';

/**
 * The entry's name as the grader wrote it ("Q_1", "x^(2)", "J column 0", "p_Hips, frame 1"):
 * the start of its sentence, without the row; from the quantity and index when the sentence
 * has another shape.
 */
function entryName(f: FirstFailure): string {
  const at = f.message.indexOf(EXPECTED);
  let name = at >= 0 ? f.message.slice(0, at) : f.index === null ? (f.quantity ?? '') : `${f.quantity}_${f.index}`;
  const row = f.row === null ? '' : ` row ${f.row}`;
  if (row && name.endsWith(row)) name = name.slice(0, -row.length);
  return name;
}

/** A value as the grader shows it, with the grader's own descriptions ("a list of 3") in the page's language. */
export function valueWords(v: unknown): string {
  const w = t().exercise.failure;
  if (typeof v === 'string') {
    let m = /^a list of (\d+)$/.exec(v);
    if (m) return w.listOf(m[1]);
    m = /^(\d+) entries$/.exec(v);
    if (m) return w.entries(m[1]);
    m = /^an object with (.+)$/.exec(v);
    if (m) return w.objectWith(m[1]);
    if (v === '9 numbers, row-major') return w.rowMajor;
    if (v === 'nothing') return w.nothing;
    if (v === 'an object') return w.anObject;
    return v;
  }
  const shown = show(v);
  return shown === 'an object' ? w.anObject : shown;
}

/** The first failure in one sentence, in the page's language. */
export function failureSentence(f: FirstFailure): string {
  const w = t().exercise.failure;
  if (f.quantity !== null) {
    const name = w.entryName(entryName(f));
    const label = f.row === null ? name : w.row(name, String(f.row));
    return w.difference(label, valueWords(f.expected), valueWords(f.got));
  }
  const line = /^line (\d+)(?::(\d+))?: ([\s\S]*)$/.exec(f.message);
  if (line) return w.atLine(line[1], line[2] ?? '', line[3]);
  const timeout = /^stopped after ([\d.]+) s: the function did not return \(an endless loop\?\)$/.exec(f.message);
  if (timeout) return w.timeout(timeout[1]);
  if (f.message === 'no result') return w.noResult;
  return w.other(f.message);
}

/**
 * A case's own message in the list: the grader keeps only its sentence there, so its parts are read
 * back from it (the values as shown) and put in the page's language; any other message is framed.
 */
export function caseMessage(message: string): string {
  const w = t().exercise.failure;
  const d = /^(.+?)(?: row (\d+))?: expected ([\s\S]*), got ([\s\S]*)$/.exec(message);
  if (d) {
    const name = w.entryName(d[1]);
    return w.difference(d[2] === undefined ? name : w.row(name, d[2]), valueWords(d[3]), valueWords(d[4]));
  }
  const line = /^line (\d+)(?::(\d+))?: ([\s\S]*)$/.exec(message);
  if (line) return w.atLine(line[1], line[2] ?? '', line[3]);
  if (message === 'no result') return w.noResult;
  return w.other(message);
}
