/**
 * A step's `predict` on screen: the question before the step reveals itself, then the
 * verdict. Until answered the lesson view holds the step back (the cursor at the start,
 * no plots, standings or narration: `pending`). A choice is a button, a number an input,
 * a point a click in the scene (or its coordinates typed); the verdict is read out from
 * a role=status region. In presenter mode the questions are off unless the presenter
 * turns them on; then the question is a show of hands: the choices large, and a button
 * that reveals the answer and every choice's reason.
 */
import type { LessonLink } from '../../ui/lesson-catalog/link';
import type { LessonTrace, Predict, PredictAnswer, PredictVerdict, StepRun } from '../../lessons';
import type { LessonLayout } from './layout';
import { judgePredict } from '../../lessons';
import { el } from '../../ui/el';
import './predict.css';
import { t } from '../../i18n';
import { valueWord } from '../../explain/words';

export interface PredictHooks {
  /** The scene shown, whose pointOnPlane gives the world point under a click (CSS pixels of its canvas). */
  scene(): { pointOnPlane(x: number, y: number, z: number): [number, number, number] | null } | undefined;
  /** The question was answered (or revealed, or the questions turned on or off): the view draws the step again. */
  redraw(): void;
}

interface Answered {
  /** The reader's answer; none for a presenter's reveal. */
  readonly answer?: PredictAnswer;
  readonly verdict?: PredictVerdict;
}

/** What a step asks, with the trace its answer is read from. */
export interface PredictStep {
  /** Names the step within the lesson (its answers are kept under it while the lesson is open). */
  readonly key: string;
  readonly predict: Predict | undefined;
  readonly trace: LessonTrace | null;
  /** The step's own cursor, where the answer is read. */
  readonly cursor: number;
}

export class LessonPredict {
  readonly element = el('section', 'lv-predict');
  private readonly toggle: HTMLButtonElement | null = null;
  private readonly answers = new Map<string, Answered>();
  private presenterOn = false;
  private current: PredictStep | null = null;
  private down: { x: number; y: number } | null = null;
  private readonly offStage: () => void;
  private readonly stage: HTMLElement;
  /** The step shown waits for its answer: the view shows its start only (holdBack). */
  held = false;

  constructor(
    private readonly mode: LessonLink['mode'],
    private readonly layout: LessonLayout,
    private readonly hooks: PredictHooks,
  ) {
    const stage = (this.stage = layout.stage);
    // In the header's tools, before the presenter-mode button.
    const tools = layout.root.querySelector('.lv-tools');
    layout.narration.before(this.element);
    this.element.hidden = true;
    this.element.setAttribute('aria-label', t().lesson.predict.label);
    if (mode === 'present') {
      const b = (this.toggle = el('button', 'lv-predict-toggle'));
      b.type = 'button';
      b.title = t().lesson.predict.toggleTitle;
      b.setAttribute('aria-pressed', 'false');
      b.onclick = () => this.setPresenterOn(!this.presenterOn);
      this.label();
      tools?.prepend(b);
    }
    // A click, not a drag (the camera orbits on a drag): the pointer moved at most a few pixels.
    const onDown = (e: PointerEvent) => (this.down = { x: e.clientX, y: e.clientY });
    const onClick = (e: MouseEvent) => {
      const d = this.down;
      this.down = null;
      if (!d || Math.hypot(e.clientX - d.x, e.clientY - d.y) > 5) return;
      this.clickScene(e);
    };
    stage.addEventListener('pointerdown', onDown);
    stage.addEventListener('click', onClick);
    this.offStage = () => {
      stage.removeEventListener('pointerdown', onDown);
      stage.removeEventListener('click', onClick);
    };
  }

  /** Whether the presenter turned the questions on (presenter mode only). */
  get on(): boolean {
    return this.mode === 'normal' || (this.mode === 'present' && this.presenterOn);
  }

  /** Whether `s` waits for its answer: then the view shows the step's start only. */
  pending(s: PredictStep): boolean {
    return !!s.predict && !!s.trace && this.on && !this.answers.has(s.key);
  }

  /** Shows step `key`'s question or verdict for its run (null: the step cannot run); sets `held`. */
  showStep(key: string, predict: Predict | undefined, run: StepRun | null): void {
    const s: PredictStep = { key, predict, trace: run?.trace ?? null, cursor: run?.cursor ?? 0 };
    this.held = this.pending(s);
    this.layout.narration.hidden = this.held && predict?.narration !== 'before';
    // An FK step or a clip draws its whole pose at every cursor: a question about it hides the figure
    // (except a question answered by a click in it).
    const posed = !!run && run.trace.kind !== 'solve' && run.trace.kind !== 'race' && run.trace.kind !== 'batch';
    this.stage.classList.toggle('lv-predict-veil', this.held && posed && !predict?.point);
    this.show(s);
  }

  /**
   * While the step waits for its answer, hides what it would reveal: the plots, the standings
   * and formula, θ-space, the status line and the playback bar (the narration: showStep).
   */
  holdBack(playbar: HTMLElement): void {
    const L = this.layout;
    if (!this.held) return;
    for (const e of [L.plotsEl, L.racePlotEl, L.formulaBox, L.thetaHost, playbar]) e.hidden = true;
    L.statusEl.textContent = t().lesson.predict.answerFirst;
  }

  /** Shows the question of step `s`, its verdict, or nothing. */
  show(s: PredictStep): void {
    this.current = s;
    const box = this.element;
    box.textContent = '';
    box.className = 'lv-predict';
    this.stage.classList.remove('lv-predict-pick');
    const p = s.predict;
    if (!p || !s.trace || !this.on) {
      box.hidden = true;
      return;
    }
    box.hidden = false;
    const done = this.answers.get(s.key);
    const hands = this.mode === 'present';
    box.classList.toggle('hands', hands);
    const form = el('form', 'lv-predict-form');
    const w = t().lesson.predict;
    form.setAttribute('aria-label', w.form);
    const fieldset = el('fieldset');
    fieldset.append(el('legend', 'lv-predict-q', p.question));
    form.append(fieldset);
    const status = el('p', 'lv-predict-verdict');
    status.setAttribute('role', 'status');
    box.append(el('p', 'lv-predict-kicker', done ? w.yours : w.label), form, status);

    if (p.choices) this.choices(p, s, fieldset, done, hands);
    else this.typed(p, s, fieldset, done, hands);
    if (hands && !done) {
      const reveal = el('button', 'lv-predict-reveal', w.reveal);
      reveal.type = 'button';
      reveal.onclick = () => this.answer(s, undefined);
      form.append(reveal);
    }
    if (done) this.verdict(p, s, status, done);
    form.onsubmit = (e) => e.preventDefault();
  }

  private choices(p: Predict, s: PredictStep, box: HTMLElement, done: Answered | undefined, hands: boolean): void {
    const list = el('div', 'lv-predict-choices');
    const right = done ? this.rightChoices(p, s) : new Set<number>();
    p.choices!.forEach((c, i) => {
      const chosen = !!done?.answer && 'choice' in done.answer && done.answer.choice === i;
      const b = el('button', 'lv-predict-choice', c.text);
      b.type = 'button';
      b.dataset.choice = String(i);
      if (done) {
        b.disabled = true;
        b.classList.toggle('right', right.has(i));
        b.classList.toggle('chosen', chosen);
        b.setAttribute('aria-pressed', String(chosen));
      } else if (hands) {
        // A show of hands: the room answers, the buttons only show the choices.
        b.disabled = true;
      } else b.onclick = () => this.answer(s, { choice: i });
      list.append(b);
      // After a presenter's reveal every choice says why it is right or wrong.
      if (done && !done.answer) list.append(el('p', 'lv-predict-why', c.why));
    });
    box.append(list);
  }

  private typed(p: Predict, s: PredictStep, box: HTMLElement, done: Answered | undefined, hands: boolean): void {
    const row = el('div', 'lv-predict-row');
    const input = (label: string, name: string) => {
      const l = el('label', 'lv-predict-input');
      const i = el('input');
      i.type = 'number';
      i.step = 'any';
      i.name = name;
      i.required = true;
      i.disabled = !!done || hands;
      l.append(el('span', undefined, label), i);
      row.append(l);
      return i;
    };
    const point = p.point;
    const w = t().lesson.predict;
    const inputs = point ? [input('x', 'x'), input('y', 'y')] : [input(w.yourAnswer, 'number')];
    if (p.number?.unit) row.append(el('span', 'lv-predict-unit', p.number.unit));
    const given = done?.answer;
    if (given && 'number' in given) inputs[0].value = String(given.number);
    if (given && 'point' in given) given.point.slice(0, 2).forEach((v, k) => (inputs[k].value = String(round(v))));
    box.append(row);
    if (point && !done && !hands) {
      box.append(el('p', 'lv-predict-hint', w.clickPoint));
      this.stage.classList.add('lv-predict-pick');
    }
    if (done || hands) return;
    const submit = el('button', 'lv-predict-submit', w.answer);
    submit.type = 'submit';
    row.append(submit);
    submit.onclick = (e) => {
      e.preventDefault();
      const v = inputs.map((i) => Number(i.value));
      if (inputs.some((i) => i.value.trim() === '') || !v.every(Number.isFinite)) {
        inputs.find((i) => i.value.trim() === '' || !Number.isFinite(Number(i.value)))?.focus();
        return;
      }
      this.answer(s, point ? { point: [v[0], v[1], point.answer[2]] } : { number: v[0] });
    };
  }

  private verdict(p: Predict, s: PredictStep, status: HTMLElement, done: Answered): void {
    const w = t().lesson.predict;
    const truth = this.shownTruth(p, s, done.verdict?.truth ?? this.truth(p, s));
    if (done.verdict) {
      status.classList.add(done.verdict.right ? 'right' : 'wrong');
      status.append(
        el('strong', undefined, done.verdict.right ? w.right : w.notQuite),
        document.createTextNode(w.theAnswer + w.answerRest(truth, done.verdict.why)),
      );
    } else {
      status.append(el('strong', undefined, w.theAnswer), document.createTextNode(w.answerRest(truth, p.why ?? '')));
    }
  }

  /**
   * The answer in the page's words: the right choices' texts joined in its language, or a
   * value that is a word (a method, a status) as the narration shows it; numbers as judged.
   */
  private shownTruth(p: Predict, s: PredictStep, truth: string): string {
    if (p.choices) {
      const right = [...this.rightChoices(p, s)].map((i) => p.choices![i].text);
      if (right.length > 0) return right.join(t().lesson.predict.or);
    }
    return valueWord(truth);
  }

  private rightChoices(p: Predict, s: PredictStep): Set<number> {
    const out = new Set<number>();
    p.choices?.forEach((_c, i) => {
      if (judgePredict(p, s.trace!, s.cursor, { choice: i }).right) out.add(i);
    });
    return out;
  }

  private truth(p: Predict, s: PredictStep): string {
    const probe: PredictAnswer = p.choices ? { choice: 0 } : p.point ? { point: [0, 0, 0] } : { number: 0 };
    return judgePredict(p, s.trace!, s.cursor, probe).truth;
  }

  /** Records an answer (none: the presenter revealed it) and reveals the step. */
  private answer(s: PredictStep, answer: PredictAnswer | undefined): void {
    if (!s.predict || !s.trace) return;
    const verdict = answer ? judgePredict(s.predict, s.trace, s.cursor, answer) : undefined;
    this.answers.set(s.key, { answer, verdict });
    this.stage.classList.remove('lv-predict-pick');
    this.hooks.redraw();
    // The question was replaced: keep the keyboard in the panel, on the verdict.
    this.element.querySelector<HTMLElement>('.lv-predict-verdict')?.setAttribute('tabindex', '-1');
    this.element.querySelector<HTMLElement>('.lv-predict-verdict')?.focus();
  }

  private clickScene(e: MouseEvent): void {
    const s = this.current;
    const point = s?.predict?.point;
    if (!s || !point || !this.pending(s) || this.mode === 'present') return;
    const canvas = this.stage.querySelector('canvas');
    if (!canvas) return;
    const r = canvas.getBoundingClientRect();
    const at = this.hooks.scene()?.pointOnPlane(e.clientX - r.left, e.clientY - r.top, point.answer[2]);
    if (at) this.answer(s, { point: at });
  }

  private setPresenterOn(on: boolean): void {
    this.presenterOn = on;
    this.label();
    this.hooks.redraw();
  }

  private label(): void {
    if (!this.toggle) return;
    // One short word: the header of presenter mode has room for little more (aria-pressed says on or off).
    this.toggle.textContent = t().lesson.predict.toggle;
    this.toggle.setAttribute('aria-pressed', String(this.presenterOn));
  }

  /** For tests: whether the step shown waits for its answer, the verdict shown, the cursor it reveals. */
  probe(): { asked: boolean; pending: boolean; verdict: string; reveals: number } {
    const s = this.current;
    return {
      asked: !this.element.hidden,
      pending: !!s && this.pending(s),
      reveals: s?.cursor ?? 0,
      verdict: this.element.querySelector('.lv-predict-verdict')?.textContent ?? '',
    };
  }

  dispose(): void {
    this.offStage();
    this.toggle?.remove();
    this.element.remove();
  }
}

const round = (v: number) => Math.round(v * 1000) / 1000;
