// npm run bench: the accuracy / speed trade of each lesson, measured. Drives the
// lesson pages in headless Chromium (SwiftShader, as the tests do); timing and captures happen in
// the page (the in-page module), errors are computed here. Writes the results as JSON and as
// RESULTS.md, and the results section of the README; the error view's heatmaps go to screenshots/.

import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { startLab, REPO_ROOT } from '../../infra/browser.js';
import { RESEARCH_ENTRY } from '../entry.js';
import { openPage } from '../../infra/open-page.js';
import { rgbValues } from '../reference/image-diff.js';
import { LIGHTS } from '../../js/material.js';
import { PAGES, rowsFor } from './rows.js';
import { BASELINES } from './baselines.js';
import { analyticSphere, sphereDeviation } from './analytic-sphere.js';
import { markdown, spliceResults } from './report.js';
import { measureLoads } from './loads.js';
import { errorViewScreenshots } from './screenshots.js';
import { measureObjCheck } from './obj-check.js';
import { measureEngineFrames } from './engine-frames.js';
import { float64Reference, notBackground, geometryOf, errorsOf } from './error-references.js';

const SIZES = [512, 1024];
const ERROR_SIZE = 1024;

const median = (list) => [...list].sort((a, b) => a - b)[Math.floor(list.length / 2)];
const quartiles = (list) => {
  const s = [...list].sort((a, b) => a - b);
  return [s[Math.floor(s.length / 4)], s[Math.floor((3 * s.length) / 4)]].map((x) => Math.round(10 * x) / 10);
};
async function benchPage(lab, lesson, { frames, log }) {
  const rows = new Map();
  let reference = null;
  let analytic = null;
  let backFaces = null;
  for (const size of SIZES) {
    log(`${lesson} at ${size}²…`);
    const opened = await openPage(lab, `${lesson}.html`, { size: `${size}x${size}` });
    const { page } = opened;
    try {
      if (size === ERROR_SIZE) reference = await float64Reference(page);
      const fragment = await page.evaluate(() => window.lab.material.fragmentShader);
      const specs = rowsFor(lesson, fragment);
      const { rows: built, pageBackFaces } = await page.evaluate(
        async (s) => (await import('/research/bench/in-page.js')).setup(window.lab, s),
        specs,
      );
      backFaces = pageBackFaces;
      for (const spec of specs) {
        const failed = built.find((b) => b.id === spec.id)?.error;
        if (!rows.has(spec.id)) rows.set(spec.id, { ...spec, ms: {}, ratio: {}, failed });
        if (failed) rows.get(spec.id).failed = failed;
      }
      const ids = built.filter((b) => !b.error).map((b) => b.id);
      const times = await page.evaluate(async ({ ids, frames }) => (await import('/research/bench/in-page.js')).time({ ids, frames }), {
        ids,
        frames,
      });
      // Ratio: median over rounds of (row / baseline) in the same round, so load that comes and
      // goes (this machine is shared) cancels between frames drawn moments apart.
      const base = times[specs[0].id];
      for (const id of ids) {
        const row = rows.get(id);
        row.ms[size] = median(times[id]);
        row.quartiles = { ...row.quartiles, [size]: quartiles(times[id]) };
        row.ratio[size] = median(times[id].map((t, k) => t / base[k]));
        row.frames = times[id].length;
      }
      if (size !== ERROR_SIZE) continue;

      const grab = async (id) => {
        const { width, height, data } = await page.evaluate(async (i) => (await import('/research/bench/in-page.js')).capture(i), id);
        return { width, height, data: new Uint8Array(Buffer.from(data, 'base64')) };
      };
      const lessonImage = await grab('lesson');
      const mask = reference.mask ?? notBackground(lessonImage);
      const lessonValues = rgbValues(lessonImage);
      if (lesson === 'phong') {
        const state = await page.evaluate(() => ({
          exposure: window.lab.uniforms.exposure.value,
          roughness: window.lab.uniforms.roughness.value,
          camera: window.lab.state.camera,
        }));
        analytic = analyticSphere({
          width: size,
          height: size,
          camera: { position: state.camera, fov: 70 },
          lights: LIGHTS,
          exposure: state.exposure,
          roughness: state.roughness,
        });
      }
      for (const id of ids) {
        const image = id === 'lesson' ? lessonImage : await grab(id);
        const row = rows.get(id);
        row.error = errorsOf(image, { lessonValues, mask, reference, analytic });
        const geometry = lesson === 'phong' ? geometryOf(row) : null;
        if (geometry) row.geometry = sphereDeviation(geometry, { height: ERROR_SIZE });
      }
    } finally {
      await opened.close();
    }
  }
  return {
    lesson,
    baseline: BASELINES[lesson][0].label,
    pageBackFaces: backFaces,
    referenceNote: reference?.note,
    rows: [...rows.values()].map(({ id, label, group, kind, ms, quartiles: q, ratio, frames: n, error, geometry, failed }) => ({
      id,
      label,
      group,
      kind,
      ms,
      quartiles: q,
      ratio,
      frames: n,
      error,
      geometry,
      failed,
    })),
  };
}

/**
 * runBench({ frames, pages, out, loads, engineFrames, screenshots, log }) measures `pages` (default
 * PAGES), the frame time in each engine (engineFrames, when Firefox runs here), writes the results to `out` (JSON, RESULTS.md and the results section of its README), and
 * resolves to the markdown of the tables.
 */
export async function runBench({
  frames = 31,
  pages = PAGES,
  out = path.join(REPO_ROOT, 'research/bench'),
  loads = true,
  engineFrames = true,
  screenshots = true,
  log = () => {},
} = {}) {
  const lab = await startLab({ imports: RESEARCH_ENTRY });
  const meta = {
    date: new Date().toISOString().slice(0, 16).replace('T', ' '),
    cpus: os.cpus().length,
    loadBefore: os.loadavg(),
    frames,
    browser: `Chromium ${lab.version}`,
  };
  const results = { meta, pages: [], loads: [] };
  try {
    for (const lesson of pages) results.pages.push(await benchPage(lab, lesson, { frames, log }));
    if (loads) {
      log('page loads…');
      results.loads = await measureLoads(lab);
    }
    log('OBJ check…');
    results.objCheck = measureObjCheck();
    if (engineFrames) {
      log('frame time in each engine…');
      results.engineFrames = await measureEngineFrames();
    }
    if (screenshots) {
      log('error view screenshots…');
      results.screenshots = await errorViewScreenshots(lab, path.join(out, 'screenshots'));
    }
  } finally {
    await lab.close();
  }
  meta.loadAfter = os.loadavg();
  const text = markdown(results);
  fs.mkdirSync(out, { recursive: true });
  fs.writeFileSync(path.join(out, 'results.json'), `${JSON.stringify(results, null, 2)}\n`);
  const splice = (file, fresh) => {
    const old = fs.existsSync(file) ? fs.readFileSync(file, 'utf8') : null;
    if (old !== null || fresh) fs.writeFileSync(file, spliceResults(old, text));
  };
  splice(path.join(out, 'RESULTS.md'), true);
  splice(path.join(out, 'README.md'), false);
  log(`wrote ${path.relative(process.cwd(), path.join(out, 'RESULTS.md'))} and results.json`);
  return text;
}
