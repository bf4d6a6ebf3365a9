// The page fetches a language's catalogue when it is chosen; tests switch languages synchronously
// (useLanguage), so every catalogue is there from the start.
import { registerCatalogue } from '../../src/i18n';
import { zh } from '../../src/i18n/zh';

registerCatalogue('zh', zh);
