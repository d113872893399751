// The one message catalogue of the editor: i18next with the English and German catalogues bundled (no fetch, so it
// works offline and is ready before the first render). The language comes from this device's choice, else from the
// browser's languages, else English; the choice is kept per device (localStorage), like the panel layout.
import i18next from 'i18next';
import { initReactI18next } from 'react-i18next';
import { de } from './de';
import { en } from './en';

/** The languages the editor speaks, each named in itself (as a language menu should). */
export const LANGUAGES = [
  { code: 'en', name: 'English' },
  { code: 'de', name: 'Deutsch' },
] as const;
export type Language = (typeof LANGUAGES)[number]['code'];

const KEY = 'bonework.language';

function isLanguage(code: unknown): code is Language {
  return LANGUAGES.some((l) => l.code === code);
}

/** The language to start in: the one chosen on this device, else the first of the browser's we speak, else English. */
export function chooseLanguage(stored: string | null, browser: readonly string[]): Language {
  if (isLanguage(stored)) return stored;
  for (const tag of browser) {
    const base = tag.toLowerCase().split('-')[0];
    if (isLanguage(base)) return base;
  }
  return 'en';
}

function storedLanguage(): string | null {
  try {
    return globalThis.localStorage?.getItem(KEY) ?? null;
  } catch {
    return null; // storage blocked: the browser's language, every time
  }
}

function browserLanguages(): readonly string[] {
  const nav = globalThis.navigator as Navigator | undefined;
  return nav?.languages?.length ? nav.languages : nav?.language ? [nav.language] : [];
}

export const i18n = i18next.createInstance();
void i18n.use(initReactI18next).init({
  resources: { en: { translation: en }, de: { translation: de } },
  lng: chooseLanguage(storedLanguage(), browserLanguages()),
  fallbackLng: 'en',
  supportedLngs: LANGUAGES.map((l) => l.code),
  initAsync: false, // the catalogues are bundled: ready at once, before the first render
  interpolation: { escapeValue: false }, // React escapes what it renders
  returnNull: false,
});
markDocument(i18n.language as Language);

/** The language now shown. */
export function currentLanguage(): Language {
  return isLanguage(i18n.language) ? i18n.language : 'en';
}

/** Switches every text at once and keeps the choice on this device. */
export function setLanguage(language: Language): void {
  try {
    globalThis.localStorage?.setItem(KEY, language);
  } catch {
    // storage blocked: the switch still holds until the page is closed
  }
  void i18n.changeLanguage(language);
  markDocument(language);
}

/** Screen readers pick their voice from <html lang>. */
function markDocument(language: Language): void {
  if (typeof document !== 'undefined') document.documentElement.lang = language;
}

/** A text outside React (a status line, an error shown later): in the language now shown. */
export const t = i18n.t.bind(i18n);
