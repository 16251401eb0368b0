// Builds the student starter kit (README "Starter kit"): dist/practica03-kit/ and
// dist/practica03-kit.zip. Everything is computed and checked in memory first and written to a
// temporary folder that is renamed into place at the end, so a bad marker or a failed render
// never leaves a half-written kit behind.
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { zipSync } from 'fflate';
import { PAGES, LESSONS } from '../../lesson/pages.js';
import { blankShaders } from '../../lesson/shader-tags.js';
import { readKitPages } from './pages.js';
import { importClosure, importMapOf, inlineModules, browserResolver, nodeResolver } from './closure.js';
import { studentReadme } from './student-readme.js';
import { refuseLeaks } from './leaks.js';

export const REPO_ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
export const KIT_NAME = 'practica03-kit';
const HANDIN_PAGE = 'handin/index.html';
// The student's tree: the lesson pages (blanked) and these folders, copied whole. Nothing in them
// imports outside them (the dependency-cruiser rules).
export const SHIPPED_FOLDERS = ['lesson', 'js', 'data', 'handin'];

function walk(root, rel) {
  const dir = path.join(root, rel);
  return fs.readdirSync(dir, { withFileTypes: true }).flatMap((e) => {
    const child = path.posix.join(rel, e.name);
    if (e.isDirectory()) return walk(root, child);
    return e.isFile() ? [child] : [];
  });
}

/** Relative paths (posix) of the node_modules files the kit's pages reach. */
export function reachedFiles(root, kitPages) {
  const rel = (f) => path.relative(root, f).split(path.sep).join('/');
  const pageMap = importMapOf(kitPages['phong.html']);
  const lab = importClosure(
    [
      ...walk(root, 'js')
        .filter((f) => f.endsWith('.js'))
        .map((f) => ({ file: path.join(root, f) })),
      ...PAGES.flatMap((p) => inlineModules(kitPages[p]).map((source) => ({ file: path.join(root, p), source }))),
    ],
    browserResolver(pageMap, root),
  );
  const handinHtml = fs.readFileSync(path.join(root, HANDIN_PAGE), 'utf8');
  const handinDir = path.join(root, path.dirname(HANDIN_PAGE));
  const handin = importClosure(
    inlineModules(handinHtml).map((source) => ({ file: path.join(root, HANDIN_PAGE), source })),
    browserResolver(importMapOf(handinHtml), handinDir),
  );
  // The hand-in CLI runs under Node, which finds fflate through its package manifest.
  const cli = importClosure([{ file: path.join(root, 'handin/cli.js') }], nodeResolver(root));
  const files = new Set([...lab, ...handin, ...cli].map(rel));
  // Each package's licence and manifest travel with its files (MIT and ISC ask for the
  // notice, which a package without a LICENSE file gives only in its manifest; Node needs
  // the manifest to resolve the CLI's import of fflate). A scoped package is two folders deep.
  const packageOf = (f) =>
    f
      .split('/')
      .slice(1, f.split('/')[1].startsWith('@') ? 3 : 2)
      .join('/');
  for (const pkg of new Set([...files].filter((f) => f.startsWith('node_modules/')).map(packageOf))) {
    for (const name of fs.readdirSync(path.join(root, 'node_modules', pkg))) {
      if (name === 'package.json' || /^licen[cs]e/i.test(name)) files.add(`node_modules/${pkg}/${name}`);
    }
  }
  return [...files].filter((f) => f.startsWith('node_modules/')).sort();
}

/** The kit manifest: per lesson page, the kit's text with the shaders blanked. */
export function kitManifest(kitPages) {
  return {
    kit: KIT_NAME,
    note: 'Written by npm run kit. The hand-in page compares each page outside its shaders with this.',
    pages: Object.fromEntries(LESSONS.map((p) => [p, { blanked: blankShaders(kitPages[p]) }])),
  };
}

/**
 * Every file of the kit: Map(relative path -> Buffer | string), without the reference images.
 * Throws if a page has bad markers or a shipped file would hold an answer (refuseLeaks).
 */
export function kitFiles(root = REPO_ROOT) {
  const { kit } = readKitPages(root);
  const files = new Map();
  for (const page of PAGES) files.set(page, kit[page]);
  for (const folder of SHIPPED_FOLDERS) for (const f of walk(root, folder)) files.set(f, fs.readFileSync(path.join(root, f)));
  for (const f of reachedFiles(root, kit)) files.set(f, fs.readFileSync(path.join(root, f)));
  files.set('handin/kit-manifest.json', `${JSON.stringify(kitManifest(kit), null, 2)}\n`);
  files.set('README.md', studentReadme({ lessons: LESSONS }));
  files.set(
    'package.json',
    `${JSON.stringify({ name: KIT_NAME, private: true, type: 'module', scripts: { handin: 'node handin/cli.js' } }, null, 2)}\n`,
  );
  refuseLeaks(files);
  return files;
}

/**
 * Builds the kit into `out` (default dist/): `out`/practica03-kit/ and practica03-kit.zip.
 * `renderReferences(dir)` (optional, async) writes the self-check images (and the known mistakes'
 * signatures) into `dir` before the kit is moved into place; what it wrote goes through the same
 * leak check as the rest of the kit. Returns { dir, zip, files: count }.
 */
export async function buildKit({ root = REPO_ROOT, out = path.join(root, 'dist'), renderReferences = null } = {}) {
  const files = kitFiles(root);
  fs.mkdirSync(out, { recursive: true });
  const tmp = fs.mkdtempSync(path.join(out, `.${KIT_NAME}-`));
  const dir = path.join(out, KIT_NAME);
  const zip = path.join(out, `${KIT_NAME}.zip`);
  try {
    for (const [name, content] of files) {
      fs.mkdirSync(path.dirname(path.join(tmp, name)), { recursive: true });
      fs.writeFileSync(path.join(tmp, name), content);
    }
    if (renderReferences) {
      await renderReferences(path.join(tmp, 'handin/references'));
      refuseLeaks(new Map(walk(tmp, 'handin/references').map((f) => [f, fs.readFileSync(path.join(tmp, f))])));
    }
    const entries = {};
    for (const name of walk(tmp, '.')
      .map((f) => path.posix.normalize(f))
      .sort()) {
      entries[`${KIT_NAME}/${name}`] = new Uint8Array(fs.readFileSync(path.join(tmp, name)));
    }
    const zipTmp = path.join(tmp, '..', `.${KIT_NAME}.zip.tmp`);
    fs.writeFileSync(zipTmp, zipSync(entries, { level: 6 }));
    fs.rmSync(dir, { recursive: true, force: true });
    fs.renameSync(tmp, dir);
    fs.renameSync(zipTmp, zip);
    return { dir, zip, files: Object.keys(entries).length };
  } finally {
    fs.rmSync(tmp, { recursive: true, force: true });
    fs.rmSync(path.join(out, `.${KIT_NAME}.zip.tmp`), { force: true });
  }
}
