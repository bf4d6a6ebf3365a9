/**
 * The parameter panel (lil-gui): the chain, the solver and its options, and what
 * the scene shows. Solver options are built from the solver's own defaults() so a
 * new option appears without a UI change; OPTION_META only adds ranges, and the
 * catalogue (params) the names and value labels, for the ones the lecture names.
 */
import GUI, { type Controller } from 'lil-gui';
// The page's Content-Security-Policy refuses injected <style>: lil-gui's stylesheet is bundled instead.
import 'lil-gui/dist/lil-gui.css';
import type { SolverKind } from '../trace/trace';
import { OVERLAY_LABELS, PLAYGROUND_OVERLAYS, type PlaygroundOverlay } from '../explain/overlays';
import { t } from '../i18n';

/** An option's row name in the page's language (its own name when the catalogue has none). */
const optionLabel = (name: string): string => (t().params.options as Record<string, string>)[name] ?? name;

/** A string option's values and their labels in the page's language; undefined for a free value. */
const optionChoices = (name: string): Record<string, string> | undefined =>
  (t().params.choices as Record<string, Record<string, string>>)[name];

/** A solver option's value as the panel edits it. */
export type OptionValue = number | string | boolean;

/** The ranges of a solver option's row; its name and its values' labels are in the catalogue (params). */
export interface OptionMeta {
  readonly min?: number;
  readonly max?: number;
  readonly step?: number;
  /** Hidden unless another option has this value, e.g. h only for finite differences. */
  readonly when?: { readonly option: string; readonly is: readonly OptionValue[] };
}

export const OPTION_META: Record<string, OptionMeta> = {
  maxIterations: { min: 1, max: 1000, step: 1 },
  tolerance: { min: 1e-12, max: 1 },
  alpha: { min: 1e-4, max: 10 },
  lineSearch: {},
  armijoC: { min: 1e-6, max: 0.5, when: { option: 'lineSearch', is: ['armijo'] } },
  backtrack: { min: 0.05, max: 0.95, when: { option: 'lineSearch', is: ['armijo'] } },
  maxEvaluations: {
    min: 1,
    max: 100,
    step: 1,
    when: { option: 'lineSearch', is: ['armijo'] },
  },
  divergeAfter: { min: 1, max: 100, step: 1 },
  rcond: { min: 0, max: 1e-2 },
  maxStep: { min: 0 },
  noProgressAfter: { min: 1, max: 100, step: 1 },
  lambda: { min: 1e-9, max: 1e6 },
  lambda0: {},
  tau: { min: 1e-9, max: 1, when: { option: 'lambda0', is: ['auto'] } },
  scaling: {},
  update: {
    when: { option: 'form', is: ['damped'] },
  },
  lambdaUp: { min: 1, max: 100, when: { option: 'update', is: ['classic'] } },
  lambdaDown: { min: 1, max: 100, when: { option: 'update', is: ['classic'] } },
  mu0: { when: { option: 'form', is: ['trust-region'] } },
  muShrink: { min: 0.01, max: 1, when: { option: 'form', is: ['trust-region'] } },
  muGrow: { min: 1, max: 10, when: { option: 'form', is: ['trust-region'] } },
  maxTrials: { min: 1, max: 200, step: 1 },
  secularTolerance: { min: 0.001, max: 1, when: { option: 'form', is: ['trust-region'] } },
  maxSecularIterations: {
    min: 1,
    max: 100,
    step: 1,
    when: { option: 'form', is: ['trust-region'] },
  },
  fdMode: {
    when: { option: 'jacobian', is: ['fd'] },
  },
  gradientTolerance: { min: 0, max: 1 },
  stepTolerance: { min: 0, max: 1 },
  minImprovement: { min: 0, max: 1 },
  ball: {},
  elbow: {},
  rho1: { min: 0, max: 1 },
  rho2: { min: 0, max: 1 },
  rhoLow: { min: 0, max: 1 },
  rhoHigh: { min: 0, max: 1 },
  rhoAccept: { min: 0, max: 1 },
  form: {},
  order: {},
  jacobian: {},
  fdStep: { min: 1e-12, max: 1e-1, when: { option: 'jacobian', is: ['fd'] } },
  pseudoinverse: {},
};

export interface ParamsPanelSpec {
  readonly chains: readonly { id: string; title: string }[];
  readonly chain: string;
  readonly solvers: readonly { kind: SolverKind; title: string }[];
  readonly solver: SolverKind;
  /** The solver's resolved options (defaults applied). */
  readonly options: Record<string, unknown>;
  readonly limits: boolean;
  readonly overlays: readonly PlaygroundOverlay[];
  readonly keyStep: number;
  /** The θ-space panel's toggle in "Show"; absent = no toggle (a chain with fewer than two DOFs). */
  readonly thetaSpace?: boolean;
}

export interface ParamsPanelEvents {
  onChain(id: string): void;
  onSolver(kind: SolverKind): void;
  onOption(name: string, value: OptionValue): void;
  onLimits(on: boolean): void;
  onOverlay(o: PlaygroundOverlay, on: boolean): void;
  onKeyStep(step: number): void;
  onResetCamera(): void;
  onUseAsStart(): void;
  onThetaSpace?(on: boolean): void;
}

export class ParamsPanel {
  readonly gui: GUI;
  private solverFolder: GUI;
  private readonly controllers = new Map<string, Controller>();
  /** The values of the top rows (chain, solver, joint limits), which lil-gui edits in place. */
  private readonly top: { chain: string; solver: SolverKind; limits: boolean };
  private readonly topControllers: Controller[] = [];

  constructor(
    container: HTMLElement,
    private spec: ParamsPanelSpec,
    private readonly events: ParamsPanelEvents,
  ) {
    const w = t().params;
    this.gui = new GUI({ container, title: w.title, injectStyles: false });
    const top = (this.top = { chain: spec.chain, solver: spec.solver, limits: spec.limits });
    this.topControllers.push(
      this.gui
        .add(top, 'chain', Object.fromEntries(spec.chains.map((c) => [c.title, c.id])))
        .name(w.chain)
        .onChange((v: string) => events.onChain(v)),
      this.gui
        .add(top, 'solver', Object.fromEntries(spec.solvers.map((s) => [s.title, s.kind])))
        .name(w.solver)
        .onChange((v: SolverKind) => events.onSolver(v)),
      this.gui
        .add(top, 'limits')
        .name(w.limits)
        .onChange((v: boolean) => events.onLimits(v)),
    );
    // Folded at first so the formulas stay in sight; the title opens them.
    this.solverFolder = this.gui.addFolder(w.solverOptions).close();
    this.buildSolverFolder();

    const show = this.gui.addFolder(w.show).close();
    const flags = Object.fromEntries(PLAYGROUND_OVERLAYS.map((k) => [k, spec.overlays.includes(k)]));
    for (const k of PLAYGROUND_OVERLAYS) {
      show
        .add(flags, k)
        .name(OVERLAY_LABELS[k])
        .onChange((v: boolean) => events.onOverlay(k, v));
    }
    if (spec.thetaSpace !== undefined) {
      const ts = { on: spec.thetaSpace };
      show
        .add(ts, 'on')
        .name(w.thetaSpace)
        .onChange((v: boolean) => events.onThetaSpace?.(v));
    }
    const keys = { step: spec.keyStep };
    show
      .add(keys, 'step', { '1 cm': 0.01, '5 cm': 0.05, '10 cm': 0.1, '25 cm': 0.25 })
      .name(w.keyStep)
      .onChange((v: number) => events.onKeyStep(Number(v)));
    const actions = { useAsStart: () => events.onUseAsStart(), resetCamera: () => events.onResetCamera() };
    this.gui.add(actions, 'useAsStart').name(w.useAsStart);
    this.gui.add(actions, 'resetCamera').name(w.resetCamera);
  }

  /** The solver's options changed (another solver, or defaults): rebuild its folder. */
  setSolverOptions(options: Record<string, unknown>): void {
    this.spec = { ...this.spec, options };
    this.buildSolverFolder();
  }

  /**
   * The state came from elsewhere (a link edited by hand): show it without telling the
   * events, so that picking in the menu afterwards is a change from what is on screen.
   */
  sync(next: { solver: SolverKind; limits: boolean; options: Record<string, unknown> }): void {
    this.top.solver = next.solver;
    this.top.limits = next.limits;
    for (const c of this.topControllers) c.updateDisplay();
    if (JSON.stringify(next.options) !== JSON.stringify(this.spec.options)) this.setSolverOptions(next.options);
  }

  private buildSolverFolder(): void {
    for (const c of [...this.solverFolder.controllers]) c.destroy();
    this.controllers.clear();
    const values = { ...this.spec.options } as Record<string, OptionValue>;
    for (const [name, value] of Object.entries(values)) {
      if (typeof value !== 'number' && typeof value !== 'string' && typeof value !== 'boolean') continue;
      const meta = OPTION_META[name] ?? {};
      const choices = optionChoices(name);
      let c: Controller;
      if (typeof value === 'string' && !choices) {
        // A free value such as λ₀ = 'auto' or a number: a text field, read back as a number when it is one.
        const text = { v: value };
        c = this.solverFolder.add(text, 'v');
        c.name(optionLabel(name));
        c.domElement.dataset.option = name;
        c.onFinishChange((v: string) => {
          const t = v.trim();
          const parsed: OptionValue = t !== '' && Number.isFinite(Number(t)) ? Number(t) : t;
          values[name] = parsed;
          this.events.onOption(name, parsed);
          this.updateVisibility(values);
        });
        this.controllers.set(name, c);
        continue;
      } else if (typeof value === 'string') {
        const opts = Object.fromEntries(Object.entries(choices ?? {}).map(([v, l]) => [l, v]));
        if (!Object.values(opts).includes(value)) opts[value] = value;
        c = this.solverFolder.add(values, name, opts);
      } else if (typeof value === 'number') {
        c = this.solverFolder.add(values, name);
        if (meta.min !== undefined) c.min(meta.min);
        if (meta.max !== undefined) c.max(meta.max);
        if (meta.step !== undefined) c.step(meta.step);
      } else {
        c = this.solverFolder.add(values, name);
      }
      c.name(optionLabel(name));
      c.domElement.dataset.option = name;
      c.onFinishChange((v: OptionValue) => {
        this.events.onOption(name, v);
        this.updateVisibility(values);
      });
      this.controllers.set(name, c);
    }
    this.updateVisibility(values);
  }

  private updateVisibility(values: Record<string, OptionValue>): void {
    for (const [name, c] of this.controllers) {
      const w = OPTION_META[name]?.when;
      c.show(!w || w.is.includes(values[w.option]));
    }
  }

  dispose(): void {
    this.gui.destroy();
  }
}
