// Reference-image comparison for the rendering tests. Two rules, chosen by the reference's record
// (readRecord: <name>.json beside <name>.png):
// - exact, when this run has the browser version and WebGL renderer that made the reference:
//   SwiftShader renders the same bytes on every launch, so any differing pixel is a change. A
//   tolerance here would hide a stale reference: a wrong rim on fewer pixels than the allowance
//   passes it unseen (it happened: bench RESULTS, "Why screenshots compare exactly").
// - the grading metric (compareImages, default limits), on any other
//   browser or renderer, whose rasteriser may move anti-aliased edges by a pixel.
// Synchronous on purpose: a forgotten `await` on an async assertion would let a failing test pass.
import fs from 'node:fs';
import path from 'node:path';
import { AssertionError } from 'node:assert';
import { fileURLToPath } from 'node:url';
import { decodePng, encodePng } from '../../infra/png.js';
import { compareImages, diffImage } from '../../lesson/metric.js';
import { makeRecord, readRecord, writeRecord, staleness, sameMaker, describeMaker, checkMade } from './record.js';

const REPO_ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const warned = new Set();
const REBASELINE = 'rebaseline with: npm run references (or UPDATE=1 npm test), then look at the new images';

/** Folders used for references and failure output; env REFERENCES_DIR / OUTPUT_DIR override the defaults. */
export function harnessDirs(env = process.env) {
  return {
    referencesDir: path.resolve(env.REFERENCES_DIR || path.join(REPO_ROOT, 'tests/references')),
    outputDir: path.resolve(env.OUTPUT_DIR || path.join(REPO_ROOT, 'tests/output')),
  };
}

// PNG encode and decode live in infra/ (the grader and the accuracy tools use them too).
export { decodePng, encodePng };

/** Per pixel, the largest RGB channel difference (0..255), with no neighbourhood: { diffs, differing, maxDiff }. */
export function exactDiffs(a, b) {
  const diffs = new Uint8Array(a.width * a.height);
  let differing = 0;
  let maxDiff = 0;
  for (let p = 0; p < diffs.length; p++) {
    const i = p * 4;
    const d = Math.max(
      Math.abs(a.data[i] - b.data[i]),
      Math.abs(a.data[i + 1] - b.data[i + 1]),
      Math.abs(a.data[i + 2] - b.data[i + 2]),
      Math.abs(a.data[i + 3] - b.data[i + 3]),
    );
    diffs[p] = d;
    if (d) differing++;
    if (d > maxDiff) maxDiff = d;
  }
  return { diffs, differing, maxDiff };
}

// Paths in messages are relative to the cwd (the repo root under npm test) so they can be pasted.
function show(file) {
  const rel = path.relative(process.cwd(), file);
  return rel && !rel.startsWith('..') && !path.isAbsolute(rel) ? rel : file;
}

function checkName(name) {
  if (typeof name !== 'string' || !/^[\w.-]+(\/[\w.-]+)*$/.test(name) || name.split('/').includes('..')) {
    throw new Error(
      `harness compare: reference name ${JSON.stringify(name)} must be like "phong" or "phong/shiny" (letters, digits, . _ -)`,
    );
  }
}

function writeFile(file, buf) {
  fs.mkdirSync(path.dirname(file), { recursive: true });
  fs.writeFileSync(file, buf);
}

function failWith(message) {
  throw new AssertionError({ message, operator: 'expectMatchesReference' });
}

/**
 * Compares a PNG with tests/references/<name>.png under the rule its record picks (see the top of
 * this file). options.made: { browser, renderer } of this run (the harness's madeBy);
 * options.scene: { page, params, note? }, checked against the record and written into it.
 * With UPDATE=1 (or { update: true }) it writes the reference and its record instead; with UPDATE
 * set to anything else non-empty, only a missing reference is written. On a mismatch it writes
 * tests/output/<name>.actual.png and .diff.png and throws, naming the rule that applied.
 * @returns {{ rule: 'exact' | 'metric' | 'update', diffPixels: number, width: number, height: number, updated: boolean }}
 */
export function expectMatchesReference(pngBuffer, name, options = {}) {
  checkName(name);
  const dirs = harnessDirs();
  const {
    made,
    scene = null,
    referencesDir = dirs.referencesDir,
    outputDir = dirs.outputDir,
    update = process.env.UPDATE === '1',
  } = options;
  checkMade(made);
  // Any other non-empty UPDATE (e.g. UPDATE=missing) only creates references that do not exist yet.
  const envUpdate = process.env.UPDATE;
  const createMissing = options.createMissing ?? ('update' in options ? update : Boolean(update || (envUpdate && envUpdate !== '0')));
  const refFile = path.join(referencesDir, `${name}.png`);
  const recordFile = path.join(referencesDir, `${name}.json`);
  const actualFile = path.join(outputDir, `${name}.actual.png`);
  const diffFile = path.join(outputDir, `${name}.diff.png`);
  const actual = decodePng(pngBuffer);
  const { width, height } = actual;
  const reference = fs.existsSync(refFile) ? decodePng(fs.readFileSync(refFile)) : null;
  const sameSize = reference && reference.width === width && reference.height === height;

  // Stale failure output from an earlier run would mislead whoever looks in tests/output.
  fs.rmSync(actualFile, { force: true });
  fs.rmSync(diffFile, { force: true });

  if (update || (!reference && createMissing)) {
    // Keep identical pixels untouched so rebaselining does not churn files in git; the record is
    // rewritten when what made it or the scene changed.
    const unchanged = sameSize && exactDiffs(actual, reference).differing === 0;
    if (!unchanged) writeFile(refFile, encodePng(actual));
    const recorded = writeRecord(recordFile, makeRecord(made, scene, actual));
    if (envUpdate)
      console.log(`${unchanged ? 'reference unchanged' : 'updated reference'} ${show(refFile)}${recorded ? ' (record written)' : ''}`);
    return { rule: 'update', diffPixels: 0, width, height, updated: !unchanged || recorded };
  }
  if (!reference) failWith(`reference ${show(refFile)} missing: run npm run references (or UPDATE=1 npm test) to create it`);
  const record = readRecord(recordFile);
  if (!record) failWith(`reference ${show(refFile)} has no record ${show(recordFile)} of the browser that made it\n${REBASELINE}`);
  const stale = staleness(record, scene, reference);
  if (stale) failWith(`reference ${show(refFile)} is stale: ${stale}\n${REBASELINE}`);
  if (!sameSize) {
    writeFile(actualFile, pngBuffer);
    failWith(
      `image size mismatch for "${name}": actual ${width}x${height}, reference ${reference.width}x${reference.height} ` +
        `(${show(refFile)}); actual image: ${show(actualFile)}\n${REBASELINE}`,
    );
  }
  const files = `\n  reference: ${show(refFile)}\n  actual:    ${show(actualFile)}\n  diff:      ${show(diffFile)}\n${REBASELINE}`;
  const failed = (diffs, threshold, message) => {
    writeFile(actualFile, pngBuffer);
    writeFile(diffFile, encodePng(diffImage(reference, diffs, threshold)));
    failWith(message + files);
  };
  if (sameMaker(record, made)) {
    const { diffs, differing, maxDiff } = exactDiffs(actual, reference);
    if (differing) {
      const pct = ((100 * differing) / (width * height)).toFixed(3);
      failed(
        diffs,
        0,
        `"${name}" differs from its reference under the exact rule (made by ${describeMaker(record)}, as this run is; ` +
          `SwiftShader is deterministic, so every pixel must match): ${differing} pixels (${pct}%) differ, by up to ${maxDiff}/255`,
      );
    }
    return { rule: 'exact', diffPixels: 0, width, height, updated: false };
  }
  // Said once per maker pair: the metric cannot see a change on fewer pixels than its off share,
  // so a run on a new browser should rebaseline to compare exactly again.
  const pair = `${describeMaker(record)} -> ${describeMaker(made)}`;
  if (!warned.has(pair)) {
    warned.add(pair);
    console.log(
      `harness compare: references made by ${describeMaker(record)}, this run ${describeMaker(made)}: ` +
        `compared with the grading metric, which passes changes under 0.1% of the pixels; to compare exactly again, ${REBASELINE}`,
    );
  }
  const graded = compareImages(reference, actual);
  if (!graded.pass) {
    failed(
      graded.diffs,
      undefined,
      `"${name}" differs from its reference under the grading-metric rule (default limits; ` +
        `reference made by ${describeMaker(record)}, this run ${describeMaker(made)}): ${graded.reason}`,
    );
  }
  return { rule: 'metric', diffPixels: Math.round(graded.offShare * width * height), width, height, updated: false };
}
