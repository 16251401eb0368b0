// Pure-JS image codecs: jpeg-js for JPEG, pngjs for PNG. Images travel through
// the build as { width, height, channels, data } with 8-bit data, or as float
// images (createFloatImage's) while they are being filtered.
import fs from 'node:fs';
import path from 'node:path';
import jpeg from 'jpeg-js';
import { PNG } from 'pngjs';
import { rel } from './paths.js';

/** Decode a JPEG file to RGBA bytes. */
export function readJpeg(file) {
  const img = jpeg.decode(fs.readFileSync(file), { useTArray: true, formatAsRGBA: true });
  return { width: img.width, height: img.height, channels: 4, data: img.data };
}

function toRgba({ width, height, channels, data }) {
  if (channels === 4) return data;
  const out = new Uint8Array(width * height * 4);
  for (let i = 0, n = width * height; i < n; i++) {
    for (let c = 0; c < 3; c++) out[i * 4 + c] = data[i * channels + (channels === 1 ? 0 : c)];
    out[i * 4 + 3] = 255;
  }
  return out;
}

function writeFile(file, bytes) {
  fs.mkdirSync(path.dirname(file), { recursive: true });
  fs.writeFileSync(file, bytes);
  console.log(`build-data: wrote ${rel(file)} (${(bytes.length / 1024).toFixed(1)} KiB)`);
}

/** Encode an 8-bit image as baseline JPEG (jpeg-js output is deterministic). */
export function writeJpeg(file, image, quality = 90) {
  const { data } = jpeg.encode({ width: image.width, height: image.height, data: toRgba(image) }, quality);
  writeFile(file, data);
}

/** Encode an 8-bit image as an opaque RGB PNG (alpha dropped). */
export function writePng(file, image) {
  const png = new PNG({ width: image.width, height: image.height });
  png.data = Buffer.from(toRgba(image));
  writeFile(file, PNG.sync.write(png, { colorType: 2 }));
}
