// Reading hand-in zips safely (course/grade/archive.js) and turning them into hand-ins
// (course/grade/handins.js), on zips this test builds, hostile ones included. No browser.
import { test, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { zipSync, strToU8 } from 'fflate';
import { listZip, readEntry, unsafeName, looksLikeZip, crc32, ArchiveError, LIMITS } from '../../course/grade/archive.js';
import { openHandin, listHandins, shiftLines } from '../../course/grade/handins.js';
import { readKitPages } from '../../course/kit/pages.js';
import { formatReadme } from '../../course/handin/readme.js';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'shader-lab-archive-'));
after(() => fs.rmSync(tmp, { recursive: true, force: true }));
const { solution, kit } = readKitPages(ROOT);
const README = formatReadme({ group: 7, authors: [{ name: 'Ana', hours: '3' }], decisions: 'd', sources: 's' });

const zip = (files, opts) => zipSync(Object.fromEntries(Object.entries(files).map(([k, v]) => [k, typeof v === 'string' ? strToU8(v) : v])), opts);

/** Central directory record of entry `index`: its offset in the zip. */
function centralRecord(bytes, index) {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  let at = view.getUint32(bytes.length - 22 + 16, true);
  for (let i = 0; i < index; i++) at += 46 + view.getUint16(at + 28, true) + view.getUint16(at + 30, true) + view.getUint16(at + 32, true);
  return { view, at };
}

const UNSAFE_NAMES = [
  ['../evil.html', /\.\./],
  ['a/../../evil.html', /\.\./],
  ['..\\evil.html', /\.\./],
  ['/etc/passwd', /absolute/],
  ['\\windows\\x', /absolute/],
  ['C:/x.html', /drive letter/],
  ['ok/phong.html', null],
  ['..phong.html', null],
];
for (const [name, why] of UNSAFE_NAMES) {
  test(`unsafeName(${JSON.stringify(name)})`, () => {
    const result = unsafeName(name);
    if (why === null) assert.equal(result, null);
    else assert.match(result, why);
  });
}

test('listZip and readEntry read what fflate wrote, CRC checked', () => {
  const bytes = zip({ 'a/phong.html': 'hello', 'b/': new Uint8Array(0), 'c.txt': 'x'.repeat(1000) });
  assert.ok(looksLikeZip(bytes));
  const { entries } = listZip(bytes);
  assert.deepEqual(entries.map((e) => e.name), ['a/phong.html', 'c.txt'], 'directories are not files');
  assert.equal(new TextDecoder().decode(readEntry(bytes, entries[0])), 'hello');
  assert.equal(crc32(strToU8('hello')), 0x3610a686);
});

const HOSTILE = [
  { name: 'a zip-slip entry', bytes: () => zip({ '../../evil.html': 'x', 'phong.html': 'p' }), expect: /unsafe entry name "\.\.\/\.\.\/evil\.html".*zip-slip/ },
  { name: 'an absolute path', bytes: () => zip({ '/tmp/evil.html': 'x' }), expect: /absolute path/ },
  { name: 'a zip bomb (declared size over the cap)', bytes: () => zip({ 'phong.html': new Uint8Array(LIMITS.maxEntryBytes + 1) }, { level: 9 }), expect: /unpacks to \d+ bytes.*zip bomb/ },
  { name: 'too many entries', bytes: () => zip(Object.fromEntries(Array.from({ length: LIMITS.maxEntries + 1 }, (_, i) => [`f${i}`, 'x']))), expect: /entries, more than/ },
  { name: 'not a zip at all', bytes: () => strToU8('<html>not a zip</html>'), expect: /not a zip file/ },
];
for (const { name, bytes, expect } of HOSTILE) {
  test(`listZip refuses ${name}`, () => {
    assert.throws(() => listZip(bytes()), (err) => err instanceof ArchiveError && expect.test(err.message));
  });
}

test('many entries whose sizes add up over the total cap are refused', () => {
  const limits = { ...LIMITS, maxEntryBytes: 1000, maxTotalBytes: 2500 };
  const bytes = zip({ a: new Uint8Array(1000), b: new Uint8Array(1000), c: new Uint8Array(1000) });
  assert.throws(() => listZip(bytes, limits), /more than the 2500 bytes allowed in total/);
});

test('an entry that lies about its size is truncated, then refused by its CRC', () => {
  const bytes = zip({ 'phong.html': new Uint8Array(100_000) }, { level: 9 });
  const { view, at } = centralRecord(bytes, 0);
  view.setUint32(at + 24, 1000, true); // declare 1000 bytes instead of 100000
  const [entry] = listZip(bytes).entries;
  assert.equal(entry.size, 1000);
  assert.throws(() => readEntry(bytes, entry), /fails its CRC check or lies about its size/);
});

test('symlinks and other non-regular entries are skipped, never read', () => {
  const bytes = zipSync({ link: [strToU8('/etc/passwd'), { os: 3, attrs: (0o120777 << 16) >>> 0 }], 'phong.html': strToU8('p') });
  const { entries, skipped } = listZip(bytes);
  assert.deepEqual(entries.map((e) => e.name), ['phong.html']);
  assert.deepEqual(skipped, [{ name: 'link', why: 'not a regular file (symlink or device)' }]);
});

function write(name, bytes) {
  const file = path.join(tmp, name);
  fs.mkdirSync(path.dirname(file), { recursive: true });
  fs.writeFileSync(file, bytes);
  return file;
}

const lessons = (pages = solution) => ({ 'phong.html': pages['phong.html'], 'envMapping.html': pages['envMapping.html'], 'normalMapping.html': pages['normalMapping.html'] });

const HANDINS = [
  { name: 'the solution', file: 'VID_practica03_Grupo07.zip', bytes: () => zip({ ...lessons(), 'README.md': README }), rejected: '', group: 7, pages: 3 },
  { name: 'pages in a folder, readme as LEEME.txt', file: 'VID_practica03_Grupo07.zip', bytes: () => zip({ 'p3/phong.html': solution['phong.html'], 'p3/LEEME.txt': README }), rejected: '', pages: 1, problem: /envMapping\.html missing/ },
  { name: 'a wrong file name (group from the readme)', file: 'practica3-grupo7.zip', bytes: () => zip({ ...lessons(), 'README.md': README }), rejected: '', group: 7, warning: /is not VID_practica03_GrupoNN\.zip/ },
  { name: 'an empty zip', file: 'VID_practica03_Grupo01.zip', bytes: () => zip({}), rejected: /empty zip/ },
  { name: 'a zip with no pages', file: 'VID_practica03_Grupo01.zip', bytes: () => zip({ 'notes.txt': 'hi', 'README.md': README }), rejected: /no lesson pages/ },
  { name: 'a file that is not a zip', file: 'VID_practica03_Grupo01.zip', bytes: () => strToU8('PDF-1.4 not a zip'), rejected: /not a zip file/ },
  { name: 'two candidates for one page', file: 'VID_practica03_Grupo02.zip', bytes: () => zip({ ...lessons(), 'old/phong.html': kit['phong.html'] }), rejected: '', problem: /phong\.html: 2 candidate pages/ },
  { name: 'a page without shader tags', file: 'VID_practica03_Grupo03.zip', bytes: () => zip({ ...lessons(), 'phong.html': '<html><body>hola</body></html>' }), rejected: '', problem: /phong\.html: no shader script tags/ },
  { name: 'JavaScript edits outside the shaders', file: 'VID_practica03_Grupo04.zip', bytes: () => zip({ ...lessons(), 'phong.html': solution['phong.html'].replace("import { startLab } from './js/index.js';", "import { startLab } from './js/index.js';\nwindow.cheat = 1;") }), rejected: '', warning: /phong\.html: changes outside the shaders ignored/ },
  { name: 'macOS resource forks', file: 'VID_practica03_Grupo05.zip', bytes: () => zip({ ...lessons(), '__MACOSX/._phong.html': 'junk', '._envMapping.html': 'junk' }), rejected: '', pages: 3 },
];
for (const { name, file, bytes, rejected, group, pages, problem, warning } of HANDINS) {
  test(`openHandin: ${name}`, () => {
    const handin = openHandin(write(`${name.replace(/\W+/g, '-')}/${file}`, bytes()), kit);
    if (rejected) assert.match(handin.rejected, rejected);
    else assert.equal(handin.rejected, '', handin.rejected);
    if (group !== undefined) assert.equal(handin.group, group);
    if (pages !== undefined) assert.equal(Object.values(handin.pages).filter((p) => p.composed).length, pages);
    if (problem) assert.ok(Object.values(handin.pages).some((p) => problem.test(p.problem ?? '')), JSON.stringify(handin.pages, (k, v) => (k === 'composed' || k === 'changes' ? undefined : v)));
    if (warning) assert.ok(handin.warnings.some((w) => warning.test(w)), handin.warnings.join('\n'));
  });
}

test('openHandin composes ONLY the shader text into the kit page', () => {
  const edited = solution['phong.html'].replace("import { startLab } from './js/index.js';", "import { startLab } from './js/index.js';\nwindow.cheat = 1;");
  const handin = openHandin(write('compose/VID_practica03_Grupo09.zip', zip({ 'phong.html': edited, 'README.md': README })), kit);
  const { composed } = handin.pages['phong.html'];
  assert.doesNotMatch(composed, /window\.cheat/);
  assert.equal(composed, solution['phong.html'], 'the solution composed into the kit page is the solution page');
});

test('listHandins walks folders (Moodle nests them) and skips dotfiles', () => {
  const dir = path.join(tmp, 'walk');
  write('walk/a/VID_practica03_Grupo01.zip', 'x');
  write('walk/b/c/VID_practica03_Grupo02.zip', 'x');
  write('walk/.DS_Store', 'x');
  assert.deepEqual(listHandins([dir]).map((f) => path.relative(dir, f)), ['a/VID_practica03_Grupo01.zip', 'b/c/VID_practica03_Grupo02.zip']);
  assert.throws(() => listHandins([path.join(tmp, 'nope')]), /does not exist/);
});

test('shiftLines moves HTML line numbers of an error report', () => {
  assert.equal(shiftLines('line 57: bad\n> 57 | x\n  58 | y', 2), 'line 59: bad\n> 59 | x\n  60 | y');
});
