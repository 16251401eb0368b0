#!/usr/bin/env node
// npm run calibrate [-- --engines chromium,firefox] [--setups all|NAME,...] [--scenes FILE]: draws the solution, its
// correct rewrites and its wrong variants on the scenes in each engine, compares them with the
// Chromium references the self-check uses, and prints per engine the largest off-share of a
// correct page, the smallest of a wrong one and the limit's margin (calibrate).
// --setups all adds each engine without multisampling and Firefox on Mesa softpipe (SETUPS).
// Exit codes: 0 the limits separate them in every engine, 1 they do not (or a browser failed),
// 2 bad arguments.
import { parseArgs } from 'node:util';
import { engines as available } from '../infra/engines.js';
import { calibrate, calibrationSummary, calibrationTable, SETUPS, setupsFor } from '../course/grade/calibration.js';
import { DEFAULT_SCENES } from '../course/grade/scenes.js';

const USAGE =
  'usage: npm run calibrate -- [--engines chromium,firefox (default: every engine here)] [--setups all|NAME,... (default: each engine with multisampling)] [--scenes FILE]';
let values;
try {
  ({ values } = parseArgs({
    options: {
      engines: { type: 'string' },
      setups: { type: 'string' },
      scenes: { type: 'string', default: DEFAULT_SCENES },
      help: { type: 'boolean', short: 'h' },
    },
  }));
} catch (err) {
  console.error(`calibrate: ${err.message}\n${USAGE}`);
  process.exit(2);
}
if (values.help) {
  console.log(USAGE);
  process.exit(0);
}
try {
  const engines = available(values.engines ? { env: { ENGINES: values.engines } } : {});
  const wanted =
    values.setups === 'all'
      ? SETUPS.filter((s) => engines.includes(s.engine))
      : values.setups
        ? setupsFor(values.setups.split(','))
        : undefined;
  const { size, versions, rows } = await calibrate({
    engines,
    setups: wanted,
    sceneFile: values.scenes,
    onEngine: (e) => console.error(`${e}: drawn`),
  });
  console.log(
    `${rows.length} renders at ${size}; ${Object.entries(versions)
      .map(([e, v]) => `${e} ${v}`)
      .join(', ')}\n`,
  );
  console.log(calibrationTable(rows));
  process.exit(calibrationSummary(rows).every((s) => !s.correctFailing.length && !s.wrongPassing.length) ? 0 : 1);
} catch (err) {
  console.error(`calibrate: ${err.message}`);
  process.exit(1);
}
