/** The solvers layer: problems, Jacobians (three ways), linear algebra, and the IK solvers. */
export * from './problem';
export * from './solver';
export * from './run';
export * from './linalg';
export * from './kinematics';
export * from './reroot';
export * from './limits';
export * from './jacobian';
export * from './jacobian-fd';
export * from './dual';
export * from './jacobian-ad';
export * from './iterative';
export * from './lm';
export * from './reachability';
export * from './joint-dofs';
export * from './two-joint';
export * from './ccd';
