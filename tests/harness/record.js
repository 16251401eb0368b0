// The record kept beside each reference image, tests/references/<page>/<scene>.json: what made
// the PNG (browser and WebGL renderer), which scene it shows (page, params, size) and a hash of
// its pixels. expectMatchesReference reads it to choose the rule (exact on the same browser and renderer,
// the grading metric elsewhere) and to refuse a reference whose scene or pixels changed without
// a rebaseline, so a reference cannot silently go stale.
import fs from 'node:fs';
import crypto from 'node:crypto';

/** sha256 of the RGBA pixels (not of the PNG bytes: two encoders may pack the same pixels differently). */
export function pixelHash({ width, height, data }) {
  return crypto.createHash('sha256').update(`${width}x${height}:`).update(data).digest('hex');
}

/** JSON with keys in a fixed order, so a record rewritten with the same content is byte-identical. */
function canonical(value) {
  if (Array.isArray(value)) return value.map(canonical);
  if (value && typeof value === 'object') {
    return Object.fromEntries(
      Object.keys(value)
        .sort()
        .map((k) => [k, canonical(value[k])]),
    );
  }
  return value;
}

/** Scene params as recorded: plain JSON, keys sorted. */
export function normaliseParams(params = {}) {
  return canonical(JSON.parse(JSON.stringify(params)));
}

/**
 * The record of a reference. made: { browser, renderer } (madeBy's); scene:
 * { page, params, note? }; image: the decoded reference.
 */
export function makeRecord(made, scene, image) {
  checkMade(made);
  const record = {
    browser: made.browser,
    renderer: made.renderer,
    page: scene?.page ?? null,
    params: normaliseParams(scene?.params ?? {}),
    size: `${image.width}x${image.height}`,
    pixels: pixelHash(image),
  };
  if (scene?.note) record.note = scene.note;
  return record;
}

export function checkMade(made) {
  if (!made || typeof made.browser !== 'string' || typeof made.renderer !== 'string') {
    throw new Error(
      'harness record: expectMatchesReference needs { made: { browser, renderer } }, ' +
        'what renders this run (tests/harness/made-by.js madeBy(lab, page)); it picks the comparison rule',
    );
  }
}

/** The record at `file`, or null when there is none. */
export function readRecord(file) {
  if (!fs.existsSync(file)) return null;
  try {
    return JSON.parse(fs.readFileSync(file, 'utf8'));
  } catch (err) {
    throw new Error(`harness record: ${file} is not valid JSON (${err.message}); rebaseline with npm run references`, {
      cause: err,
    });
  }
}

/** Writes the record unless the file already holds exactly it; returns whether it wrote. */
export function writeRecord(file, record) {
  const text = `${JSON.stringify(canonical(record), null, 2)}\n`;
  if (fs.existsSync(file) && fs.readFileSync(file, 'utf8') === text) return false;
  fs.writeFileSync(file, text);
  return true;
}

/** Why `record` no longer describes `image` shown for `scene`, or '' when it does. */
export function staleness(record, scene, image) {
  if (record.pixels !== pixelHash(image)) return 'the PNG was changed without its record (its pixel hash differs)';
  if (scene) {
    const want = JSON.stringify(normaliseParams(scene.params ?? {}));
    const had = JSON.stringify(normaliseParams(record.params ?? {}));
    if (scene.page && record.page !== scene.page) return `the record is of page ${record.page}, the scene is on ${scene.page}`;
    if (want !== had) return `the scene's params changed since the reference was made: recorded ${had}, now ${want}`;
  }
  return '';
}

/** The same browser and renderer made the reference: SwiftShader is deterministic, so compare exactly. */
export function sameMaker(record, made) {
  return record.browser === made.browser && record.renderer === made.renderer;
}

export function describeMaker({ browser, renderer }) {
  return `${browser} on ${renderer}`;
}
