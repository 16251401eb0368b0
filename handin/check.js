// Browser side of the hand-in page: runs a lesson page in an iframe, as the student sees it, and
// reads it through captureLab, the same function the grader and the tests
// run in their pages (lab.shaderErrors at the HTML line, lab.snapshot() for a scene). The page is
// loaded once and each scene drawn on it through lab.reset, as the grader does. The iframe stays
// visible while it renders because browsers may not animate hidden frames, and lab.ready waits
// for a frame.
import { captureLab } from '../lesson/capture.js';

function within(promise, ms, what) {
  let timer;
  const late = new Promise((_, reject) => {
    timer = setTimeout(() => reject(new Error(what)), ms);
  });
  return Promise.race([promise, late]).finally(() => clearTimeout(timer));
}

/**
 * Opens `url` in an iframe inside `stage`. Resolves to { capture(params), close() }: capture
 * draws the scene `params` (null: the page as loaded) and resolves to captureLab's report (and
 * `antialias`: whether the canvas is multisampled), a failure included, never a rejection. close() removes the frame, so only one WebGL context
 * lives at a time.
 */
export function openFrame(stage, url, { timeoutMs = 60_000, width = 256, height = 256 } = {}) {
  const frame = document.createElement('iframe');
  frame.width = String(width + 16);
  frame.height = String(height + 16);
  frame.src = url;
  stage.replaceChildren(frame);
  let first = true;
  return {
    async capture(params = null) {
      // The first capture also waits for the page to start (window.lab) within the time limit.
      const request = { params, waitMs: first ? timeoutMs : 0 };
      first = false;
      try {
        const result = await within(captureLab(request, frame.contentWindow), timeoutMs, 'the page did not finish drawing');
        // Whether the canvas is multisampled: the self-check's comparison depends on it (limitsFor).
        const gl = frame.contentWindow.lab?.renderer?.getContext?.();
        return { ...result, antialias: gl ? (gl.getContextAttributes()?.antialias ?? true) && gl.getParameter(gl.SAMPLES) > 0 : true };
      } catch (err) {
        return { started: false, failure: err.message, errors: [], shaderErrors: [], warnings: [], png: null };
      }
    },
    close() {
      frame.remove();
    },
  };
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
