// NaN and Inf in a shader come out of a browser as black (or white) isolated pixels. A pixel
// that is black while its eight neighbours are clearly lit is such a speckle: real shading
// (a cosine going to 0) fades smoothly instead.
import { decodePng } from './compare.js';

const BLACK = 3; // sum of r+g+b at most this: black
const LIT = 90; // every neighbour's sum above this (30 per channel): clearly lit surroundings

/** Coordinates of isolated black pixels in a PNG buffer. */
export function findSpeckles(pngBuffer) {
  const { width, height, data } = decodePng(pngBuffer);
  const sum = (x, y) => {
    const i = (y * width + x) * 4;
    return data[i] + data[i + 1] + data[i + 2];
  };
  const found = [];
  for (let y = 1; y < height - 1; y++) {
    for (let x = 1; x < width - 1; x++) {
      if (sum(x, y) > BLACK) continue;
      let lit = true;
      for (let dy = -1; dy <= 1 && lit; dy++) {
        for (let dx = -1; dx <= 1; dx++) if ((dx || dy) && sum(x + dx, y + dy) <= LIT) lit = false;
      }
      if (lit) found.push([x, y]);
    }
  }
  return found;
}
