// Reads an OpenEXR panorama with three.js's own EXRLoader, so the build sees
// the pixels exactly as three would. EXRLoader returns RGBA rows bottom-first
// (flipY = false, row 0 = v = 0); we flip them to the top-first layout of
// the build's float images and drop alpha. Negative values (present in some HDRIs from
// camera processing) are clamped to 0.
import fs from 'node:fs';
import { FloatType } from 'three';
import { EXRLoader } from 'three/addons/loaders/EXRLoader.js';
import { createFloatImage } from './float-image.js';

export function readExr(file) {
  const bytes = fs.readFileSync(file);
  const loader = new EXRLoader();
  loader.setDataType(FloatType); // full float output instead of packed halves
  const tex = loader.parse(bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength));
  const { width, height, data } = tex;
  const stride = data.length / (width * height);
  if (stride !== 4 && stride !== 3) throw new Error(`unexpected EXR layout (${stride} values per pixel)`);
  const out = createFloatImage(width, height, 3);
  for (let y = 0; y < height; y++) {
    const srcRow = height - 1 - y;
    for (let x = 0; x < width; x++) {
      const s = (srcRow * width + x) * stride;
      const o = (y * width + x) * 3;
      for (let c = 0; c < 3; c++) out.data[o + c] = Math.max(0, data[s + c]);
    }
  }
  return out;
}
