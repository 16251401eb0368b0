// PNG encode and decode (pngjs) for every room: the tests' references, the grader's images,
// the accuracy tools' heatmaps.
import pngjs from 'pngjs';

const { PNG } = pngjs;

/** @returns {{ width: number, height: number, data: Buffer }} RGBA, 4 bytes per pixel. */
export function decodePng(buf) {
  try {
    const { width, height, data } = PNG.sync.read(buf);
    return { width, height, data };
  } catch (err) {
    throw new Error(`png: not a valid PNG (${err.message}); pass the Buffer of a PNG file or of lab.snapshot()`, { cause: err });
  }
}

/** Encodes RGBA pixels ({ width, height, data }) as a PNG Buffer. */
export function encodePng({ width, height, data }) {
  if (!data || data.length !== width * height * 4) {
    throw new Error(`png: encodePng needs ${width}x${height}x4 = ${width * height * 4} bytes of RGBA data, got ${data?.length}`);
  }
  // Paeth on every row at zlib's default level: far quicker than pngjs's default (every filter
  // tried per row, level 9) for about the same file size (bench RESULTS, "PNG encoding").
  const options = { width, height, filterType: 4, deflateLevel: 6 };
  const png = new PNG(options);
  Buffer.from(data.buffer, data.byteOffset, data.length).copy(png.data);
  return PNG.sync.write(png, options);
}
