// ESLint for the whole workspace: typescript-eslint's type-aware rules (floating promises, unsafe any, misused
// promises need the types, which is why this is typescript-eslint and not Biome), React's hook rules for the editor,
// and eslint-config-prettier last so no style rule fights Prettier (`prettier --check .` owns the layout).
import js from '@eslint/js';
import prettier from 'eslint-config-prettier';
import reactHooks from 'eslint-plugin-react-hooks';
import { defineConfig } from 'eslint/config';
import tseslint from 'typescript-eslint';

export default defineConfig(
  { ignores: ['**/dist/', '**/node_modules/', '**/test-results/', '**/playwright-report/', 'dist-*/'] },
  js.configs.recommended,
  tseslint.configs.recommendedTypeChecked,
  {
    languageOptions: {
      parserOptions: { projectService: true, tsconfigRootDir: import.meta.dirname },
    },
    linterOptions: { reportUnusedDisableDirectives: 'error' },
    rules: {
      // The store's actions, jobs and bench hooks are closures declared with method syntax; none uses `this`.
      '@typescript-eslint/unbound-method': 'off',
      // `async` on functions that implement promise-returning interfaces (PlatformIO, the validator's resource
      // loader, bench hooks) turns a throw into a rejection, which is what their callers handle.
      '@typescript-eslint/require-await': 'off',
      '@typescript-eslint/no-unused-vars': ['error', { argsIgnorePattern: '^_', varsIgnorePattern: '^_' }],
    },
  },
  {
    // Tests, benches and e2e read and deliberately break raw glTF JSON and page internals (JSON.parse and
    // page.evaluate give any); the direct reader reads JSON the preflight has already checked. The promise rules
    // stay on there.
    files: ['**/test/**', '**/bench/**', 'e2e/**', 'packages/gltf-io/src/import/direct.ts'],
    rules: {
      '@typescript-eslint/no-explicit-any': 'off',
      '@typescript-eslint/no-unsafe-argument': 'off',
      '@typescript-eslint/no-unsafe-assignment': 'off',
      '@typescript-eslint/no-unsafe-call': 'off',
      '@typescript-eslint/no-unsafe-member-access': 'off',
      '@typescript-eslint/no-unsafe-return': 'off',
    },
  },
  {
    files: ['apps/editor/src/**/*.{ts,tsx}'],
    extends: [reactHooks.configs.flat['recommended-latest']],
  },
  {
    // Plain JavaScript (the bin shim, the static server, this file) is outside the tsconfig: no type information.
    files: ['**/*.{js,mjs,cjs}'],
    extends: [tseslint.configs.disableTypeChecked],
    languageOptions: { globals: { process: 'readonly', console: 'readonly', URL: 'readonly' } },
  },
  prettier,
);
