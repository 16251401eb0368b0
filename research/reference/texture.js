// 2D textures for the float64 reference: the image files the pages load, decoded in Node, and
// the lookup texture2D() does at magnification, in float64.
//
// How the pages' textures are set up (the layer's loadTexture): three's TextureLoader with its defaults
// flipY = true (the image's bottom row is t = 0, so uv (0, 0) is the image's bottom-left),
// wrapS = RepeatWrapping (the sphere's seam at u = 0/1), wrapT = ClampToEdgeWrapping,
// magFilter = LinearFilter, NoColorSpace (the shaders decode sRGB themselves, so the texel is
// the file's byte / 255). Bilinear filtering follows OpenGL ES 3.0, section 3.8.10: with
// u' = u W - 1/2, the texels floor(u') and floor(u') + 1 are mixed by frac(u'), wrapped per axis.
//
// Minification: the pages' textures have mipmaps (LinearMipmapLinearFilter); where the texture
// is minified the GPU blends coarser levels, which the mipmap model adds on top of this lookup.

import fs from 'node:fs';
import jpeg from 'jpeg-js';
import pngjs from 'pngjs';

/** RGBA bytes of a PNG or JPEG file's contents (by signature), with the name in errors. */
export function decodeImage(bytes, name = 'image') {
  const buf = Buffer.from(bytes);
  try {
    if (buf[0] === 0x89 && buf.toString('latin1', 1, 4) === 'PNG') {
      const { width, height, data } = pngjs.PNG.sync.read(buf);
      return { width, height, data: new Uint8Array(data.buffer, data.byteOffset, data.length) };
    }
    if (buf[0] === 0xff && buf[1] === 0xd8) {
      const { width, height, data } = jpeg.decode(buf, { useTArray: true, formatAsRGBA: true });
      return { width, height, data };
    }
  } catch (error) {
    throw new Error(`reference/texture: cannot decode ${name}: ${error.message}`, { cause: error });
  }
  throw new Error(`reference/texture: ${name} is neither PNG nor JPEG`);
}

/** Reads and decodes an image file. */
export function loadImage(file) {
  return decodeImage(fs.readFileSync(file), file);
}

/** A 1x1 image of one colour: the pages' stand-in when no file is chosen (the layer's solidTexture). */
export function solidImage([r, g, b]) {
  return { width: 1, height: 1, data: new Uint8Array([r, g, b, 255]) };
}

const wrapIndex = {
  repeat: (i, n) => ((i % n) + n) % n,
  clamp: (i, n) => Math.min(n - 1, Math.max(0, i)),
};

/**
 * Bilinear texel lookup, as texture2D(sampler, uv).rgb at magnification, in [0, 1].
 * @param {{width: number, height: number, data: Uint8Array}} image RGBA bytes, top row first
 * @param {number} u
 * @param {number} v
 * @param {{wrapS?: 'repeat'|'clamp', wrapT?: 'repeat'|'clamp', flipY?: boolean}} [options]
 *   the pages' defaults: repeat in u, clamp in v, flipY (three's TextureLoader)
 * @returns {number[]} [r, g, b]
 */
export function sampleBilinear(image, u, v, { wrapS = 'repeat', wrapT = 'clamp', flipY = true } = {}) {
  const { width, height, data } = image;
  const x = u * width - 0.5;
  const y = v * height - 0.5;
  const i0 = Math.floor(x);
  const j0 = Math.floor(y);
  const a = x - i0;
  const b = y - j0;
  const is = [wrapIndex[wrapS](i0, width), wrapIndex[wrapS](i0 + 1, width)];
  // Row j of the texture (t up) is row height - 1 - j of the file when flipped on upload.
  const row = (j) => (flipY ? height - 1 - j : j);
  const js = [row(wrapIndex[wrapT](j0, height)), row(wrapIndex[wrapT](j0 + 1, height))];
  const out = [0, 0, 0];
  const weights = [(1 - a) * (1 - b), a * (1 - b), (1 - a) * b, a * b];
  for (let k = 0; k < 4; k++) {
    const o = 4 * (js[k >> 1] * width + is[k & 1]);
    for (let c = 0; c < 3; c++) out[c] += weights[k] * data[o + c];
  }
  return out.map((x) => x / 255);
}
