// Numbers and units as the chosen language writes them (Intl): 1,234.5 mm in English is 1.234,5 mm in German.
import { currentLanguage } from './i18n';

/** The units the editor shows, as Intl names them. */
export type Unit = 'second' | 'millimeter' | 'centimeter' | 'meter' | 'degree' | 'percent' | 'megabyte';

const formatters = new Map<string, Intl.NumberFormat>();

function formatter(options: Intl.NumberFormatOptions): Intl.NumberFormat {
  const language = currentLanguage();
  const key = `${language} ${JSON.stringify(options)}`;
  let format = formatters.get(key);
  if (!format) formatters.set(key, (format = new Intl.NumberFormat(language, options)));
  return format;
}

/** A plain number with at most `digits` decimals (and at least `minDigits`). */
export function formatNumber(value: number, digits = 2, minDigits = 0): string {
  return formatter({ maximumFractionDigits: digits, minimumFractionDigits: minDigits }).format(value);
}

/**
 * A number with its unit, e.g. "0.83 s" / "0,83 s". A percentage is given as a share of 100 (12.5 → "12.5%"), as
 * the editor's figures already are.
 */
export function formatUnit(value: number, unit: Unit, digits = 2, minDigits = 0): string {
  return formatter({
    style: 'unit',
    unit,
    unitDisplay: 'short',
    maximumFractionDigits: digits,
    minimumFractionDigits: minDigits,
  }).format(value);
}
