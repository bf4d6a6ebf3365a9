import type { Messages } from '../messages';

export const notation: Messages['notation'] = {
  heading: '符号表',
  lead: '课上的符号和课程中的写法，以及课件把公式印错的地方，附正确的形式和演示它的课程步骤。',
  symbols: '符号',
  symbolsCaption: '课上的符号与课程中的写法',
  symbolHeads: { lecture: '课上', lessons: '课程', meaning: '含义', code: '代码中', see: '参见' },
  same: '相同',
  corrections: '课件中的笔误及其更正',
  correctionsCaption: '课件把公式印错的地方',
  correctionHeads: { formula: '公式', printed: '课件印的是', correct: '正确形式', see: '参见' },
  compareSlides: '请对照你手上的课件',
  separator: '、',
};
