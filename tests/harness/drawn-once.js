// Work several test files would draw the same (the kit's reference set: the public scenes from the
// solution pages and the known mistakes' signatures), drawn once and kept in the system's
// temporary folder under a key of everything the drawing depends on: every file of the
// repository outside tests/ but its Markdown (the pages, the layer, data/, the grader, the catalogue, the lockfile
// that pins three.js and puppeteer), the Chromium that draws (its files' sizes and times) and Node.
// Any change to one of them is another key, so a kept drawing is never stale; what a test checks
// of it is still checked, on the same bytes a fresh drawing gives (SwiftShader draws the same
// bytes on every launch of one browser version, which the grade-cut test's resumed run relies on too).
import crypto from 'node:crypto';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { setTimeout as sleep } from 'node:timers/promises';
import { findChromium } from '../../infra/chromium.js';
import { renderSelfCheckFiles } from '../../course/kit/self-check.js';
import { openDrawings } from '../../course/grade/drawings.js';
import { alive } from './alive.js';

export const KEPT_DIR = path.join(os.tmpdir(), 'shader-lab-drawn-once');
// Folders that hold no input of a drawing: the tests themselves, outputs, dependencies (pinned by the lockfile).
const SKIPPED = new Set(['.git', 'node_modules', 'tests', 'dist', 'grading', 'outside', '.cache']);
// Nor does prose: a README or RESULTS edited draws nothing else.
const PROSE = /\.md$/;
const WAIT_MS = 15 * 60_000; // another process drawing the same key: a guard, not a tolerance
const KEEP = 6; // drawings kept (those used last): one per state of the tree tested lately

// Removes all but the KEEP drawings used last (a key of a tree that has changed since is never asked for again).
function prune() {
  const kept = fs
    .readdirSync(KEPT_DIR, { withFileTypes: true })
    .filter((e) => e.isDirectory() && /^[0-9a-f]{32}$/.test(e.name))
    .map((e) => ({ dir: path.join(KEPT_DIR, e.name), at: fs.statSync(path.join(KEPT_DIR, e.name)).mtimeMs }))
    .sort((a, b) => b.at - a.at);
  for (const { dir } of kept.slice(KEEP)) fs.rmSync(dir, { recursive: true, force: true });
}

function hashTree(hash, root, rel = '') {
  const entries = fs.readdirSync(path.join(root, rel), { withFileTypes: true }).sort((a, b) => (a.name < b.name ? -1 : 1));
  for (const e of entries) {
    const name = path.posix.join(rel, e.name);
    if (!rel && SKIPPED.has(e.name)) continue;
    if (e.isDirectory()) hashTree(hash, root, name);
    else if (e.isFile() && !PROSE.test(e.name))
      hash
        .update(`${name}\0`)
        .update(fs.readFileSync(path.join(root, name)))
        .update('\0');
  }
}

// The browser's identity: the launcher found (a script naming the real binary, on Debian) and the
// files of the folder the binary lives in (binary, SwiftShader, resources), by size and time.
function hashBrowser(hash) {
  const found = findChromium();
  if (!found) return hash.update('no chromium');
  const real = fs.realpathSync(found);
  hash.update(`${real}\0`);
  const dirs = new Set([path.dirname(real)]);
  if (fs.statSync(real).size < 65536) {
    const script = fs.readFileSync(real, 'utf8');
    hash.update(script);
    for (const m of script.matchAll(/(\/[\w./-]+)\/[\w.-]+/g)) if (/chrom/i.test(m[1])) dirs.add(m[1]);
  }
  for (const dir of [...dirs].filter((d) => fs.existsSync(d)).sort()) {
    for (const name of fs.readdirSync(dir).sort()) {
      const s = fs.statSync(path.join(dir, name));
      hash.update(`${dir}/${name} ${s.size} ${s.mtimeMs}\0`);
    }
  }
  return hash;
}

/** The key of a drawing named `what` with `options` (JSON), made from `root`'s files and the browser. */
export function drawingKey(root, what, options) {
  const hash = crypto.createHash('sha256').update(`${what}\0${JSON.stringify(options)}\0${process.version}\0`);
  hashTree(hash, root);
  hashBrowser(hash);
  return hash.digest('hex').slice(0, 32);
}

/**
 * drawnOnce({ key, dir, draw }): `dir` filled with what `draw(folder, beside)` writes into an empty
 * folder, drawn at most once per key: a kept drawing is copied, else it is drawn, kept (written
 * whole, then renamed) and copied. While another process draws the same key, waits for it.
 * `beside(name)` is a folder kept with the drawing but never copied (keptBeside(key, name) once
 * drawn). Resolves to draw()'s value, kept beside the drawing as JSON.
 */
export async function drawnOnce({ key, dir, draw }) {
  const kept = path.join(KEPT_DIR, key);
  const lock = `${kept}.lock`;
  fs.mkdirSync(KEPT_DIR, { recursive: true });
  const deadline = Date.now() + WAIT_MS;
  while (!fs.existsSync(kept)) {
    let fd;
    try {
      fd = fs.openSync(lock, 'wx');
    } catch {
      const owner = Number(fs.readFileSync(lock, 'utf8') || 0);
      if (owner && !alive(owner)) fs.rmSync(lock, { force: true });
      else if (Date.now() > deadline) throw new Error(`drawn-once: ${lock} held by process ${owner} for too long; remove it`);
      else await sleep(1000);
      continue;
    }
    try {
      fs.writeSync(fd, String(process.pid));
      fs.closeSync(fd);
      const partial = `${kept}.${process.pid}.partial`;
      fs.rmSync(partial, { recursive: true, force: true });
      fs.mkdirSync(path.join(partial, 'files'), { recursive: true });
      const value = await draw(path.join(partial, 'files'), (name) => path.join(partial, 'beside', name));
      fs.writeFileSync(path.join(partial, 'value.json'), JSON.stringify(value ?? null));
      fs.renameSync(partial, kept);
      prune();
    } finally {
      fs.rmSync(lock, { force: true });
    }
  }
  const now = new Date();
  fs.utimesSync(kept, now, now); // used now: pruned last
  fs.cpSync(path.join(kept, 'files'), dir, { recursive: true });
  return JSON.parse(fs.readFileSync(path.join(kept, 'value.json'), 'utf8'));
}

/** The folder `name` kept beside the drawing of `key` (drawnOnce's `beside`), once drawn. */
export const keptBeside = (key, name) => path.join(KEPT_DIR, key, 'beside', name);

/**
 * renderSelfCheckFiles' drawing (the kit's self-check images and signatures) of `sceneFiles` from
 * `root`, into `dir`, drawn once for all the test files that build a kit with it. Resolves to the
 * scene count, as renderSelfCheckFiles does.
 */
export async function keptReferenceSet(options) {
  return (await keptSelfCheck(options)).scenes;
}

/**
 * keptReferenceSet's drawing, and beside it the catalogue's renders the signatures were made from:
 * { scenes (the count), drawings } with drawings.find(id, sceneNames) -> [png] | null (openDrawings()).
 */
export async function keptSelfCheck({ root, sceneFiles, dir, jobs }) {
  const scenes = sceneFiles.map((f) => fs.readFileSync(f, 'utf8'));
  const key = drawingKey(root, 'renderSelfCheckFiles with its catalogue', { scenes, jobs });
  const store = (folder) => openDrawings({ dir: folder, identity: () => key });
  const count = await drawnOnce({
    key,
    dir,
    draw: (folder, beside) => renderSelfCheckFiles({ root, sceneFiles, dir: folder, jobs, drawings: store(beside('catalogue')) }),
  });
  return { scenes: count, drawings: store(keptBeside(key, 'catalogue')) };
}
