// What each row of the benchmark is measured against: the float64 reference of the lesson as the
// page shows it, the lesson row's own picture (on its non-background pixels when no float64
// reference can be made), the analytic sphere for phong, and each row's geometry for its
// deviation from that sphere. Errors are in 8-bit steps (LSB) on the reference's mask.

import fs from 'node:fs';
import path from 'node:path';
import { REPO_ROOT } from '../../infra/browser.js';
import { compareOnMask, erode } from '../reference/image-diff.js';
import { meshFromObj } from '../../js/mesh.js';
import { sphereMesh } from '../page/variants.js';

const CLEAR = [0x70, 0x70, 0x80];

const summary = (d) => ({ max: d.maxLsb, mean: d.meanLsb, count: d.count });

/** The float64 reference of the lesson as the page now shows it, or null with the reason. */
export async function float64Reference(page) {
  try {
    const { measurePage } = await import('../accuracy/measure.js');
    const m = await measurePage(page, { root: REPO_ROOT });
    const mask = new Uint8Array(m.reference.mask.length);
    for (let i = 0; i < mask.length; i++) mask[i] = m.reference.mask[i] && !Number.isNaN(m.reference.values[3 * i]) ? 1 : 0;
    return {
      values: m.reference.values,
      mask,
      note: `lesson row vs it: max ${m.canvas.maxLsb}, mean ${m.canvas.meanLsb.toFixed(3)} LSB on ${m.canvas.count} pixels`,
    };
  } catch (error) {
    return {
      values: null,
      mask: null,
      note: `unavailable (${error.message.split('\n')[0]}); error columns use the lesson's own output only`,
    };
  }
}

// Pixels that are not the clear colour, eroded: the mask when no float64 reference is available.
export function notBackground({ width, height, data }) {
  const mask = new Uint8Array(width * height);
  for (let i = 0; i < mask.length; i++) mask[i] = CLEAR.some((c, k) => data[4 * i + k] !== c) ? 1 : 0;
  return erode(mask, width, height, 1);
}

export function geometryOf(row) {
  if (row.id === 'lesson') return meshFromObj(fs.readFileSync(path.join(REPO_ROOT, 'data/meshes/sphere.obj'), 'utf8')).geometry;
  return row.kind === 'sphere' ? sphereMesh(row.segments).geometry : null;
}

/**
 * The error of `image` against the lesson row's values (`lessonValues` on `mask`), the float64
 * `reference` and the `analytic` sphere (null when either is unavailable).
 */
export function errorsOf(image, { lessonValues, mask, reference, analytic }) {
  return {
    vsLesson: summary(compareOnMask(image, lessonValues, mask)),
    vsFloat64: reference.values ? summary(compareOnMask(image, reference.values, reference.mask)) : null,
    vsAnalytic: analytic ? summary(compareOnMask(image, analytic.values, analytic.mask)) : null,
  };
}
