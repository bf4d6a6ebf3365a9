/**
 * What is wrong with a playground link (chain=, bones=, eff=, orient=, the view's
 * other keys): each message says where and what, and quotes the link's input as is.
 */
export const playgroundLinks = {
  /** The toast for each bad field of a link. */
  problem: (p: string) => `Link: ${p}`,
  /** A link key and what is wrong with its value. */
  field: (key: string, m: string) => `${key}: ${m}`,
  notNumber: (s: string) => `"${s}" is not a number`,
  unknownMode: (v: string) => `unknown mode "${v}" (expected ik or fk)`,
  unknownSolver: (v: string, kinds: string) => `unknown solver "${v}" (expected one of ${kinds})`,
  threeNumbers: (got: string) => `expected three numbers x,y,z, got ${got}`,
  angles: (count: string, got: string) => `expected ${count} angles (one per DOF), got ${got}`,
  unknownGranularity: (v: string) => `unknown granularity "${v}" (expected iteration or event)`,
  eventIndex: (v: string) => `expected an event index ≥ 0, got ${v}`,
  unknownOverlay: (o: string, expected: string) => `unknown overlay "${o}" (expected ${expected})`,
  onOrOff: (v: string) => `expected on or off, got "${v}"`,
  dofPair: (last: string, v: string) => `expected two different DOF indices between 0 and ${last}, got "${v}"`,
  jacOnOff: (v: string) => `jac: expected on or off, got "${v}"`,
  jacStep: (min: string, max: string, v: string) => `jac.h: expected a step between ${min} and ${max}, got "${v}"`,
  jacFd: (v: string) => `jac.fd: expected central or forward, got "${v}"`,
  nullObjective: (names: string, v: string) => `null: expected ${names} or off, got "${v}"`,
  /** orient=x,y,z,w */
  orientCount: (got: string) => `expected a unit quaternion x,y,z,w (four numbers), got ${got}`,
  orientNorm: (norm: string) => `expected a unit quaternion x,y,z,w, but its norm is ${norm}`,
  /** chain= and bones= */
  unknownChain: (id: string, ids: string) => `unknown chain "${id}" (expected one of ${ids})`,
  chainField: (m: string) => `chain: ${m}`,
  bonesField: (m: string) => `bones: ${m}`,
  bonesMissing: 'bones: chain=custom needs bones=, e.g. bones=1:hinge:z,0.8:ball',
  bone: (n: string, m: string) => `bone ${n}: ${m}`,
  /** What a field of a bone is, in "… is not a number". */
  what: { bone: 'bone', length: 'length', limit: 'limit', axis: 'axis' },
  fieldNotNumber: (what: string, s: string) => `${what} "${s}" is not a number`,
  fieldVector: (what: string, s: string) => `${what} "${s}" needs three numbers x/y/z`,
  boneVectorLength: (s: string, max: string) => `bone vector "${s}" must have a length in (0, ${max}]`,
  boneLength: (s: string, max: string) => `length ${s} must be in (0, ${max}] metres`,
  limitsCount: (got: string) => `limits need two numbers min:max in degrees, got "${got}"`,
  limitsOrder: (min: string, max: string) => `limits ${min}:${max} must have min < max, within ±360°`,
  unknownAxis: (s: string) => `unknown axis "${s}" (expected x, y, z or a vector like 0/1/1)`,
  zeroAxis: (s: string) => `axis "${s}" is the zero vector`,
  unknownOrder: (s: string) => `unknown Euler order "${s}" (expected three different axes, like zxy)`,
  fixedTakesNothing: (got: string) => `a fixed joint takes nothing after it, got "${got}"`,
  unknownJointType: (type: string) => `unknown joint type "${type}" (expected hinge, ball or fixed)`,
  noBones: 'the chain needs at least one bone',
  tooManyBones: (count: string, max: string) => `${count} bones is more than ${max}`,
  /** eff= */
  effField: (m: string) => `eff: ${m}`,
  tooManyEffectors: (count: string, max: string) => `${count} effectors is more than ${max}`,
  effector: (n: string, item: string, m: string) => `effector ${n} ("${item}"): ${m}`,
  effForm: 'expected joint@x,y,z or joint@x,y,z*w',
  noJoint: (name: string, names: string) => `no joint "${name}" (expected one of ${names})`,
  isBase: (name: string) => `"${name}" is the base: it cannot move`,
  oneWeight: 'one * weight at most',
  effTarget: (xyz: string) => `target "${xyz}" needs three numbers x,y,z`,
  effWeight: (w: string, max: string) => `weight "${w}" must be a number in (0, ${max}]`,
};
