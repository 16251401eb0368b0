// The accuracy run behind `npm run accuracy`: each scene opened in headless Chromium, measured
// against the float64 reference (measurePage), envMapping also against three's own mirror
// (renderThreeMirror), heatmaps written (heatmapImage), one summary row each.

import fs from 'node:fs';
import path from 'node:path';
import { startLab, REPO_ROOT } from '../../infra/browser.js';
import { RESEARCH_ENTRY } from '../entry.js';
import { openPage } from '../../infra/open-page.js';
import { decodePng, encodePng } from '../../infra/png.js';
import { compareOnMask, rgbValues } from '../reference/image-diff.js';
import { decodeFloat32 } from '../reference/float-pass.js';
import { measurePage, floatToImage } from './measure.js';
import { renderThreeMirror } from './three-envmap.js';
import { heatmapImage } from './heatmap.js';
import { ACCURACY_SCENES } from './scenes.js';

export const DEFAULT_OUT = path.join(REPO_ROOT, 'tests/output/accuracy');

/** compareOnMask's result reduced to the report's numbers. */
export function summary(diff) {
  return {
    pixels: diff.count,
    maxLsb: diff.maxLsb,
    meanLsb: diff.meanLsb,
    overOneShare: diff.count ? diff.overOne / diff.count : 0,
    worst: diff.worst,
  };
}

/** Measures one opened page; writes its heatmaps under outDir as <page>-<scene>[.canvas].png. */
export async function measureScene(opened, { page, name }, { outDir = DEFAULT_OUT, root = REPO_ROOT, ...options } = {}) {
  const m = await measurePage(opened.page, { root, ...options });
  const row = {
    page,
    scene: name,
    state: m.state,
    shader: summary(m.shader),
    canvas: summary(m.canvas),
    msaa: summary(m.msaa),
    minified: m.minified,
    undefinedPixels: m.undefinedPixels,
    heatmaps: {},
  };
  const write = (suffix, image) => {
    const file = path.join(outDir, `${page}-${name}${suffix}.png`);
    fs.mkdirSync(outDir, { recursive: true });
    fs.writeFileSync(file, encodePng(image));
    return path.relative(root, file);
  };
  row.heatmaps.shader = write('', heatmapImage(m.floatImage, m.reference.values, m.mask));
  row.heatmaps.canvas = write('.canvas', heatmapImage(m.image, m.reference.values, m.mask));
  if (page === 'envMapping') {
    const three = await renderThreeMirror(opened.page);
    const threeCanvas = decodePng(three.snapshot);
    const threeFloat = floatToImage(m.pass, decodeFloat32(three.color));
    row.three = {
      lights: three.lights,
      canvas: summary(compareOnMask(m.image, rgbValues(threeCanvas), m.mask)),
      shader: summary(compareOnMask(m.floatImage, rgbValues(threeFloat), m.mask)),
      reference: summary(compareOnMask(threeFloat, m.reference.values, m.mask)),
    };
    row.heatmaps.three = write('.three', heatmapImage(m.image, rgbValues(threeCanvas), m.mask));
  }
  return row;
}

/**
 * Runs the scenes; resolves to their rows. `lab` (startLab's) is started and closed
 * here unless one is passed in.
 */
export async function runAccuracy({ scenes = ACCURACY_SCENES, size = '512x512', outDir = DEFAULT_OUT, lab = null, ...options } = {}) {
  const owned = !lab;
  lab ??= await startLab({ imports: RESEARCH_ENTRY });
  const rows = [];
  try {
    for (const scene of scenes) {
      const opened = await openPage(lab, `${scene.page}.html`, { size, ui: 0, axes: 0, ...scene.params });
      try {
        rows.push({ ...(await measureScene(opened, scene, { outDir, ...options })), about: scene.about, params: scene.params });
      } finally {
        await opened.close();
      }
    }
  } finally {
    if (owned) await lab.close();
  }
  fs.mkdirSync(outDir, { recursive: true });
  fs.writeFileSync(path.join(outDir, 'accuracy.json'), `${JSON.stringify({ size, options, rows }, null, 2)}\n`);
  return rows;
}
