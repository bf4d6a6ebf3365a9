import js from '@eslint/js';
import tseslint from 'typescript-eslint';
import globals from 'globals';
import layers from './eslint/layers.js';

// The core and the explanations run the same in a page, a worker, Vitest and the CLI,
// so they may use no DOM (and, by the layer order, no three.js: see docs/ARCHITECTURE.md).
const coreFolders = [
  'src/kinematics/**', 'src/bvh/**', 'src/solvers/**', 'src/trace/**', 'src/lessons/**', 'src/analysis/**',
  'src/motion/**', 'src/explain/**',
];
const domGlobals = ['window', 'document', 'navigator', 'localStorage', 'location', 'HTMLElement', 'requestAnimationFrame'];

export default tseslint.config(
  { ignores: ['dist/**', 'build/**', 'node_modules/**', 'coverage/**', 'public/**'] },
  js.configs.recommended,
  ...tseslint.configs.recommended,
  {
    languageOptions: { globals: { ...globals.browser, ...globals.node } },
    rules: {
      '@typescript-eslint/no-unused-vars': ['error', { argsIgnorePattern: '^_', varsIgnorePattern: '^_' }],
      '@typescript-eslint/no-non-null-assertion': 'off',
    },
  },
  {
    // kinematics → trace → bvh → solvers → analysis → motion → lessons → explain → scene → ui → views → app;
    // cli and workers take from below scene; three.js only in src/scene; no import cycles.
    files: ['src/**/*.ts'],
    plugins: { layers },
    rules: { 'layers/order': 'error', 'layers/no-cycle': 'error' },
  },
  {
    files: coreFolders,
    languageOptions: { globals: { ...globals.es2022 } },
    rules: {
      'no-restricted-globals': ['error', ...domGlobals.map((name) => ({
        name, message: 'The core and src/explain must not use the DOM.',
      }))],
    },
  },
);
