// One page state measured against the float64 reference, on a puppeteer-core
// page whose window.lab is ready (as openPage leaves it).
//
// Three comparisons, all on the pixels whose 3x3 neighbourhood the mesh's front faces cover
// (renderReference's mask) and where the reference has a value:
// - shader: the page's float colour target (its fragment shader's output, drawn like the
//   geometry pass: no multisampling) rounded to bytes as the canvas stores them, against the
//   reference. This is the accuracy of the page's equation and of the reference's model.
// - canvas: the 8-bit canvas (antialias: 4x MSAA) against the reference. A pixel that an edge
//   between two triangles crosses resolves the two triangles' fragments, each with its own
//   quad derivatives and so its own mip level; with a minified texture the blend is off by
//   several LSB there, which no per-pixel reference can model.
// - msaa: the canvas against the float target, reference-free: how much of `canvas` is that.

import { decodePass } from '../reference/float-pass.js';
import { renderReference } from '../reference/page-reference.js';
import { LESSON_QUANTITIES, LESSON_DERIVATIVES } from '../reference/lesson-shading.js';
import { compareOnMask, rgbValues } from '../reference/image-diff.js';
import { lambda2D } from '../reference/mipmap.js';
import { vec3At } from '../reference/float-pass.js';
import { decodePng } from '../../infra/png.js';
import { pngBytes } from '../../infra/open-page.js';
import { readPageState, readPageTextures, sceneFromState } from './page-state.js';

/** The quantities a lesson's reference needs from the page's geometry pass, plus its colour. */
export function passQuantities(lesson, { filter = 'mipmap', color = true } = {}) {
  const derivatives = filter === 'mipmap' ? LESSON_DERIVATIVES[lesson].flatMap((q) => [`${q}.dx`, `${q}.dy`]) : [];
  return [...LESSON_QUANTITIES[lesson], ...derivatives, ...(color ? ['color'] : [])];
}

/** The float colour target as an 8-bit image (round to nearest, as the canvas stores it). */
export function floatToImage({ width, height }, color) {
  const data = new Uint8Array(width * height * 4);
  for (let i = 0; i < color.length; i++) data[i] = Math.round(255 * Math.min(1, Math.max(0, color[i])));
  return { width, height, data };
}

/** The mask's pixels where the reference has a value. */
export function definedMask(mask, values) {
  const out = new Uint8Array(mask.length);
  for (let i = 0; i < mask.length; i++) out[i] = mask[i] && !Number.isNaN(values[3 * i]) ? 1 : 0;
  return out;
}

/**
 * Share of the mask's pixels where `image` is minified (lambda > 0 from the pass's uv
 * derivatives); null without derivatives (filter 'bilinear' does not ask for them).
 */
export function minifiedShare(pass, mask, image) {
  const { 'uv.dx': dx, 'uv.dy': dy } = pass.buffers;
  if (!dx || !dy) return null;
  if (image.width * image.height <= 1) return 0;
  let count = 0,
    minified = 0;
  for (let i = 0; i < mask.length; i++) {
    if (!mask[i]) continue;
    count++;
    if (lambda2D(image, vec3At(dx, i), vec3At(dy, i)) > 0) minified++;
  }
  return count ? minified / count : 0;
}

/**
 * Measures the page as it is now.
 * @param {import('puppeteer-core').Page} page
 * @param {object} options
 * @param {string} options.root the folder the page's files are served from
 * @param {'page'|'files'} [options.texels='page'] the GPU's texels, or the files decoded in Node
 * @param {'mipmap'|'bilinear'} [options.filter='mipmap'] renderReference's filter
 * @param {'swiftshader'|'spec'} [options.lod='swiftshader'] renderReference's lod
 * @returns {Promise<object>} { lesson, state, shader, canvas, msaa, minified, undefinedPixels,
 *   mask, reference, image, floatImage, pass, scene }; shader/canvas/msaa are compareOnMask
 *   results
 */
export async function measurePage(page, { root, texels = 'page', filter = 'mipmap', lod = 'swiftshader' }) {
  const lesson = await page.evaluate(() => window.lab.lesson);
  const result = await page.evaluate(
    async (quantities) => {
      // Packed to the covered pixels (the research page's covered: true): decodePass gives the same bits.
      const pass = await window.lab.geometryPass({ quantities, covered: true });
      return { pass, snapshot: await window.lab.snapshot() };
    },
    passQuantities(lesson, { filter }),
  );
  const pageState = await readPageState(page);
  const scene = sceneFromState(pageState, { root, texels: texels === 'page' ? await readPageTextures(page) : null });
  const pass = decodePass(result.pass);
  const image = decodePng(pngBytes(result.snapshot));
  const reference = renderReference({ lesson, pass, scene, filter, lod });
  const floatImage = floatToImage(pass, pass.buffers.color);
  const mask = definedMask(reference.mask, reference.values);
  const textures = [scene.diffuse, lesson === 'normalMapping' ? scene.normalMap : null].filter(Boolean);
  return {
    lesson,
    state: pageState.state,
    shader: compareOnMask(floatImage, reference.values, mask),
    canvas: compareOnMask(image, reference.values, mask),
    msaa: compareOnMask(image, rgbValues(floatImage), mask),
    // null for envMapping: its only texture is the cube map, whose lambda the lanes give per lookup.
    minified: textures.length && pass.buffers['uv.dx'] ? Math.max(...textures.map((t) => minifiedShare(pass, mask, t))) : null,
    undefinedPixels: reference.undefinedPixels,
    mask,
    reference,
    image,
    floatImage,
    pass,
    scene,
  };
}
