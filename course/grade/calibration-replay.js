// The calibration judged again from the renders a run wrote (calibrate's `imagesDir`), without
// drawing: a change to the comparison or to the self-check's naming is measured on every setup in
// seconds, where drawing them takes most of an hour on a shared machine. The setups are read as
// the run judged them: the references' own (Chromium with multisampling) by the grader's rule,
// any other across renderers (limitsFor).
import fs from 'node:fs';
import path from 'node:path';
import { REPO_ROOT } from '../../infra/browser.js';
import { decodePng } from '../../infra/png.js';
import { limitsFor } from '../../lesson/metric-across.js';
import { loadScenes, DEFAULT_SCENES } from './scenes.js';
import { mistake } from '../mistakes/catalogue.js';
import { MADE_BY, SETUPS } from './calibration.js';
import { candidates } from './calibration-candidates.js';
import { judgeDrawn } from './calibration-judge.js';
import { pageSignatures } from './calibration-naming.js';

/**
 * replayCalibration({ dir, sceneFile, root }) -> { size, setups (names), versions (the run's MADE_BY, {} without), rows, naming,
 * signatures (the kit's, decoded, by lesson) }, as
 * calibrate's with `naming`, from `dir`/<setup>/<page>/<scene>/<candidate>.png: every setup of
 * SETUPS found there, every candidate the references' setup has (the sets among them by their
 * "a+b" names). Throws naming what is missing.
 */
export function replayCalibration({ dir, sceneFile = DEFAULT_SCENES, root = REPO_ROOT }) {
  const scenes = loadScenes([sceneFile]);
  const reference = SETUPS[0];
  const setups = SETUPS.filter((s) => fs.existsSync(path.join(dir, s.name)));
  if (!setups.includes(reference)) throw new Error(`calibration: ${dir} holds no "${reference.name}" renders (the references)`);
  const references = {};
  const rows = [];
  const naming = [];
  const signatures = {};
  for (const [key, list] of Object.entries(scenes.pages)) {
    const page = `${key}.html`;
    const file = (setup, scene, name) => path.join(dir, setup.name, key, scene, `${name}.png`);
    const there = path.join(dir, reference.name, key, list[0].name);
    if (!fs.existsSync(there)) throw new Error(`calibration: ${there} is missing (was the run made with these scenes?)`);
    const names = new Set(fs.readdirSync(there).map((f) => f.replace(/\.png$/, '')));
    const combos = [...names].filter((n) => n.includes('+')).map((n) => n.split('+').map(mistake));
    const drawnIn = (setup) =>
      candidates(page, root, { naming: 'all', combos })
        .filter((c) => names.has(c.name))
        .flatMap((candidate) =>
          list.map((scene) => ({ candidate, scene, image: decodePng(fs.readFileSync(file(setup, scene.name, candidate.name))) })),
        );
    const own = drawnIn(reference);
    for (const { candidate, scene, image } of own) if (candidate.name === 'solution') references[`${key}/${scene.name}`] = image;
    signatures[key] = pageSignatures(page, own, references);
    for (const setup of setups) {
      const limits = limitsFor(reference.name, setup.name, { antialias: setup.antialias, lesson: key });
      const judged = judgeDrawn({
        setup: setup.name,
        key,
        drawn: setup === reference ? own : drawnIn(setup),
        references,
        limits,
        signatures: signatures[key],
      });
      rows.push(...judged.rows);
      naming.push(...judged.named);
    }
  }
  const madeBy = path.join(dir, MADE_BY);
  const { versions = {} } = fs.existsSync(madeBy) ? JSON.parse(fs.readFileSync(madeBy, 'utf8')) : {};
  return { size: scenes.size, setups: setups.map((s) => s.name), versions, rows, naming, signatures };
}
