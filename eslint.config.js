import js from '@eslint/js';
import tseslint from 'typescript-eslint';
import globals from 'globals';
import boundaries from 'eslint-plugin-boundaries';
import importX from 'eslint-plugin-import-x';
import { createTypeScriptImportResolver } from 'eslint-import-resolver-typescript';
import prettier from 'eslint-config-prettier';

// The core and the explanations run the same in a page, a worker, Vitest and the CLI,
// so they may use no DOM (and, by the layer order, no three.js: see docs/ARCHITECTURE.md).
const coreFolders = [
  'src/kinematics/**',
  'src/bvh/**',
  'src/solvers/**',
  'src/trace/**',
  'src/lessons/**',
  'src/analysis/**',
  'src/motion/**',
  'src/exercises/**',
  'src/explain/**',
];
const domGlobals = [
  'window',
  'document',
  'navigator',
  'localStorage',
  'location',
  'HTMLElement',
  'requestAnimationFrame',
];

// The layers of src/ (docs/ARCHITECTURE.md), one element type per folder.

/** Lowest first: a layer imports only from itself and the layers before it. */
const LAYERS = [
  'kinematics',
  'trace',
  'bvh',
  'solvers',
  'analysis',
  'motion',
  'lessons',
  'exercises',
  'i18n',
  'explain',
  'scene',
  'ui',
  'views',
  'app',
];
const ORDER = LAYERS.join(' → ');
/** The layers below scene: all that the side entry points (cli, workers) may take. */
const BELOW_SCENE = LAYERS.slice(0, LAYERS.indexOf('scene'));
/** Side entry points: they import from below scene, and nothing imports them. */
const SIDE = ['cli', 'workers'];

// `route` is one element per folder src/views/<route>/, so a route's own files are internal to it and an import
// between two routes is between two elements. Single files are not elements: the View contract (src/views/*.ts)
// and the page's entry (src/main.ts, which counts as the shell) are classified as files instead.
const elements = [
  ...LAYERS.filter((l) => l !== 'views').map((l) => ({ type: l, pattern: `src/${l}`, partialMatch: false })),
  { type: 'route', pattern: 'src/views/*', capture: ['route'], partialMatch: false },
  ...SIDE.map((l) => ({ type: l, pattern: `src/${l}`, partialMatch: false })),
];
const files = [
  { category: 'views', pattern: 'src/views/*.ts' },
  { category: 'app', pattern: 'src/main.ts' },
];

/** Selectors for every element or file in these layers ('views' is the contract and the routes). */
const inLayers = (layers) => [
  { element: { types: layers.flatMap((l) => (l === 'views' ? ['route'] : [l])) } },
  ...files.filter((f) => layers.includes(f.category)).map((f) => ({ file: { categories: f.category } })),
];
const EVERY = [...LAYERS, ...SIDE];
const GLOB = "CallExpression[callee.object.type='MetaProperty'][callee.property.name='glob']";

// Where an import starts and lands, for the messages: the element's folder, or the file for a classified file.
const FROM = '{{#if from.element.path}}{{ from.element.path }}{{else}}{{ from.file.path }}{{/if}}';
const TO = '{{#if to.element.path}}{{ to.element.path }}{{else}}{{ to.file.path }}{{/if}}';

// default 'allow' with disallow policies: a policy that matches last decides, so the general ones come first.
const policies = [
  ...LAYERS.slice(0, -1).map((layer, i) => ({
    from: inLayers([layer]),
    disallow: { to: inLayers(LAYERS.slice(i + 1)) },
    message: `${FROM} must not import ${TO}: a layer imports only from itself and the ones before it (${ORDER}).`,
  })),
  {
    from: { file: { categories: 'views' } },
    disallow: { to: { element: { type: 'route' } } },
    message: `${FROM} is the View contract and must not import the route ${TO}.`,
  },
  {
    // A route's own files are internal to its element, so any route → route import here is between two routes.
    from: { element: { type: 'route' } },
    disallow: { to: { element: { type: 'route' } } },
    message: `${FROM} must not import the route ${TO}: move what both need down to ui or explain.`,
  },
  {
    from: inLayers(EVERY),
    disallow: { to: inLayers(SIDE) },
    message: `${FROM} must not import ${TO}: cli and workers are entry points that nothing imports.`,
  },
  {
    from: inLayers(SIDE),
    disallow: { to: inLayers(LAYERS.filter((l) => !BELOW_SCENE.includes(l))) },
    message: `${FROM} imports only the layers below scene (${BELOW_SCENE.join(', ')}), not ${TO}.`,
  },
  {
    from: inLayers(EVERY.filter((l) => l !== 'scene')),
    disallow: { to: { module: { origin: 'external', source: 'three' } } },
    message: `Only src/scene imports three.js (this is ${FROM}).`,
  },
];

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
    files: ['src/**/*.ts'],
    plugins: { boundaries, 'import-x': importX },
    settings: {
      'boundaries/elements': elements,
      'boundaries/files': files,
      'boundaries/legacy-templates': false,
      // boundaries resolves through eslint-module-utils ('import/resolver'), import-x through its own settings;
      // both with the TypeScript resolver, which reads the bundler resolution of tsconfig.json.
      'import/resolver': { typescript: { project: 'tsconfig.json' } },
      'import-x/extensions': ['.ts'],
      // Resolutions stay cached for the whole run (the default of 30 s expires in the middle of a lint of src/).
      'import-x/cache': { lifetime: '∞' },
      'import-x/resolver-next': [createTypeScriptImportResolver({ project: 'tsconfig.json' })],
    },
    rules: {
      'boundaries/dependencies': ['error', { default: 'allow', checkAllOrigins: true, policies }],
      // A new folder of src/ takes its place in the order above before it can hold code.
      'boundaries/no-unknown-files': 'error',
      // Type-only imports are erased, so only imports that run can close a cycle.
      'import-x/no-cycle': 'error',
      // import.meta.glob of modules is the route table's way to find the routes (src/app/routes.ts).
      'no-restricted-syntax': [
        'error',
        {
          selector: `${GLOB} > Literal[value=/\\.ts$/]`,
          message: 'Only src/app globs modules (the route table); import what a layer needs by name.',
        },
      ],
    },
  },
  {
    files: ['src/app/**'],
    rules: { 'no-restricted-syntax': 'off' },
  },
  {
    files: coreFolders,
    languageOptions: { globals: { ...globals.es2022 } },
    rules: {
      'no-restricted-globals': [
        'error',
        ...domGlobals.map((name) => ({
          name,
          message: 'The core and src/explain must not use the DOM.',
        })),
      ],
    },
  },
  {
    // A starter is the signature with an empty body, its parameters unused until the student writes it; a known
    // mistake is a student's wrong answer, helpers and dead code left in as a student leaves them.
    files: ['lessons/exercises/*/starter.js', 'lessons/exercises/*/mistakes/*.js'],
    rules: { '@typescript-eslint/no-unused-vars': 'off', 'no-unreachable': 'off', 'no-useless-assignment': 'off' },
  },
  // Last, so that it turns off the rules that would fight Prettier's output (no-unexpected-multiline).
  prettier,
);
