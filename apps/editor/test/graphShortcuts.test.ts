// The graph editor's shortcuts are in the getting-started guide's shortcut table, each key on a row that
// names the graph editor.
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { GRAPH_SHORTCUTS } from '../src/timeline/graphShortcuts';

const guide = readFileSync(resolve(import.meta.dirname, '../../../docs/getting-started.md'), 'utf8');
const rows = guide.split('\n').filter((line) => line.startsWith('| ') && /graph editor/.test(line));

describe('graph editor shortcuts', () => {
  it.each(GRAPH_SHORTCUTS)('$keys is documented', ({ keys }) => {
    expect(rows.some((row) => row.split('|')[1].trim().startsWith(keys))).toBe(true);
  });
});
