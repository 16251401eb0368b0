// The float64 reference image of a lesson page: for every pixel the mesh
// covers in the float geometry pass (the research page's), the lesson's equation evaluated in
// float64 (LESSON_SHADERS) on the varyings the GPU interpolated there, on the 0..255 scale.
//
// Texture lookups: filter 'bilinear' is texture2D at magnification (sampleBilinear), exact
// wherever the texture is not minified; 'mipmap' (the default) adds the level of detail of
// the mipmap model. lambda comes from the lookup's coordinates at the pixel's 2x2 quad, which the GPU
// evaluates on the triangle covering the pixel; the pass's dFdx/dFdy of the varyings give those
// lanes exactly (coarse derivatives: lane 0 at the quad's lower-left pixel, lane 1 = lane 0 +
// dFdx, lane 2 = lane 0 + dFdy), and the lesson's lookups (LESSON_LOOKUPS) are evaluated on the
// lanes. Only the varyings those coordinates depend on (LESSON_DERIVATIVES) are moved.
//
// The pass is drawn without multisampling and the page's canvas with it, so a pixel on a
// silhouette holds a blend of the mesh and what is behind it on the page; `mask` keeps only the
// pixels whose 3x3 neighbourhood is covered (erode), `coverage` all of them.

import { LESSON_SHADERS, LESSON_QUANTITIES, LESSON_DERIVATIVES, LESSON_LOOKUPS } from './lesson-shading.js';
import { coverageMask, vec3At, screenDerivatives } from './float-pass.js';
import { erode } from './image-diff.js';
import { sampleBilinear } from './texture.js';
import { sampleCube } from './cube-map.js';
import { lambda2D, lambdaCube, sampleMipmapped, sampleCubeMipmapped } from './mipmap.js';

/**
 * @param {object} args
 * @param {string} args.lesson 'simpleTexture' | 'phong' | 'envMapping' | 'normalMapping'
 * @param {{width: number, height: number, buffers: Object<string, Float32Array>}} args.pass decoded
 *   (decodePass): LESSON_QUANTITIES, and for 'mipmap' the '.dx'/'.dy' of LESSON_DERIVATIVES
 * @param {object} args.scene lights and uniform values (as LESSON_SHADERS take them) and the images:
 *   diffuse, normalMap (loadImage images), envMap (loadCubeMap faces); an image with
 *   `mipmapped: false` is sampled at level 0 only (a LinearFilter texture)
 * @param {'mipmap'|'bilinear'} [args.filter='mipmap']
 * @param {'spec'|'swiftshader'} [args.lod='swiftshader'] the mipmap model's lambda approximations
 * @param {number} [args.margin=1] neighbourhood radius for `mask`
 * @param {Uint8Array} [args.only] shade only these pixels (the others stay NaN): a sweep asks
 *   for the reference where the page is black, not everywhere
 * @returns {{values: Float64Array, coverage: Uint8Array, mask: Uint8Array, undefinedPixels: number}}
 *   values: width * height * 3 display values (0..255, unrounded; NaN outside coverage and
 *   where the equation has no value, counted in undefinedPixels)
 */
export function renderReference({ lesson, pass, scene, filter = 'mipmap', lod = 'swiftshader', margin = 1, only = null }) {
  const shade = LESSON_SHADERS[lesson];
  if (!shade) throw new Error(`reference/page-reference: unknown lesson '${lesson}' (known: ${Object.keys(LESSON_SHADERS).join(', ')})`);
  if (!['mipmap', 'bilinear'].includes(filter))
    throw new Error(`reference/page-reference: filter must be 'mipmap' or 'bilinear', not '${filter}'`);
  const derivatives = filter === 'mipmap' ? LESSON_DERIVATIVES[lesson].flatMap((q) => [`${q}.dx`, `${q}.dy`]) : [];
  const missing = [...LESSON_QUANTITIES[lesson], ...derivatives].filter((q) => !pass.buffers[q]);
  if (missing.length) throw new Error(`reference/page-reference: ${lesson} needs ${missing.join(', ')} from the geometry pass`);

  const { width, height } = pass;
  const coverage = coverageMask(pass);
  const values = new Float64Array(width * height * 3).fill(NaN);
  let undefinedPixels = 0;
  for (let i = 0; i < width * height; i++) {
    if (!coverage[i] || (only && !only[i])) continue;
    const frag = makeFrag(pass, coverage, i);
    const lambdas = filter === 'mipmap' ? laneLambdas(pass, frag, LESSON_LOOKUPS[lesson], LESSON_DERIVATIVES[lesson], lod) : null;
    let call = 0;
    frag.texture2D = (name, uv) => {
      const image = imageOf(scene, name);
      const k = call++;
      return lambdas && image.mipmapped !== false
        ? sampleMipmapped(image, uv[0], uv[1], lambdaOf(lambdas, k, image))
        : sampleBilinear(image, uv[0], uv[1]);
    };
    frag.textureCube = (name, d) => {
      const cube = imageOf(scene, name);
      const k = call++;
      return lambdas && cube.mipmapped !== false ? sampleCubeMipmapped(cube, d, lambdaOf(lambdas, k, cube)) : sampleCube(cube, d);
    };
    const rgb = shade(frag, scene);
    if (!rgb) {
      undefinedPixels++;
      continue;
    }
    for (let c = 0; c < 3; c++) values[3 * i + c] = 255 * rgb[c];
  }
  return { values, coverage, mask: erode(coverage, width, height, margin), undefinedPixels };
}

// The k-th lookup's lambda; 0 (magnification) where the quad's lanes made fewer lookups.
const lambdaOf = (lambdas, k, image) => (lambdas[k] ? lambdas[k](image) : 0);

function imageOf(scene, name) {
  const image = { diffuse: scene.diffuse, normalMap: scene.normalMap, envMap: scene.envMap }[name];
  if (!image) throw new Error(`reference/page-reference: the scene has no '${name}' image`);
  return image;
}

// Frag keys of the pass's varyings.
const KEYS = { position: 'p', normal: 'n', uv: 'uv', tangent: 'T', bitangent: 'B' };

function makeFrag(pass, coverage, i) {
  const frag = { i };
  for (const [q, key] of Object.entries(KEYS)) if (pass.buffers[q]) frag[key] = vec3At(pass.buffers[q], i);
  if (frag.uv) frag.uv = frag.uv.slice(0, 2);
  // dFdx/dFdy of the position, only needed where a vector vanished (see LESSON_SHADERS).
  let d;
  const get = () => (d ??= screenDerivatives(pass, pass.buffers.position, coverage, i) ?? {});
  Object.defineProperties(frag, { dpdx: { get: () => get().dx ?? null }, dpdy: { get: () => get().dy ?? null } });
  return frag;
}

/**
 * Per lookup k of the pixel, (image) -> lambda, from the lookups' coordinates at the quad's
 * lanes 0, 1 (+x) and 2 (+y) (LESSON_LOOKUPS on the lanes' varyings).
 */
function laneLambdas(pass, frag, lookups, varyings, lod) {
  const { width, height } = pass;
  const lx = (frag.i % width) & 1;
  const ly = (height - 1 - Math.floor(frag.i / width)) & 1; // window y runs up, rows down
  const lanes = [
    [-lx, -ly],
    [1 - lx, -ly],
    [-lx, 1 - ly],
  ].map(([ox, oy]) => {
    const lane = { ...frag };
    for (const q of varyings) {
      const key = KEYS[q];
      const dx = pass.buffers[`${q}.dx`],
        dy = pass.buffers[`${q}.dy`],
        o = 4 * frag.i;
      lane[key] = frag[key].map((v, c) => v + ox * dx[o + c] + oy * dy[o + c]);
    }
    return lookups(lane).map(([, coord]) => coord);
  });
  return lanes[0].map((c0, k) => (image) => {
    const [c1, c2] = [lanes[1][k], lanes[2][k]];
    if (!c1 || !c2) return 0;
    if (image.posx) return lambdaCube(image.posx.width, c0, c1, c2, lod);
    return lambda2D(image, [c1[0] - c0[0], c1[1] - c0[1]], [c2[0] - c0[0], c2[1] - c0[1]], lod);
  });
}
