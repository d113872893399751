// Issue 22 §4: one catalogue, English and German complete. Fails when a key is missing in either language, when
// the two disagree on placeholders or tags, or when the code uses a key the catalogue lacks.
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { de } from '../src/i18n/de';
import { en } from '../src/i18n/en';
import { formatNumber, formatUnit } from '../src/i18n/format';
import { chooseLanguage, currentLanguage, i18n, setLanguage, t } from '../src/i18n/i18n';
import { errorHint, ERROR_HINTS } from '../src/files/messages';

/** Every text of a catalogue by its dotted key. */
function flatten(tree: object, prefix = ''): Map<string, string> {
  const out = new Map<string, string>();
  for (const [key, value] of Object.entries(tree)) {
    const path = prefix ? `${prefix}.${key}` : key;
    if (typeof value === 'string') out.set(path, value);
    else for (const [k, v] of flatten(value as object, path)) out.set(k, v);
  }
  return out;
}

const english = flatten(en);
const german = flatten(de);

/** What a translation must keep: the {{placeholders}} and the <0>tags</0> it is filled with. */
const slots = (text: string) => [...text.matchAll(/\{\{\s*\w+[^}]*\}\}|<\/?\d+>/g)].map((m) => m[0]).sort();

/** The keys the editor's code names literally: t('a.b'), t("a.b"), t(`a.b`) and i18nKey="a.b". */
function keysUsedInCode(): Map<string, string> {
  const src = fileURLToPath(new URL('../src/', import.meta.url));
  const used = new Map<string, string>();
  const walk = (dir: string) => {
    for (const name of readdirSync(dir)) {
      const path = join(dir, name);
      if (statSync(path).isDirectory()) walk(path);
      else if (/\.tsx?$/.test(name)) {
        const text = readFileSync(path, 'utf8');
        for (const m of text.matchAll(/\bt\(\s*(['"`])([\w.-]+)\1|i18nKey=["']([\w.-]+)["']/g))
          used.set(m[2] ?? m[3], path.slice(src.length));
      }
    }
  };
  walk(src);
  return used;
}

describe('the message catalogue', () => {
  it('has every key in both languages, each a text', () => {
    expect([...german.keys()].filter((k) => !english.has(k))).toEqual([]);
    expect([...english.keys()].filter((k) => !german.has(k))).toEqual([]);
    for (const [key, text] of german) expect(text.trim(), key).not.toBe('');
    expect(english.size).toBeGreaterThan(50);
  });

  it('keeps every placeholder and tag in the German text', () => {
    for (const [key, text] of english) expect(slots(german.get(key) ?? ''), key).toEqual(slots(text));
  });

  it('has every key the code uses (a plural key counts with its _one/_other forms)', () => {
    const used = keysUsedInCode();
    expect(used.size).toBeGreaterThan(5); // the scan finds the code's keys at all
    const missing = [...used].filter(
      ([key]) => !english.has(key) && !(english.has(`${key}_one`) && english.has(`${key}_other`)),
    );
    expect(missing).toEqual([]);
  });

  it('translates gltf-io errors by their code, keeping the English text as it was', () => {
    expect(errorHint('truncated', 'a.glb')).toBe(ERROR_HINTS.truncated);
    expect(errorHint('network-uri', 'a.glb')).toBe(en.errors.glb['network-uri']);
    setLanguage('de');
    try {
      expect(errorHint('truncated', 'a.glb')).toBe(de.errors.gltf.truncated);
      expect(errorHint('network-uri', 'a.gltf')).toBe(de.errors.gltf['network-uri']);
      expect(errorHint('network-uri', 'a.glb')).toBe(de.errors.glb['network-uri']);
      expect(t('toolbar.new')).toBe('Neu');
    } finally {
      setLanguage('en');
    }
    expect(t('toolbar.new')).toBe('New');
  });
});

describe('the language', () => {
  it('is this device’s choice, else the first of the browser’s the editor speaks, else English', () => {
    expect(chooseLanguage('de', ['en-US'])).toBe('de');
    expect(chooseLanguage(null, ['fr-FR', 'de-AT', 'en'])).toBe('de');
    expect(chooseLanguage('xx', ['en-GB', 'de'])).toBe('en');
    expect(chooseLanguage(null, ['fr', 'it'])).toBe('en');
    expect(chooseLanguage(null, [])).toBe('en');
  });

  it('formats numbers and units as the language writes them', () => {
    // CLDR's forms (what every browser's Intl writes): a comma for decimals and a dot for thousands in German.
    expect(formatNumber(1234.5, 1)).toBe('1,234.5');
    expect(formatUnit(0.8333, 'second')).toBe('0.83 sec');
    setLanguage('de');
    try {
      expect(currentLanguage()).toBe('de');
      expect(i18n.language).toBe('de');
      expect(formatNumber(1234.5, 1)).toBe('1.234,5');
      expect(formatUnit(0.8333, 'second')).toBe('0,83 Sek.');
      expect(formatUnit(12.5, 'millimeter', 1)).toBe('12,5 mm');
    } finally {
      setLanguage('en');
    }
  });
});

describe('counts in the status bar', () => {
  it('take the plural form of the count and write the number as the language does', () => {
    expect(t('status.vertices', { count: 1728 })).toBe('1,728 vertices');
    expect(t('status.vertices', { count: 1 })).toBe('1 vertex');
    expect(t('status.nodes', { count: 0 })).toBe('0 nodes');
    setLanguage('de');
    try {
      expect(t('status.vertices', { count: 1728 })).toBe('1.728 Eckpunkte');
      expect(t('status.vertices', { count: 1 })).toBe('1 Eckpunkt');
    } finally {
      setLanguage('en');
    }
  });
});
