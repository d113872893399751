// The language menu of the About / Settings dialog: every text switches at once, and the choice stays on this device.
import { useTranslation } from 'react-i18next';
import { currentLanguage, LANGUAGES, setLanguage, type Language } from './i18n';

export function LanguageSetting() {
  const { t } = useTranslation(); // re-renders on a switch
  return (
    <label className="field language-setting">
      {t('language.label')}{' '}
      <select value={currentLanguage()} onChange={(e) => setLanguage(e.currentTarget.value as Language)}>
        {LANGUAGES.map((l) => (
          <option key={l.code} value={l.code} lang={l.code}>
            {l.name}
          </option>
        ))}
      </select>
      <span className="hint">{t('language.hint')}</span>
    </label>
  );
}
