// The research room's entry to a lesson page: the lesson's own start (createLab, then runLab)
// with the research plugin installed between the two halves, so its keys are read from the URL
// and applied with the page's own. A tool puts it in place of the page's js/index.js through the
// import map (research/entry.js); the page's text and the shipped layer are untouched.
import { createLab, runLab } from '../../js/lab.js';
import { installPlugin, extender } from './extend.js';
import research from './plugin.js';

/** What a lesson page calls (its `import { startLab } from './js/index.js'`), with the research room. */
export function startLab(config) {
  const page = createLab(config);
  if (page.viewer) {
    installPlugin(page, research);
    /** README, "Test API": installs another plugin into the running page. */
    page.lab.extend = extender(page);
  }
  return runLab(page);
}
