#!/usr/bin/env node
// npm run kit [-- --out DIR] [--no-references]
// Exit codes: 0 kit written, 1 the kit could not be built (nothing was written), 2 bad arguments.
import path from 'node:path';
import { parseArgs } from 'node:util';
import { buildKit, REPO_ROOT } from '../course/kit/build.js';
import { DEFAULT_SCENES } from '../course/grade/scenes.js';

const USAGE = 'usage: npm run kit [-- --out DIR] [--no-references]   (default DIR: dist)';

let values;
try {
  ({ values } = parseArgs({
    options: {
      out: { type: 'string', default: path.join(REPO_ROOT, 'dist') },
      'no-references': { type: 'boolean', default: false },
      help: { type: 'boolean', short: 'h' },
    },
  }));
} catch (err) {
  console.error(`kit: ${err.message}\n${USAGE}`);
  process.exit(2);
}
if (values.help) {
  console.log(USAGE);
  process.exit(0);
}

try {
  const started = Date.now();
  // Loaded once the arguments are good: the reference renderer brings in puppeteer-core (a third of a
  // second), which a usage message does not need.
  const { renderSelfCheckFiles } = await import('../course/kit/self-check.js');
  // The self-check images need Chromium; --no-references builds a kit whose hand-in page then
  // says the references are missing (for machines without a browser).
  const renderReferences = values['no-references']
    ? null
    : (dir) => renderSelfCheckFiles({ root: REPO_ROOT, sceneFiles: [DEFAULT_SCENES], dir });
  const { dir, zip, files } = await buildKit({ root: REPO_ROOT, out: path.resolve(values.out), renderReferences });
  console.log(
    `kit: ${files} files in ${path.relative(process.cwd(), dir) || dir} and ${path.relative(process.cwd(), zip) || zip} (${((Date.now() - started) / 1000).toFixed(1)} s)`,
  );
} catch (err) {
  console.error(`kit: ${err.message}`);
  console.error('kit: nothing was written');
  process.exit(1);
}
