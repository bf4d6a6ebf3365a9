import js from '@eslint/js';
import tseslint from 'typescript-eslint';
import globals from 'globals';

// The core (kinematics, bvh, solvers, trace, lesson parsing) runs the same in a
// page, a worker, Vitest and the CLI, so it may import neither three.js nor the DOM.
const coreFolders = ['src/kinematics/**', 'src/bvh/**', 'src/solvers/**', 'src/trace/**', 'src/lessons/**', 'src/analysis/**', 'src/motion/**'];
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
    files: ['src/ui/**', 'src/app/**', 'src/cli/**'],
    rules: {
      'no-restricted-imports': ['error', {
        patterns: [{ group: ['three', 'three/*'], message: 'Only src/scene imports three.js (see DESIGN.md).' }],
      }],
    },
  },
  {
    files: coreFolders,
    ignores: ['src/lessons/render/**'],
    languageOptions: { globals: { ...globals.es2022 } },
    rules: {
      'no-restricted-imports': ['error', {
        patterns: [
          { group: ['three', 'three/*'], message: 'The core must not import three.js (see DESIGN.md): only src/scene does.' },
          { group: ['**/scene/**', '**/ui/**', '**/app/**'], message: 'The core must not depend on the page layers.' },
        ],
      }],
      'no-restricted-globals': ['error', ...domGlobals.map((name) => ({ name, message: 'The core must not use the DOM (see DESIGN.md).' }))],
    },
  },
);
