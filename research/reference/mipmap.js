// Mipmapped lookups for the float64 reference: what texture2D()/textureCube() return where the
// texture is minified (the pages' textures use LinearMipmapLinearFilter: three's default for
// TextureLoader and CubeTextureLoader textures).
//
// OpenGL ES 3.0, section 3.8.10: the level of detail is lambda = log2(rho), rho the larger of
// the screen-space footprints |d(uW, vH)/dx| and |d(uW, vH)/dy| (eq. 3.17 allows either the
// exact lengths or an approximation); lambda <= 0 magnifies (level 0, bilinear); above it the
// levels floor(lambda) and floor(lambda) + 1 are each sampled bilinearly and mixed by
// frac(lambda), lambda clamped to the last level. The derivatives come from the 2x2 pixel quad
// the fragment belongs to (dFdx/dFdy, GLSL ES 3.00 section 8.9, are differences between
// neighbouring fragments):
// d/dx = value(x0 + 1, y0) - value(x0, y0), d/dy = value(x0, y0 + 1) - value(x0, y0) at the
// quad's lower-left pixel, one lambda for the four pixels, as software and most GPU rasterisers do.
//
// The levels are built like glGenerateMipmap on a power-of-two texture: each texel of level k + 1
// the mean of its 2x2 (or 2x1) texels in level k, rounded to the nearest byte, ties to even
// (glGenerateMipmap's "repeated, filtered reduction", section 3.8.10, leaves the filter to the
// implementation; ties to even is what a float-to-integer conversion in the default rounding
// mode gives, and matches the levels Chromium's SwiftShader builds bit for bit, 2D and cube, as
// the accuracy tests' geometry-pass check shows).
//
// The approximations are the implementation's to choose, so `lod` names one of two:
// - 'spec': exact log2, and for cube maps the derivatives of (s, t) on the face the quad's
//   first lane selects;
// - 'swiftshader' (what the tests' renderer does, src/Pipeline/SamplerCore.cpp, log2sqrt and
//   computeLodCube): log2 by the mantissa-linear e + (m - 1) of m 2^e (off by up to 0.086),
//   taken of rho^4 / 4 for 2D textures (so off by up to 0.022) and of rho^2 / 2 for cube maps,
//   whose rho is the largest two-axis Manhattan footprint of the lanes' directions projected on
//   the cube, times the face size. Chromium's SwiftShader draws every page the tests check, and
//   the trilinear weight moves by as much as lambda does.

import { sampleBilinear } from './texture.js';
import { cubeFace, sampleCube, FACES } from './cube-map.js';

const chains = new WeakMap();

/** Nearest integer, ties to even (IEEE 754 roundTiesToEven). */
export function roundHalfEven(x) {
  const r = Math.round(x);
  return r - x === 0.5 && r % 2 !== 0 ? r - 1 : r;
}

/** The image's mip levels, level 0 first (cached per texel array, so copies of the image share them). */
export function mipChain(image) {
  if (chains.has(image.data)) return chains.get(image.data);
  const levels = [image];
  let level = image;
  while (level.width > 1 || level.height > 1) {
    const width = Math.max(1, level.width >> 1),
      height = Math.max(1, level.height >> 1);
    const sx = level.width > 1 ? 2 : 1,
      sy = level.height > 1 ? 2 : 1;
    const data = new Uint8Array(width * height * 4);
    for (let y = 0; y < height; y++) {
      for (let x = 0; x < width; x++) {
        for (let c = 0; c < 4; c++) {
          let sum = 0;
          for (let j = 0; j < sy; j++) for (let i = 0; i < sx; i++) sum += level.data[4 * ((sy * y + j) * level.width + sx * x + i) + c];
          data[4 * (y * width + x) + c] = roundHalfEven(sum / (sx * sy));
        }
      }
    }
    level = { width, height, data };
    levels.push(level);
  }
  chains.set(image.data, levels);
  return levels;
}

const f32 = new Float32Array(1);
const i32 = new Int32Array(f32.buffer);

/** SwiftShader's log2 approximation of a positive float32 (see the header). */
export function piecewiseLog2(x) {
  f32[0] = x;
  return (i32[0] - 0x3f800000) / 2 ** 23;
}

/** lambda from the squared footprint rho^2 (texel units). */
export function lambdaFromRho2(rho2, lod = 'spec') {
  if (!(rho2 > 0)) return -Infinity;
  // log2(sqrt(rho2)); SwiftShader squares first "for an extra bit": 0.25 log2(rho2^2).
  return lod === 'swiftshader' ? 0.25 * piecewiseLog2(Math.fround(rho2 * rho2)) : 0.5 * Math.log2(rho2);
}

/** lambda of a 2D texture from the quad's uv differences (texture coordinates, not texels). */
export function lambda2D({ width, height }, duvdx, duvdy, lod = 'spec') {
  const ax = duvdx[0] * width,
    ay = duvdx[1] * height,
    bx = duvdy[0] * width,
    by = duvdy[1] * height;
  return lambdaFromRho2(Math.max(ax * ax + ay * ay, bx * bx + by * by), lod);
}

/** lambda of a cube map (faces `size` texels wide) from the lookup directions of lanes 0, 1 (+x), 2 (+y). */
export function lambdaCube(size, d0, dx, dy, lod = 'spec') {
  if (lod === 'swiftshader') {
    const project = (d) => scaleTo(d, 0.5 / Math.max(Math.abs(d[0]), Math.abs(d[1]), Math.abs(d[2])));
    const [p0, p1, p2] = [d0, dx, dy].map(project);
    const footprint = (p) => {
      const [a, b, c] = [0, 1, 2].map((k) => Math.abs(p[k] - p0[k]));
      return Math.max(a + b, a + c, b + c);
    };
    const rho = Math.max(footprint(p1), footprint(p2)) * size;
    return rho > 0 ? 0.5 * piecewiseLog2(Math.fround(rho * rho)) : -Infinity;
  }
  const { face } = cubeFace(d0);
  const [s0, t0] = faceCoords(face, d0),
    [s1, t1] = faceCoords(face, dx),
    [s2, t2] = faceCoords(face, dy);
  return lambdaFromRho2(Math.max((s1 - s0) ** 2 + (t1 - t0) ** 2, (s2 - s0) ** 2 + (t2 - t0) ** 2) * size * size, lod);
}

const scaleTo = (d, k) => [d[0] * k, d[1] * k, d[2] * k];

// (s, t) of direction d projected on a given face (table 3.21), even when d's own major axis
// is another one: the quad's derivatives are taken on one face.
function faceCoords(face, [x, y, z]) {
  const table = {
    posx: [-z, -y, x],
    negx: [z, -y, -x],
    posy: [x, z, y],
    negy: [x, -z, -y],
    posz: [x, -y, z],
    negz: [-x, -y, -z],
  };
  const [sc, tc, ma] = table[face];
  return [(sc / ma + 1) / 2, (tc / ma + 1) / 2];
}

/** Trilinear mix of two bilinear lookups at lambda (magnification: level 0). */
function mixLevels(levels, lambda, lookup) {
  const last = levels.length - 1;
  const l = Math.min(last, Math.max(0, lambda));
  const k = Math.floor(l);
  const a = lookup(levels[k]);
  if (k === last || l === k) return a;
  const b = lookup(levels[k + 1]);
  const t = l - k;
  return a.map((x, c) => x + t * (b[c] - x));
}

/** texture2D at lambda (pages' wrap: repeat in u, clamp in v; flipY), rgb in [0, 1]. */
export function sampleMipmapped(image, u, v, lambda, options) {
  return mixLevels(mipChain(image), lambda, (level) => sampleBilinear(level, u, v, options));
}

/** textureCube at lambda (seamless, sampleCube), rgb in [0, 1]; faces as loadCubeMap gives them. */
export function sampleCubeMipmapped(cube, d, lambda) {
  const key = cube.posx.data;
  if (!cubeLevels.has(key)) {
    const faceChains = FACES.map((face) => mipChain(cube[face]));
    cubeLevels.set(
      key,
      faceChains[0].map((_, k) => Object.fromEntries(FACES.map((face, f) => [face, faceChains[f][k]]))),
    );
  }
  return mixLevels(cubeLevels.get(key), lambda, (level) => sampleCube(level, d));
}

// Per cube map (by its +x texels), its levels as six-face sets (sampleCube takes one level).
const cubeLevels = new WeakMap();
