#!/usr/bin/env node
// npm run calibrate [-- --engines chromium,firefox] [--setups all|NAME,...] [--scenes FILE] [--combos N] [--images DIR]: draws the
// solution, its correct rewrites, every known mistake and sampled sets of two and three on the
// scenes in each setup, compares them with the Chromium references the self-check uses, and
// prints per setup the largest off-share of a correct page, the smallest of a wrong one and the
// limits' margins (calibrate), then what the self-check names each mistake and set.
// --setups all adds each engine without multisampling and Firefox on Mesa softpipe (SETUPS); --images
// writes every render as DIR/<setup>/<page>/<scene>/<candidate>.png, and --from DIR judges and names
// those renders again without drawing (replayCalibration).
// Exit codes: 0 the limits separate them and every entry is named as itself in every setup,
// 1 they do not (or a browser failed), 2 bad arguments.
import { parseArgs } from 'node:util';
import { engines as available } from '../infra/engines.js';
import { calibrate, SETUPS, setupsFor } from '../course/grade/calibration.js';
import { calibrationSummary, calibrationTable } from '../course/grade/calibration-table.js';
import { namingSummary, namingTable } from '../course/grade/calibration-naming.js';
import { replayCalibration } from '../course/grade/calibration-replay.js';
import { DEFAULT_SCENES } from '../course/grade/scenes.js';
import { DRAWN } from '../course/mistakes/catalogue.js';
import { sampleCombinations } from '../research/bench/diagnosis.js';

const USAGE =
  'usage: npm run calibrate -- [--engines chromium,firefox (default: every engine here)] [--setups all|NAME,... (default: each engine with multisampling)] [--scenes FILE] [--combos N (sets of 2-3 per page, default 6)] [--images DIR (every render, as PNG)] [--from DIR (judge the renders --images wrote, drawing none)]';
let values;
try {
  ({ values } = parseArgs({
    options: {
      engines: { type: 'string' },
      setups: { type: 'string' },
      scenes: { type: 'string', default: DEFAULT_SCENES },
      combos: { type: 'string', default: '6' },
      images: { type: 'string' },
      from: { type: 'string' },
      help: { type: 'boolean', short: 'h' },
    },
  }));
  if (!/^\d+$/.test(values.combos)) throw new Error(`--combos ${values.combos} is not a count`);
} catch (err) {
  console.error(`calibrate: ${err.message}\n${USAGE}`);
  process.exit(2);
}
if (values.help) {
  console.log(USAGE);
  process.exit(0);
}
// Drawn in the browsers, or read back from a run's renders.
async function run() {
  if (values.from) {
    const { size, setups, versions, rows, naming } = replayCalibration({ dir: values.from, sceneFile: values.scenes });
    const drawn = setups.map((e) => `${e} ${versions[e] ?? ''}`.trim());
    return { rows, naming, heading: `${rows.length} renders at ${size} read from ${values.from}: ${drawn.join(', ')}` };
  }
  const engines = available(values.engines ? { env: { ENGINES: values.engines } } : {});
  const wanted =
    values.setups === 'all'
      ? SETUPS.filter((s) => engines.includes(s.engine))
      : values.setups
        ? setupsFor(values.setups.split(','))
        : undefined;
  // Pairs and triples, seeded, per page (sampleCombinations draws two to four; the fours are left out).
  const pages = [...new Set(DRAWN.map((m) => m.page))];
  const combos = pages.flatMap((page) =>
    sampleCombinations(
      DRAWN.filter((m) => m.page === page),
      3 * Number(values.combos),
    )
      .filter((set) => set.length <= 3)
      .slice(0, Number(values.combos)),
  );
  const { size, versions, rows, naming } = await calibrate({
    engines,
    setups: wanted,
    sceneFile: values.scenes,
    naming: 'all',
    combos,
    imagesDir: values.images ?? null,
    onEngine: (e) => console.error(`${e}: drawn`),
  });
  const drawn = Object.entries(versions).map(([e, v]) => `${e} ${v}`);
  return { rows, naming, heading: `${rows.length} renders at ${size}; ${drawn.join(', ')}` };
}
try {
  const { rows, naming, heading } = await run();
  console.log(`${heading}\n`);
  console.log(calibrationTable(rows));
  console.log(`\nWhat the self-check names:\n\n${namingTable(naming)}`);
  const separated = calibrationSummary(rows).every((s) => !s.correctFailing.length && !s.wrongPassing.length);
  const named = namingSummary(naming).every((s) => s.singles.right === s.singleTotal && !s.sets.wrong);
  process.exit(separated && named ? 0 : 1);
} catch (err) {
  console.error(`calibrate: ${err.message}`);
  process.exit(1);
}
