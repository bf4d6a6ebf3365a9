export { t, language, useLanguage, rememberLanguage, startLanguage, LANGUAGE_KEY } from './current';
export { chooseLanguage, htmlLang, languageOf } from './choose';
export { catalogue, loadCatalogue, registerCatalogue, type Messages } from './messages';
export { LANGUAGES, LANGUAGE_NAMES, type Language } from '../lessons/languages';
