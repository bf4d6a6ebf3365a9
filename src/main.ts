// The page's entry point: styles, error reporting, then the app (routes and views).
import './ui/styles.css';
import { installGlobalErrorHandlers, renderError } from './ui/errors';
import { startApp } from './app/app';
import { startLanguage } from './i18n';

performance.mark('kinelab:start');
const root = document.getElementById('app')!;
installGlobalErrorHandlers();
// The page starts once the chosen language's words are there (English is in this script).
void startLanguage().then(() => {
  try {
    startApp(root);
  } catch (err) {
    root.textContent = '';
    renderError(root, 'Kinelab could not start', err);
  }
});
