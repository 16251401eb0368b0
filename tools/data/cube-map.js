// Step 3: six-face cube map data/textures/Interior/ from the equirectangular
// HDRI interior.exr (Blender studio light, by Greg Zaal / HDRI Haven, CC0)
// shipped in Debian's blender-data.
//
// Every face texel is the average of SUPERSAMPLE^2 bilinear samples of the
// linear HDR panorama (antialiasing where the panorama is minified near the
// poles), then tone-mapped: exposure, extended Reinhard on luminance, exact
// sRGB encode. Face orientation follows faceDirection, so
// CubeTextureLoader().load([posx, negx, posy, negy, posz, negz]) as
// scene.background shows what the panorama shows with
// EquirectangularReflectionMapping.
import { debPackage, packageFile } from './sources.js';
import { readExr } from './hdr.js';
import { FACES, faceDirection, equirectUv } from './cube-faces.js';
import { sampleEquirect } from './float-image.js';
import { linearToSrgb, reinhardExtended, toByte } from './color.js';
import { writeJpeg } from './image-io.js';
import { withStep } from './errors.js';
import { dataPath } from './paths.js';

const PACKAGE = 'blender-data';
const SOURCE = 'usr/share/blender/datafiles/studiolights/world/interior.exr';
const FACE_SIZE = 512;
const SUPERSAMPLE = 3;
// Chosen by eye: the room's median luminance (~0.3) lands near mid-grey and
// the window keeps some curtain detail instead of clipping to white.
export const EXPOSURE = 1.5;
export const WHITE = 6;

/** Linear HDR RGB -> display sRGB bytes. */
export function toneMap(r, g, b) {
  const m = reinhardExtended(r * EXPOSURE, g * EXPOSURE, b * EXPOSURE, WHITE);
  return m.map((v) => toByte(linearToSrgb(v)));
}

/** Render one face of `pano` (float, top-first rows) as 8-bit RGB. */
export function renderFace(pano, face, size = FACE_SIZE) {
  const out = new Uint8Array(size * size * 3);
  const sample = [0, 0, 0];
  const n = SUPERSAMPLE;
  for (let j = 0; j < size; j++) {
    for (let i = 0; i < size; i++) {
      let r = 0;
      let g = 0;
      let b = 0;
      for (let sj = 0; sj < n; sj++) {
        for (let si = 0; si < n; si++) {
          const d = faceDirection(face, (i + (si + 0.5) / n) / size, (j + (sj + 0.5) / n) / size);
          const len = Math.hypot(d[0], d[1], d[2]);
          const [u, v] = equirectUv([d[0] / len, d[1] / len, d[2] / len]);
          sampleEquirect(pano, u * pano.width, (1 - v) * pano.height, sample);
          r += sample[0];
          g += sample[1];
          b += sample[2];
        }
      }
      const px = toneMap(r / (n * n), g / (n * n), b / (n * n));
      out.set(px, (j * size + i) * 3);
    }
  }
  return { width: size, height: size, channels: 3, data: out };
}

export async function buildCubeMap() {
  const pkg = debPackage(PACKAGE);
  const file = packageFile(pkg, SOURCE);
  const pano = await withStep(`${PACKAGE}: interior.exr`, () => readExr(file));
  for (const face of FACES) {
    await withStep(`${PACKAGE}: Interior/${face}.jpg`, () => {
      writeJpeg(dataPath('textures', 'Interior', `${face}.jpg`), renderFace(pano, face), 90);
    });
  }
  return {
    files: FACES.map((f) => `textures/Interior/${f}.jpg`),
    source: { pkg, path: SOURCE, size: [pano.width, pano.height] },
  };
}
