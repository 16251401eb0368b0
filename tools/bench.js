// npm run bench: the accuracy / speed trade of each lesson, measured.
// Drives the lesson pages in headless Chromium (SwiftShader, as the tests do), prints one table
// per page and writes research/bench/results.json, research/bench/RESULTS.md and the results section
// of research/bench/README.md; the error view's heatmaps go to research/bench/screenshots/.
//
//   node tools/bench.js [--frames 31] [--pages phong,normalMapping,envMapping] [--no-loads]
//                           [--no-screenshots] [--out research/bench]
//
// Timing and captures happen in the page (research/bench/in-page.js); errors are computed here.

import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { parseArgs } from 'node:util';
import { startLab, REPO_ROOT } from '../infra/browser.js';
import { RESEARCH_PLUGIN } from '../research/plugin.js';
import { openPage } from '../infra/open-page.js';
import { compareOnMask, rgbValues, erode } from '../research/reference/image-diff.js';
import { meshFromObj } from '../js/mesh.js';
import { sphereMesh } from '../research/page/variants.js';
import { LIGHTS } from '../js/material.js';
import { PAGES, rowsFor } from '../research/bench/rows.js';
import { BASELINES } from '../research/bench/baselines.js';
import { analyticSphere, sphereDeviation } from '../research/bench/analytic-sphere.js';
import { markdown, spliceReadme } from '../research/bench/report.js';
import { measureLoads } from '../research/bench/loads.js';
import { errorViewScreenshots } from '../research/bench/screenshots.js';

const SIZES = [512, 1024];
const ERROR_SIZE = 1024;
const CLEAR = [0x70, 0x70, 0x80];

const { values: args } = parseArgs({
  options: {
    frames: { type: 'string', default: '31' },
    pages: { type: 'string', default: PAGES.join(',') },
    out: { type: 'string', default: path.join(REPO_ROOT, 'research/bench') },
    'no-loads': { type: 'boolean', default: false },
    'no-screenshots': { type: 'boolean', default: false },
  },
});
const frames = Number(args.frames);
if (!(frames >= 1)) throw new Error(`bench/cli: --frames must be a positive number, got '${args.frames}'`);
const pages = args.pages.split(',');
for (const p of pages) if (!PAGES.includes(p)) throw new Error(`bench/cli: unknown page '${p}' (known: ${PAGES.join(', ')})`);

const median = (list) => [...list].sort((a, b) => a - b)[Math.floor(list.length / 2)];
const quartiles = (list) => {
  const s = [...list].sort((a, b) => a - b);
  return [s[Math.floor(s.length / 4)], s[Math.floor((3 * s.length) / 4)]].map((x) => Math.round(10 * x) / 10);
};
const summary = (d) => ({ max: d.maxLsb, mean: d.meanLsb, count: d.count });
const log = (...a) => console.error('bench:', ...a);

/** The float64 reference of the lesson as the page now shows it, or null with the reason. */
async function float64Reference(page) {
  try {
    const { measurePage } = await import('../research/accuracy/measure.js');
    const m = await measurePage(page, { root: REPO_ROOT });
    const mask = new Uint8Array(m.reference.mask.length);
    for (let i = 0; i < mask.length; i++) mask[i] = m.reference.mask[i] && !Number.isNaN(m.reference.values[3 * i]) ? 1 : 0;
    return { values: m.reference.values, mask, note: `lesson row vs it: max ${m.canvas.maxLsb}, mean ${m.canvas.meanLsb.toFixed(3)} LSB on ${m.canvas.count} pixels` };
  } catch (error) {
    return { values: null, mask: null, note: `unavailable (${error.message.split('\n')[0]}); error columns use the lesson's own output only` };
  }
}

// Pixels that are not the clear colour, eroded: the mask when no float64 reference is available.
function notBackground({ width, height, data }) {
  const mask = new Uint8Array(width * height);
  for (let i = 0; i < mask.length; i++) mask[i] = CLEAR.some((c, k) => data[4 * i + k] !== c) ? 1 : 0;
  return erode(mask, width, height, 1);
}

function geometryOf(row) {
  if (row.id === 'lesson') return meshFromObj(fs.readFileSync(path.join(REPO_ROOT, 'data/meshes/sphere.obj'), 'utf8')).geometry;
  return row.kind === 'sphere' ? sphereMesh(row.segments).geometry : null;
}

async function benchPage(lab, lesson) {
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
      const { rows: built, pageBackFaces } = await page.evaluate(async (s) => (await import('/research/bench/in-page.js')).setup(window.lab, s), specs);
      backFaces = pageBackFaces;
      for (const spec of specs) {
        const failed = built.find((b) => b.id === spec.id)?.error;
        if (!rows.has(spec.id)) rows.set(spec.id, { ...spec, ms: {}, ratio: {}, failed });
        if (failed) rows.get(spec.id).failed = failed;
      }
      const ids = built.filter((b) => !b.error).map((b) => b.id);
      const times = await page.evaluate(async ({ ids, frames }) => (await import('/research/bench/in-page.js')).time({ ids, frames }), { ids, frames });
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
        const state = await page.evaluate(() => ({ exposure: window.lab.uniforms.exposure.value, roughness: window.lab.uniforms.roughness.value, camera: window.lab.state.camera }));
        analytic = analyticSphere({ width: size, height: size, camera: { position: state.camera, fov: 70 }, lights: LIGHTS, exposure: state.exposure, roughness: state.roughness });
      }
      for (const id of ids) {
        const image = id === 'lesson' ? lessonImage : await grab(id);
        const row = rows.get(id);
        row.error = {
          vsLesson: summary(compareOnMask(image, lessonValues, mask)),
          vsFloat64: reference.values ? summary(compareOnMask(image, reference.values, reference.mask)) : null,
          vsAnalytic: analytic ? summary(compareOnMask(image, analytic.values, analytic.mask)) : null,
        };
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
    rows: [...rows.values()].map(({ id, label, group, kind, ms, quartiles: q, ratio, frames: n, error, geometry, failed }) =>
      ({ id, label, group, kind, ms, quartiles: q, ratio, frames: n, error, geometry, failed })),
  };
}

async function main() {
  const lab = await startLab({ plugins: [RESEARCH_PLUGIN] });
  const meta = { date: new Date().toISOString().slice(0, 16).replace('T', ' '), cpus: os.cpus().length, loadBefore: os.loadavg(), frames, browser: `Chromium ${lab.browser.version()}` };
  const results = { meta, pages: [], loads: [] };
  try {
    for (const lesson of pages) results.pages.push(await benchPage(lab, lesson));
    if (!args['no-loads']) {
      log('page loads…');
      results.loads = await measureLoads(lab);
    }
    if (!args['no-screenshots']) {
      log('error view screenshots…');
      results.screenshots = await errorViewScreenshots(lab, path.join(args.out, 'screenshots'));
    }
  } finally {
    await lab.close();
  }
  meta.loadAfter = os.loadavg();
  const text = markdown(results);
  fs.mkdirSync(args.out, { recursive: true });
  fs.writeFileSync(path.join(args.out, 'results.json'), `${JSON.stringify(results, null, 2)}\n`);
  fs.writeFileSync(path.join(args.out, 'RESULTS.md'), text);
  const readme = path.join(args.out, 'README.md');
  if (fs.existsSync(readme)) fs.writeFileSync(readme, spliceReadme(fs.readFileSync(readme, 'utf8'), text));
  console.log(text);
  log(`wrote ${path.relative(process.cwd(), path.join(args.out, 'RESULTS.md'))} and results.json`);
}

main().catch((error) => {
  console.error(error);
  process.exitCode = 1;
});
