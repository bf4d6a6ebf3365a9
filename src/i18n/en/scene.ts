/** The 3D views' words in English: labels drawn over the scene, the canvases' names, the FK panel. */
export const scene = {
  viewport: '3D view. Arrow keys move the target when this view has focus.',
  race: "The race: every method's pose. Drag the black target to re-solve all of them.",
  ghost: 'The reference chain (dark) and your chain as a pale ghost over it, for the first failed case. Drag to orbit.',
  axisOf: (axis: string, joint: string) => `${axis} of ${joint}`,
  worldX: 'world x',
  xInWorld: (coords: string) => `x in the world = (${coords})`,
  xInFrame: (joint: string, coords: string) => `x in the ${joint}'s frame = (${coords})`,
  l0xAxis: 'l₀ₓ axis',
  swivel: 'swivel circle',
  pole: 'pole h',
  bendAxis: 'bend axis',
  /** The reachable shell's two circles: the arm stretched, the arm folded (the formula after the colon). */
  stretched: (d: string) => `stretched: ${d}`,
  folded: (d: string) => `folded: ${d}`,
  // ---- the FK panel (sliders and the table of global frames) ----
  degrees: (dof: string) => `${dof}, degrees`,
  metres: (dof: string) => `${dof}, metres`,
  value: (dof: string) => `${dof} value`,
  jointColumn: 'joint',
  positionColumn: 'pᵢ (x, y, z)',
  orientationColumn: 'Qᵢ (axis, angle)',
  globalFrames: 'Global frames',
};
