// Reading hand-in zips safely (listZip, readEntry) and turning them into hand-ins
// (openHandin): zips written at test time by every writer students and course platforms use
// (the WRITERS fixture), checked against what unzip(1) extracts, and hostile ones, in Node
// alone (the grader's browser tests grade the writestr and write zips).
import { test, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { zipSync, strToU8 } from 'fflate';
import { listZip, readEntry, looksLikeZip, crc32, ArchiveError, LIMITS } from '../../course/grade/archive.js';
import { unsafeName, entryKind, entryName, isFinderMetadata } from '../../course/grade/zip-entry.js';
import { openHandin, studentSources } from '../../course/grade/handins.js';
import { listHandins } from '../../course/grade/handin-files.js';
import { lineMap } from '../../course/grade/render-jobs.js';
import { readKitPages } from '../../course/kit/pages.js';
import { formatReadme } from '../../lesson/readme.js';
import { WRITERS, pythonZip, bulkDownload, zipWithSymlink, zipEncrypted, unzipFiles } from '../fixtures/zip-writers.js';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'shader-lab-archive-'));
after(() => fs.rmSync(tmp, { recursive: true, force: true }));
const { solution, kit } = readKitPages(ROOT);
const README = formatReadme({ group: 7, authors: [{ name: 'Ana', hours: '3' }], decisions: 'd', sources: 's' });
const PAGES = ['phong.html', 'envMapping.html', 'normalMapping.html'];

const zip = (files, opts) =>
  zipSync(Object.fromEntries(Object.entries(files).map(([k, v]) => [k, typeof v === 'string' ? strToU8(v) : v])), opts);

/** Every file listZip gives, read: { name: bytes }. */
async function readAll(bytes) {
  const { entries } = await listZip(bytes);
  return Object.fromEntries(await Promise.all(entries.map(async (e) => [e.name, await readEntry(e)])));
}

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

// [host (version made by >> 8), external attributes, name, kind or skip reason], after unzip's
// mapattr() (unix/unix.c): the mode's type bits on Unix hosts, DOS attributes elsewhere.
const UNIX = 3;
const MSDOS = 0;
const mode = (m, dos = 0) => ((m << 16) | dos) >>> 0;
const ENTRY_KINDS = [
  [UNIX, mode(0o100644), 'a.html', 'file'], // zip(1), ZipFile.write
  [UNIX, mode(0o600), 'a.html', 'file'], // ZipFile.writestr: no type bits
  [UNIX, 0, 'a.html', 'file'], // no attributes at all
  [UNIX, mode(0o040755, 0x10), 'd/', 'directory'],
  [UNIX, mode(0o040755), 'd', 'directory'],
  [UNIX, mode(0, 0x10), 'd', 'directory'],
  [UNIX, mode(0o120777), 'link', /symbolic link/],
  [UNIX, mode(0o120777), 'link/', /symbolic link/], // unzip keeps it a link even so
  [UNIX, mode(0o020644), 'tty', /character device/],
  [UNIX, mode(0o060644), 'sda', /block device/],
  [UNIX, mode(0o010644), 'pipe', /fifo/],
  [UNIX, mode(0o140755), 'sock', /socket/],
  [MSDOS, 0x20, 'a.html', 'file'], // Windows Explorer, 7-Zip
  [MSDOS, 0x21, 'a.html', 'file'], // read-only
  [MSDOS, 0, 'a.html', 'file'], // fflate, Java's ZipOutputStream
  [MSDOS, 0x10, 'd', 'directory'],
  [MSDOS, mode(0o120644, 0x20), 'link', /symbolic link/], // PKZip for Unix: owner bits agree with DOS
  [MSDOS, mode(0o120777, 0x20), 'link', 'file'], // owner rwx disagrees: unzip drops the mode
  [11, mode(0o120777, 0x20), 'link', 'file'], // NTFS: DOS attributes only
  [19, mode(0o120777), 'link', 'file'], // macOS host number: DOS attributes only
  [19, 0x10, 'd', 'directory'],
];
for (const [host, attrs, name, expected] of ENTRY_KINDS) {
  test(`entryKind: host ${host}, attributes 0x${attrs.toString(16)}, ${JSON.stringify(name)} is ${expected}`, () => {
    const kind = entryKind({ versionMadeBy: (host << 8) | 20, externalFileAttributes: attrs }, name);
    if (typeof expected === 'string') assert.deepEqual(kind, { kind: expected });
    else assert.ok(kind.kind === 'skip' && expected.test(kind.why), JSON.stringify(kind));
  });
}

const ENTRY_NAMES = [
  [MSDOS, 0, Buffer.from('p3\\phong.html'), 'p3/phong.html'], // unzip: DOS backslashes are separators
  [MSDOS, 0, Buffer.from('p3/a\\b.html'), 'p3/a\\b.html'], // ...only when there is no "/"
  [UNIX, 0, Buffer.from('p3\\phong.html'), 'p3\\phong.html'],
  [UNIX, 0, Buffer.from('María/phong.html'), 'María/phong.html'], // zip(1): raw UTF-8, no flag
  [MSDOS, 0, Buffer.from([0x4d, 0x61, 0x72, 0xa1, 0x61]), 'María'], // CP437, the OEM code page
  [MSDOS, 0x800, Buffer.from('María'), 'María'], // bit 11: UTF-8
];
for (const [host, flags, raw, expected] of ENTRY_NAMES) {
  test(`entryName: host ${host}, flags 0x${flags.toString(16)}, ${JSON.stringify(raw.toString('latin1'))} is ${JSON.stringify(expected)}`, () => {
    assert.equal(entryName({ versionMadeBy: host << 8, generalPurposeBitFlag: flags, fileNameRaw: raw, extraFields: [] }), expected);
  });
}

for (const [name, metadata] of [
  ['__MACOSX/._phong.html', true],
  ['__MACOSX/p3/phong.html', true],
  ['p3/._phong.html', true],
  ['p3/.DS_Store', true],
  ['p3/phong.html', false],
  ['MACOSX/phong.html', false],
  ['.phong.html', false],
]) {
  test(`isFinderMetadata(${JSON.stringify(name)}) is ${metadata}`, () => assert.equal(isFinderMetadata(name), metadata));
}

test('listZip and readEntry read what fflate wrote, CRC checked', async () => {
  const bytes = zip({ 'a/phong.html': 'hello', 'b/': new Uint8Array(0), 'c.txt': 'x'.repeat(1000) });
  assert.ok(looksLikeZip(bytes));
  const { entries } = await listZip(bytes);
  assert.deepEqual(
    entries.map((e) => e.name),
    ['a/phong.html', 'c.txt'],
    'directories are not files',
  );
  assert.equal(new TextDecoder().decode(await readEntry(entries[0])), 'hello');
  assert.equal(crc32(strToU8('hello')), 0x3610a686);
});

const HOSTILE = [
  {
    name: 'a zip-slip entry',
    bytes: () => zip({ '../../evil.html': 'x', 'phong.html': 'p' }),
    expect: /unsafe entry name "\.\.\/\.\.\/evil\.html".*zip-slip/,
  },
  {
    name: 'a zip-slip entry with DOS backslashes',
    bytes: () => pythonZip([{ name: '..\\..\\evil.html', bytes: strToU8('x'), system: 0, version: 20, attr: 0x20 }]),
    expect: /unsafe entry name "\.\.\/\.\.\/evil\.html".*zip-slip/,
  },
  { name: 'an absolute path', bytes: () => zip({ '/tmp/evil.html': 'x' }), expect: /absolute path/ },
  {
    name: 'a zip bomb (declared size over the cap)',
    bytes: () => zip({ 'phong.html': new Uint8Array(LIMITS.maxEntryBytes + 1) }, { level: 9 }),
    expect: /unpacks to \d+ bytes.*zip bomb/,
  },
  {
    name: 'too many entries',
    bytes: () => zip(Object.fromEntries(Array.from({ length: LIMITS.maxEntries + 1 }, (_, i) => [`f${i}`, 'x']))),
    expect: /entries, more than/,
  },
  { name: 'not a zip at all', bytes: () => strToU8('<html>not a zip</html>'), expect: /not a zip file/ },
];
for (const { name, bytes, expect } of HOSTILE) {
  test(`listZip refuses ${name}`, async () => {
    await assert.rejects(listZip(bytes()), (err) => err instanceof ArchiveError && expect.test(err.message));
  });
}

test('many entries whose sizes add up over the total cap are refused', async () => {
  const limits = { ...LIMITS, maxEntryBytes: 1000, maxTotalBytes: 2500 };
  const bytes = zip({ a: new Uint8Array(1000), b: new Uint8Array(1000), c: new Uint8Array(1000) });
  await assert.rejects(listZip(bytes, limits), /more than the 2500 bytes allowed in total/);
});

test('an entry that lies about its size is stopped at the declared size and refused', async () => {
  const bytes = zip({ 'phong.html': new Uint8Array(100_000) }, { level: 9 });
  const { view, at } = centralRecord(bytes, 0);
  view.setUint32(at + 24, 1000, true); // declare 1000 bytes instead of 100000
  const [entry] = (await listZip(bytes)).entries;
  assert.equal(entry.size, 1000);
  await assert.rejects(readEntry(entry), /fails its CRC check or lies about its size/);
});

test('an entry whose bytes do not match its CRC is refused', async () => {
  const bytes = zip({ 'phong.html': 'hello' }, { level: 0 });
  const { view, at } = centralRecord(bytes, 0);
  view.setUint32(at + 16, view.getUint32(at + 16, true) ^ 1, true);
  const [entry] = (await listZip(bytes)).entries;
  await assert.rejects(readEntry(entry), /fails its CRC check/);
});

test('encrypted entries are skipped with their reason', async () => {
  const bytes = zipEncrypted({ 'phong.html': strToU8('p') }, { 'secret.html': strToU8('x') });
  const { entries, skipped } = await listZip(bytes);
  assert.deepEqual(
    entries.map((e) => e.name),
    ['phong.html'],
  );
  assert.deepEqual(skipped, [{ name: 'secret.html', why: 'encrypted' }]);
});

test('symlinks are skipped, never read: fflate (Unix mode) and zip -y (a real link)', async () => {
  const fflate = zipSync({ link: [strToU8('/etc/passwd'), { os: 3, attrs: (0o120777 << 16) >>> 0 }], 'phong.html': strToU8('p') });
  const info = zipWithSymlink({ 'phong.html': strToU8('p') }, 'link', '/etc/passwd');
  for (const bytes of [fflate, info]) {
    const { entries, skipped } = await listZip(bytes);
    assert.deepEqual(
      entries.map((e) => e.name),
      ['phong.html'],
    );
    assert.deepEqual(skipped, [{ name: 'link', why: 'a symbolic link, not a regular file' }]);
  }
});

// The same four files, in the folder a student zips, through every writer.
const FILES = {
  ...Object.fromEntries(PAGES.map((p) => [`practica03/${p}`, strToU8(solution[p])])),
  'practica03/README.md': strToU8(README),
};
const written = new Map(WRITERS.map((w) => [w.name, w.make(FILES)]));
const handinSummary = async (name, bytes) => {
  const file = path.join(tmp, 'writers', name.replace(/\W+/g, '-'), 'VID_practica03_Grupo07.zip');
  fs.mkdirSync(path.dirname(file), { recursive: true });
  fs.writeFileSync(file, bytes);
  const h = await openHandin(file, kit);
  return {
    rejected: h.rejected,
    group: h.group,
    warnings: h.warnings,
    readme: h.readme?.text,
    pages: Object.fromEntries(Object.entries(h.pages).map(([p, v]) => [p, v.composed ?? v.problem])),
  };
};
const expectedHandin = {
  rejected: '',
  group: 7,
  warnings: [],
  readme: README,
  pages: Object.fromEntries(PAGES.map((p) => [p, solution[p]])),
};

for (const [name, bytes] of written) {
  test(`writer ${name}: the same files as written, and as unzip(1) extracts them`, async () => {
    const files = await readAll(bytes);
    assert.deepEqual(files, FILES);
    const unzipped = Object.fromEntries(Object.entries(unzipFiles(bytes)).filter(([n]) => !isFinderMetadata(n)));
    assert.deepEqual(files, unzipped);
  });
  test(`writer ${name}: the same hand-in (three pages, the readme, no warning)`, async () => {
    assert.deepEqual(await handinSummary(name, bytes), expectedHandin);
  });
}

test('the writers really differ where the reader must cope: zip64, data descriptors, hosts, metadata', async () => {
  const at = (part) => [...written].find(([n]) => n.includes(part))[1];
  const eocd = (bytes) => new DataView(bytes.buffer, bytes.byteOffset).getUint32(bytes.length - 22 + 16, true);
  assert.equal(eocd(at('-fz')), 0xffffffff, 'zip -fz writes a zip64 end record');
  const flags = (bytes) => {
    const count = new DataView(bytes.buffer, bytes.byteOffset).getUint16(bytes.length - 22 + 10, true);
    return Array.from({ length: count }, (_, i) => centralRecord(bytes, i)).reduce(
      (all, { view, at: where }) => all | view.getUint16(where + 8, true),
      0,
    );
  };
  assert.ok(flags(at('streaming')) & 8, 'zip to a pipe writes data descriptors');
  assert.ok(flags(at('Finder')) & 8, 'the Finder stand-in writes data descriptors');
  assert.equal(flags(at('-r (Info')) & 8, 0, 'zip to a file writes none');
  const { ignored } = await listZip(at('Finder'));
  assert.deepEqual(ignored.sort(), [
    '__MACOSX/practica03/._README.md',
    '__MACOSX/practica03/._envMapping.html',
    '__MACOSX/practica03/._normalMapping.html',
    '__MACOSX/practica03/._phong.html',
    'practica03/.DS_Store',
  ]);
  const raw = new TextDecoder('latin1').decode(at('Windows'));
  assert.match(raw, /practica03\\phong\.html/, 'the Windows stand-in stores backslashes');
});

test('a course platform bulk download: the inner zip reads back byte for byte', async () => {
  const inner = written.get(WRITERS[0].name);
  const folder = 'María José Pérez_12345_assignsubmission_file_';
  const outer = bulkDownload({ [folder]: { file: 'VID_practica03_Grupo07.zip', bytes: inner } });
  const files = await readAll(outer);
  assert.deepEqual(Object.keys(files), [`${folder}/VID_practica03_Grupo07.zip`], 'the folder name reads as unzip writes it');
  assert.deepEqual(files[`${folder}/VID_practica03_Grupo07.zip`], inner);
  assert.deepEqual(await readAll(files[`${folder}/VID_practica03_Grupo07.zip`]), FILES);
  assert.deepEqual(Object.keys(unzipFiles(outer)), Object.keys(files));
});

function write(name, bytes) {
  const file = path.join(tmp, name);
  fs.mkdirSync(path.dirname(file), { recursive: true });
  fs.writeFileSync(file, bytes);
  return file;
}

const lessons = (pages = solution) => Object.fromEntries(PAGES.map((p) => [p, pages[p]]));

const HANDINS = [
  {
    name: 'the solution',
    file: 'VID_practica03_Grupo07.zip',
    bytes: () => zip({ ...lessons(), 'README.md': README }),
    rejected: '',
    group: 7,
    pages: 3,
  },
  {
    name: 'pages in a folder, readme as LEEME.txt',
    file: 'VID_practica03_Grupo07.zip',
    bytes: () => zip({ 'p3/phong.html': solution['phong.html'], 'p3/LEEME.txt': README }),
    rejected: '',
    pages: 1,
    problem: /envMapping\.html missing/,
  },
  {
    name: 'a wrong file name (group from the readme)',
    file: 'practica3-grupo7.zip',
    bytes: () => zip({ ...lessons(), 'README.md': README }),
    rejected: '',
    group: 7,
    warning: /is not VID_practica03_GrupoNN\.zip/,
  },
  { name: 'an empty zip', file: 'VID_practica03_Grupo01.zip', bytes: () => zip({}), rejected: /empty zip/ },
  {
    name: 'only Finder metadata',
    file: 'VID_practica03_Grupo01.zip',
    bytes: () => zip({ '__MACOSX/._phong.html': 'junk', '.DS_Store': 'junk' }),
    rejected: /empty zip/,
  },
  {
    name: 'a zip with no pages',
    file: 'VID_practica03_Grupo01.zip',
    bytes: () => zip({ 'notes.txt': 'hi', 'README.md': README }),
    rejected: /no lesson pages/,
  },
  {
    name: 'a file that is not a zip',
    file: 'VID_practica03_Grupo01.zip',
    bytes: () => strToU8('PDF-1.4 not a zip'),
    rejected: /not a zip file/,
  },
  {
    name: 'two candidates for one page',
    file: 'VID_practica03_Grupo02.zip',
    bytes: () => zip({ ...lessons(), 'old/phong.html': kit['phong.html'] }),
    rejected: '',
    problem: /phong\.html: 2 candidate pages/,
  },
  {
    name: 'a page without shader tags',
    file: 'VID_practica03_Grupo03.zip',
    bytes: () => zip({ ...lessons(), 'phong.html': '<html><body>hola</body></html>' }),
    rejected: '',
    problem: /phong\.html: no shader script tags/,
  },
  {
    name: 'JavaScript edits outside the shaders',
    file: 'VID_practica03_Grupo04.zip',
    bytes: () =>
      zip({
        ...lessons(),
        'phong.html': solution['phong.html'].replace(
          "import { startLab } from './js/index.js';",
          "import { startLab } from './js/index.js';\nwindow.cheat = 1;",
        ),
      }),
    rejected: '',
    warning: /phong\.html: changes outside the shaders ignored/,
  },
  {
    name: 'macOS resource forks',
    file: 'VID_practica03_Grupo05.zip',
    bytes: () => zip({ ...lessons(), '__MACOSX/._phong.html': 'junk', '._envMapping.html': 'junk' }),
    rejected: '',
    pages: 3,
  },
  {
    name: 'a symlink beside the pages',
    file: 'VID_practica03_Grupo06.zip',
    bytes: () => zipWithSymlink(Object.fromEntries(PAGES.map((p) => [p, strToU8(solution[p])])), 'README.md', '/etc/passwd'),
    rejected: '',
    pages: 3,
    warning: /README\.md skipped: a symbolic link/,
  },
];
for (const { name, file, bytes, rejected, group, pages, problem, warning } of HANDINS) {
  test(`openHandin: ${name}`, async () => {
    const handin = await openHandin(write(`${name.replace(/\W+/g, '-')}/${file}`, bytes()), kit);
    if (rejected) assert.match(handin.rejected, rejected);
    else assert.equal(handin.rejected, '', handin.rejected);
    if (group !== undefined) assert.equal(handin.group, group);
    if (pages !== undefined) assert.equal(Object.values(handin.pages).filter((p) => p.composed).length, pages);
    if (problem)
      assert.ok(
        Object.values(handin.pages).some((p) => problem.test(p.problem ?? '')),
        JSON.stringify(handin.pages, (k, v) => (k === 'composed' || k === 'changes' ? undefined : v)),
      );
    if (warning)
      assert.ok(
        handin.warnings.some((w) => warning.test(w)),
        handin.warnings.join('\n'),
      );
  });
}

test('openHandin composes ONLY the shader text into the kit page', async () => {
  const edited = solution['phong.html'].replace(
    "import { startLab } from './js/index.js';",
    "import { startLab } from './js/index.js';\nwindow.cheat = 1;",
  );
  const handin = await openHandin(write('compose/VID_practica03_Grupo09.zip', zip({ 'phong.html': edited, 'README.md': README })), kit);
  const { composed } = handin.pages['phong.html'];
  assert.doesNotMatch(composed, /window\.cheat/);
  assert.equal(composed, solution['phong.html'], 'the solution composed into the kit page is the solution page');
});

test('listHandins walks folders (Moodle nests them) and skips dotfiles', () => {
  const dir = path.join(tmp, 'walk');
  write('walk/a/VID_practica03_Grupo01.zip', 'x');
  write('walk/b/c/VID_practica03_Grupo02.zip', 'x');
  write('walk/.DS_Store', 'x');
  assert.deepEqual(
    listHandins([dir]).map((f) => path.relative(dir, f)),
    ['a/VID_practica03_Grupo01.zip', 'b/c/VID_practica03_Grupo02.zip'],
  );
  assert.throws(() => listHandins([path.join(tmp, 'nope')]), /does not exist/);
});

// Errors are reported at the lines of the student's own file, wherever its shaders sit: openHandin
// gives each tag's line there (tagLines, and lineDelta from the composed page's), and lineMap puts
// the tags at those lines in the text lab.setShaders counts shaderErrors' lines in.
const SHIFTS = [
  { name: "the kit's own layout", edit: (t) => t, delta: { vertex: 0, fragment: 0 } },
  {
    name: 'three lines added above the shaders',
    edit: (t) => t.replace('<body>', '<body>\n<!-- a -->\n<!-- b -->\n<!-- c -->'),
    delta: { vertex: 3, fragment: 3 },
  },
  {
    name: 'a vertex shader two lines longer (the composed page grows with it)',
    edit: (t) => t.replace('void main() {', 'void main() {\n  // one\n  // two'),
    delta: { vertex: 0, fragment: 0 },
  },
  {
    name: 'two lines added between the shaders',
    edit: (t) => t.replace('<script type="x-shader/x-fragment"', '<!-- one -->\n<!-- two -->\n<script type="x-shader/x-fragment"'),
    delta: { vertex: 0, fragment: 2 },
  },
];
for (const { name, edit, delta } of SHIFTS) {
  test(`openHandin: shader tags at the student's lines, ${name}`, async () => {
    const text = edit(solution['phong.html']);
    const handin = await openHandin(
      write(`shift/${name.replace(/\W+/g, '-')}/VID_practica03_Grupo08.zip`, zip({ 'phong.html': text, 'README.md': README })),
      kit,
    );
    const page = handin.pages['phong.html'];
    assert.deepEqual(page.lineDelta, delta);
    const lines = text.split('\n');
    for (const [stage, type] of [
      ['vertex', 'x-vertex'],
      ['fragment', 'x-fragment'],
    ]) {
      const line = page.tagLines[stage];
      assert.match(lines[line - 1], new RegExp(`type="x-shader/${type}"`), `${stage} tag at line ${line} of the student's file`);
      assert.match(
        lineMap(page.tagLines).split('\n')[line - 1],
        new RegExp(`type="x-shader/${type}"`),
        `lineMap: ${stage} tag at line ${line}`,
      );
      assert.deepEqual(studentSources(handin)['phong.html'][`${stage}Shader`], { text: page.shaders[stage], firstLine: line });
    }
  });
}
