// The page's entry point: styles, error reporting, then the app (routes and views).
import './ui/styles.css';
import { installGlobalErrorHandlers, renderError } from './ui/errors';
import { startApp } from './app/app';

performance.mark('kinelab:start');
const root = document.getElementById('app')!;
installGlobalErrorHandlers();
try {
  startApp(root);
} catch (err) {
  root.textContent = '';
  renderError(root, 'Kinelab could not start', err);
}
