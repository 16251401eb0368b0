// Cube maps for the float64 reference: the six faces envMapping.html samples, and the lookup
// textureCube() does at magnification, in float64.
//
// The faces are the files' in three.js's orientation, as the layer's copyCubeMap leaves them
// on the GPU: three.js mirrors x when it samples an image CubeTexture and the copy (a background
// drawn by a CubeCamera) bakes that in. A direction d of that copy reads the files along
// (-d.x, d.y, d.z): by table 3.21 that is +x's texel from -x's file and -x's from +x's, every
// face mirrored left to right (s -> 1 - s, t kept).
//
// Face selection and face coordinates: OpenGL ES 3.0, section 3.8.9, table 3.21 (the major
// axis of the direction picks the face; sc, tc are the other two components with the signs of
// the table; s = (sc / |ma| + 1) / 2, t = (tc / |ma| + 1) / 2). three's CubeTextureLoader
// uploads the faces with flipY = false, so t = 0 is the first (top) row of each image file.
// Filtering: bilinear, seamless (WebGL2 cube maps are always seamless, OpenGL ES 3.0 section
// 3.8.9.1): a texel of the 2x2 footprint that falls off the face is taken from the face its
// direction enters, at the nearest texel there. (Where two coordinates fall off at once, a cube
// corner, the spec leaves the texel to the implementation; here the direction decides.)
// Mipmaps: three builds them for cube maps too; see the mipmap model (sampleCubeMipmapped).

import path from 'node:path';
import { loadImage } from './texture.js';

export const FACES = ['posx', 'negx', 'posy', 'negy', 'posz', 'negz'];

/**
 * The faces the page samples, from posx.jpg ... negz.jpg in a folder (the layer's CUBE_FACES
 * and file names): threeOrientation of the files.
 */
export function loadCubeMap(folder) {
  return threeOrientation(Object.fromEntries(FACES.map((face) => [face, loadImage(path.join(folder, `${face}.jpg`))])));
}

// The file each face of the copy comes from (the x faces swap; see the top of this file).
const SOURCE_FACE = { posx: 'negx', negx: 'posx', posy: 'posy', negy: 'negy', posz: 'posz', negz: 'negz' };

/** Six face images as the files hold them -> the faces of the layer's copy of them (copyCubeMap). */
export function threeOrientation(files) {
  return Object.fromEntries(FACES.map((face) => [face, mirrorRows(files[SOURCE_FACE[face]])]));
}

function mirrorRows({ width, height, data }) {
  const out = new Uint8Array(data.length);
  for (let j = 0; j < height; j++) {
    for (let i = 0; i < width; i++) out.set(data.subarray(4 * (j * width + i), 4 * (j * width + i) + 4), 4 * (j * width + width - 1 - i));
  }
  return { width, height, data: out };
}

/**
 * The face and (s, t) in [0, 1] that direction d selects (table 3.21). Ties between equal
 * components go to x, then y, then z (implementations may differ there; it is a set of
 * measure zero).
 * @returns {{face: string, s: number, t: number}}
 */
export function cubeFace([x, y, z]) {
  const ax = Math.abs(x),
    ay = Math.abs(y),
    az = Math.abs(z);
  if (!(ax > 0 || ay > 0 || az > 0)) throw new Error('reference/cube-map: a zero direction selects no face');
  let face, sc, tc, ma;
  if (ax >= ay && ax >= az) {
    [face, sc, tc, ma] = x > 0 ? ['posx', -z, -y, ax] : ['negx', z, -y, ax];
  } else if (ay >= az) {
    [face, sc, tc, ma] = y > 0 ? ['posy', x, z, ay] : ['negy', x, -z, ay];
  } else {
    [face, sc, tc, ma] = z > 0 ? ['posz', x, -y, az] : ['negz', -x, -y, az];
  }
  return { face, s: (sc / ma + 1) / 2, t: (tc / ma + 1) / 2 };
}

// Direction of face coordinates (s, t), the inverse of table 3.21 with |ma| = 1; s, t may lie
// outside [0, 1] (a texel beyond the face's edge, on its plane extended).
const FACE_DIRECTION = {
  posx: (sc, tc) => [1, -tc, -sc],
  negx: (sc, tc) => [-1, -tc, sc],
  posy: (sc, tc) => [sc, 1, tc],
  negy: (sc, tc) => [sc, -1, -tc],
  posz: (sc, tc) => [sc, -tc, 1],
  negz: (sc, tc) => [-sc, -tc, -1],
};

function texel(cube, face, i, j, out, weight) {
  let image = cube[face];
  if (i < 0 || j < 0 || i >= image.width || j >= image.height) {
    const other = cubeFace(FACE_DIRECTION[face]((2 * (i + 0.5)) / image.width - 1, (2 * (j + 0.5)) / image.height - 1));
    image = cube[other.face];
    i = Math.min(image.width - 1, Math.max(0, Math.floor(other.s * image.width)));
    j = Math.min(image.height - 1, Math.max(0, Math.floor(other.t * image.height)));
  }
  const o = 4 * (j * image.width + i);
  for (let c = 0; c < 3; c++) out[c] += (weight * image.data[o + c]) / 255;
}

/** textureCube(cube, d).rgb at magnification, seamless, in [0, 1]. `cube`: six faces of one level. */
export function sampleCube(cube, d) {
  const { face, s, t } = cubeFace(d);
  const { width, height } = cube[face];
  const x = s * width - 0.5,
    y = t * height - 0.5;
  const i0 = Math.floor(x),
    j0 = Math.floor(y);
  const a = x - i0,
    b = y - j0;
  const out = [0, 0, 0];
  texel(cube, face, i0, j0, out, (1 - a) * (1 - b));
  texel(cube, face, i0 + 1, j0, out, a * (1 - b));
  texel(cube, face, i0, j0 + 1, out, (1 - a) * b);
  texel(cube, face, i0 + 1, j0 + 1, out, a * b);
  return out;
}
