// The checks of the extreme sweeps for one page state, on a puppeteer-core page
// whose window.lab is ready: NaN or Inf in the float geometry pass or in the float colour target
// (with and without strict math, the research page's strictMath), and pixels of the object that the page
// paints black where the float64 reference is not black. The 8-bit canvas is not read: SwiftShader
// turns NaN into finite bytes (and its clamp drops a NaN operand), so only a float target shows it.
//
// The state's line helpers (normals, tangents) are hidden while the colour is drawn: they are
// three's, not the lesson's, and their lines would cover the pixels checked.
//
// The geometry arrives packed to the covered pixels (by the research plugin, decoded to the
// same bits): most of a target is background, and sending it is most of a pass.

import { decodePass, coverageMask, nonFinite } from '../reference/float-pass.js';
import { renderReference } from '../reference/page-reference.js';
import { readPageState, sceneFromState } from './page-state.js';
import { passQuantities } from './measure.js';

// Black: every channel rounds to byte 0. Not black: some channel of the reference above 4 LSB,
// well clear of the reference's own sub-LSB differences (this folder's README).
export const BLACK = 0.5 / 255;
export const LIT = 4;

/** In the page: the geometry pass and the colour in both math modes, then strictMath as it was. */
function readPasses(page, quantities) {
  return page.evaluate(async (q) => {
    const { lab } = window;
    const hidden = [];
    lab.scene.traverse((o) => {
      if (o.isLine && o.visible) hidden.push(o);
    });
    const strictBefore = lab.state.strictMath;
    try {
      hidden.forEach((o) => {
        o.visible = false;
      });
      const first = await lab.geometryPass({ quantities: q, covered: true });
      await lab.set({ strictMath: !strictBefore });
      const second = await lab.geometryPass({ quantities: ['color'] });
      const [loose, strict] = strictBefore ? [second, first] : [first, second];
      return {
        pass: { ...first, data: { ...first.data, color: loose.data.color } },
        strictColor: strict.data.color,
        errors: lab.errors.map(String),
      };
    } finally {
      await lab.set({ strictMath: strictBefore });
      hidden.forEach((o) => {
        o.visible = true;
      });
    }
  }, quantities);
}

/** Object pixels the float colour paints black where the reference is brighter than LIT. */
export function blackPixels({ lesson, pass, color, coverage, scene }, keep = 5) {
  const { width } = pass;
  const dark = new Uint8Array(coverage.length);
  for (let i = 0; i < coverage.length; i++) {
    dark[i] = coverage[i] && [0, 1, 2].every((c) => Math.abs(color[4 * i + c]) <= BLACK) ? 1 : 0;
  }
  const { values } = renderReference({ lesson, pass, scene, only: dark });
  const found = [];
  for (let i = 0; i < dark.length; i++) {
    if (!dark[i] || !(Math.max(values[3 * i], values[3 * i + 1], values[3 * i + 2]) > LIT)) continue;
    found.push({ x: i % width, y: Math.floor(i / width), reference: [0, 1, 2].map((c) => Number(values[3 * i + c].toFixed(2))) });
  }
  return { count: found.length, dark: dark.reduce((a, b) => a + b, 0), first: found.slice(0, keep) };
}

/**
 * Checks the page as it is. `texels`: the page's textures (readPageTextures),
 * read once per page by the caller since the sweep does not change them.
 * @returns {Promise<{lesson: string, covered: number, pass: object, color: object, strictColor: object,
 *   black: object, strictBlack: object, errors: string[]}>} pass/color: nonFinite's
 *   reports (the geometry on the covered pixels, the colour on the whole frame)
 */
export async function checkState(page, { root, texels }) {
  const lesson = await page.evaluate(() => window.lab.lesson);
  const raw = await readPasses(page, passQuantities(lesson));
  const pass = decodePass(raw.pass);
  const strictColor = decodePass({ width: pass.width, height: pass.height, data: { color: raw.strictColor } }).buffers.color;
  const coverage = coverageMask(pass);
  const { color, ...geometry } = pass.buffers;
  const scene = sceneFromState(await readPageState(page), { root, texels });
  const frame = (buffer) => nonFinite({ ...pass, buffers: { color: buffer } }).color;
  const inputs = { lesson, pass, coverage, scene };
  return {
    lesson,
    covered: coverage.reduce((a, b) => a + b, 0),
    pass: nonFinite({ ...pass, buffers: geometry }, coverage),
    color: frame(color),
    strictColor: frame(strictColor),
    black: blackPixels({ ...inputs, color }),
    strictBlack: blackPixels({ ...inputs, color: strictColor }),
    errors: raw.errors,
  };
}
