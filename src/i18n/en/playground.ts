/** The playground's words in English: its page, status line, legend, target and plots. */
import { playgroundLinks } from './playground-links';
import { playgroundEditors } from './playground-editors';
import { playgroundJacobians } from './playground-jacobians';

export const playground = {
  /** The preset chains' names, by the id links use. */
  chains: {
    arm2: 'Planar arm, 2 links',
    arm3: 'Planar arm, 3 links',
    arm4: 'Planar arm, 4 links with limits (±120°)',
    ball3: 'Spatial chain, 3 ball joints',
    chain20: 'Spatial chain, 20 hinges',
  },
  customChain: (bones: string) => `Your chain, ${bones} bone${bones === '1' ? '' : 's'}`,
  /** The "Show" menu's label for each overlay. */
  overlays: {
    frames: 'local frames (RGB axes)',
    'hinge-axes': 'hinge axes and limits',
    workspace: 'reachable workspace',
    jacobian: 'columns of J',
    residual: 'residual r',
    ghost: 'ghost: other end of Δθ',
    manipulability: 'manipulability ellipsoid (J Jᵀ)',
    labels: 'joint names',
  },
  stage: '3D view',
  mode: 'Mode',
  modeIk: 'IK: drag the target',
  modeIkTitle: 'Inverse kinematics: drag the target and the solver follows',
  modeFk: 'FK: set the joints',
  modeFkTitle: 'Forward kinematics: a slider per joint',
  plots: 'Plots',
  joints: 'Joints',
  explainFk: 'What forward kinematics does',
  explainIk: 'What the solver does',
  keyhintFk: 'Move the joint sliders on the right. Drag the empty space to orbit.',
  keyhintPlanar: 'Click the view, then arrow keys move the target. Drag the empty space to orbit.',
  keyhintSpatial:
    'Click the view, then arrow keys move the target (PageUp/PageDown: z). Drag the empty space to orbit.',
  fkExplain:
    'Forward kinematics, root to leaf: each joint’s orientation is its parent’s turned by the joint’s ' +
    'own rotation, and each joint sits at its parent’s position plus the parent’s bone, turned into the world.',
  /** The status line over the 3D view (numbers come formatted). */
  noTrace: 'No trace recorded.',
  error: (e: string) => `error ${e}`,
  orientationError: (a: string) => `orientation error ${a} rad`,
  iterationOf: (i: string, n: string) => `iteration ${i} of ${n}`,
  /** While the target is dragged; `error` is the status line's error part (HTML). */
  drag: (error: string, n: string) => `dragging · ${error} after ${n} iterations`,
  fkAt: (x: string, y: string, z: string) => `FK · effector at (${x}, ${y}, ${z})`,
  /** The playback bar's description when there is nothing to play. */
  noTraceShort: 'no trace',
  event: 'event',
  couldNotSolve: (m: string) => `Could not solve: ${m}`,
  chainFallback: (error: string, id: string) => `${error}; showing ${id}`,
  /** A solver the link asks for that cannot take this chain's problem; `reason` is the solver's own words. */
  solverCannot: (label: string, reason: string) => `${label}: ${reason}`,
  /** The legend under the 3D view. */
  legend: {
    effector: 'effector f(θ)',
    target: 'target x̃',
    residual: '−r = x̃ − f(θ)',
    columns: 'columns of J',
    ghost: 'ghost: other end of the step Δθ',
    ccdE: 'e: joint → effector',
    ccdT: 't: joint → target',
    ellipsoid: (step: string) => `ellipsoid: f + JΔθ for ‖Δθ‖ ≤ ${step} rad`,
    reachable: 'reachable band',
    unreachable: 'unreachable (outside, inner hole); joint limits ignored',
  },
  /** The target's orientation. */
  rotate: 'Rotate target (R)',
  rotateTitle: 'R: the gizmo turns the target (its orientation) instead of moving it',
  rotateOn: 'Rotate mode: drag the gizmo’s rings to turn the target orientation (R: move the target).',
  rotateOff: 'Move mode: drag the gizmo to move the target (R: turn it).',
  positionOnly: { ccd: 'CCD', 'two-joint': 'The two-joint solver' },
  cannotAim: (who: string) => `${who} cannot aim an orientation: choose GD, GN or LM`,
  clearOrientation: 'Clear the orientation',
  cannotAimExplain:
    'CCD turns one joint at a time to bring the effector point onto the target point, and the two-joint ' +
    'solver places a point by the law of cosines: neither has a rotation residual to reduce. GD, GN and LM ' +
    'stack the rotation residual ω = log(Q Q̃ᵀ) under the position rows of r, so J has six rows.',
  /** Which pseudoinverse a Gauss–Newton step used. */
  pinvForms: { left: 'left', right: 'right', 'truncated-svd': 'truncated SVD' },
  pinvFallback: (reason: string) =>
    `Gauss–Newton: ${reason}, so this step used the truncated-SVD pseudoinverse ` +
    '(directions with tiny σ dropped) instead.',
  pinvSingular:
    'Gauss–Newton at a singular J: this step used the truncated-SVD pseudoinverse (directions with tiny σ dropped).',
  /** The θ-space panel beside the 3D view. */
  thetaLabel: 'θ-space',
  thetaHeading: 'θ-space: F(θ) = ½‖f(θ) − x̃‖²',
  thetaSliceOne: (name: string) =>
    `A slice through the start pose θ₀: ${name} is held at θ₀, so the path leaves the slice as it moves. ` +
    'Click: start there.',
  thetaSliceMany: (count: string) =>
    `A slice through the start pose θ₀: the other ${count} DOFs are held at θ₀, ` +
    'so the path leaves the slice as they move. Click: start there.',
  thetaWhole: 'The whole landscape of this arm, with the recorded solve as a path. Click: start there.',
  thetaCouldNotLoad: (m: string) => `The θ-space panel could not load: ${m}`,
  /** The method's plot under the 3D view; the symbols come as coloured HTML. */
  plotGn: (step: string, cond: string) => `GN: step ${step} and ${cond} per iteration (log)`,
  plotGd: (step: string, alpha: string) => `GD: step ${step} and its length ${alpha} per iteration (log)`,
  plotCcd: (phi: string) => `CCD: each joint’s turn ${phi} in degrees (log)`,
  plotTwoJoint:
    'Two-joint IK is analytic: one iteration of three phases (bend, align, twist), with no step sizes ' +
    'to plot. Step through the phases with “step by: phase”.',
  links: playgroundLinks,
  editors: playgroundEditors,
  jacobians: playgroundJacobians,
};
