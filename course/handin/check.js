// Browser side of the hand-in page: runs a lesson page in an iframe, as the student sees it,
// and reads what js/lab.js exposes (window.lab.errors: shader errors at their HTML line;
// lab.snapshot(): the frame as a PNG). The iframe stays visible while it renders because
// browsers may not animate hidden frames, and lab.ready waits for a frame.

const POLL_MS = 50;

function until(test, timeoutMs, what) {
  const started = performance.now();
  return new Promise((resolve, reject) => {
    const tick = () => {
      let value;
      try {
        value = test();
      } catch {
        value = undefined;
      }
      if (value) resolve(value);
      else if (performance.now() - started > timeoutMs) reject(new Error(what));
      else setTimeout(tick, POLL_MS);
    };
    tick();
  });
}

/**
 * Opens `url` in an iframe inside `stage` and resolves to { errors, warnings, png (data URL) |
 * null, failure }. The frame is removed afterwards, so only one WebGL context lives at a time.
 */
export async function runPage(stage, url, { timeoutMs = 60_000, width = 256, height = 256 } = {}) {
  const frame = document.createElement('iframe');
  frame.width = String(width + 16);
  frame.height = String(height + 16);
  frame.src = url;
  stage.replaceChildren(frame);
  try {
    const lab = await until(() => frame.contentWindow?.lab, timeoutMs, 'the page did not start (window.lab missing)');
    await Promise.race([
      Promise.resolve(lab.ready).catch(() => {}),
      new Promise((_, reject) => setTimeout(() => reject(new Error('the page did not finish loading')), timeoutMs)),
    ]);
    const errors = Array.from(lab.errors ?? [], String);
    const warnings = Array.isArray(lab.warnings) ? lab.warnings.map(String) : [];
    const png = await lab.snapshot();
    return { errors, warnings, png, failure: null };
  } catch (err) {
    return { errors: [], warnings: [], png: null, failure: err.message };
  } finally {
    frame.remove();
  }
}

/** Decodes an image URL (a PNG data URL, or a file) into { width, height, data (RGBA) }. */
export async function imagePixels(src) {
  const image = new Image();
  image.src = src;
  await image.decode();
  const canvas = document.createElement('canvas');
  canvas.width = image.naturalWidth;
  canvas.height = image.naturalHeight;
  const context = canvas.getContext('2d', { willReadFrequently: true });
  context.drawImage(image, 0, 0);
  const { data } = context.getImageData(0, 0, canvas.width, canvas.height);
  return { width: canvas.width, height: canvas.height, data };
}

/** A data URL of RGBA pixels, for showing the difference image. */
export function pixelsUrl({ width, height, data }) {
  const canvas = document.createElement('canvas');
  canvas.width = width;
  canvas.height = height;
  canvas.getContext('2d').putImageData(new ImageData(new Uint8ClampedArray(data), width, height), 0, 0);
  return canvas.toDataURL('image/png');
}
