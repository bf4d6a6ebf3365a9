/**
 * Chinese next to a word that may be Latin or Chinese (a method's name, a solver's):
 * a space only where Latin letters or digits meet Chinese, as the style asks
 * ("CCD 的迭代点", but "梯度下降的迭代点").
 */
const LATIN_END = /[A-Za-z0-9.]$/;

/** `word` followed by Chinese `rest`, with a space when the word ends in Latin. */
export function thenChinese(word: string, rest: string): string {
  return LATIN_END.test(word) ? `${word} ${rest}` : `${word}${rest}`;
}
