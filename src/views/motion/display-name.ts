/**
 * A motion's name as the page shows it: a built-in clip's name ("Walk (built in)", as src/motion
 * names it and the probe reports it) in the page's language; a file's name as it is.
 */
import { BUILT_IN_IDS } from '../../motion/builtins';
import { catalogue, t } from '../../i18n';

export function motionDisplayName(name: string): string {
  const english = catalogue('en').motion.toolbar.builtIns;
  const id = BUILT_IN_IDS.find((b) => english[b] === name);
  return id === undefined ? name : (t().motion.toolbar.builtIns[id] ?? name);
}
