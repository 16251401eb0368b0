// Hand-ins against pages from elsewhere (matchOutside and around it): winnowing's
// guarantee and its noise threshold, what a readme's "Fuentes consultadas" names, an outside
// folder built from repositories and folders (git clones of repositories made here), read with an
// earlier year's Moodle download; a copy renamed, re-commented and reordered is found and named,
// a page written independently is not listed, a readme citing the source moves its match down
// and says so; the CLIs; last, in Chromium, a grading with --against whose grades, reasons and
// feedback are byte for byte those of the same grading without it. No outside code: every page
// is written by the outside-pages fixture (outsideVariants and its kin).
import { describe, test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { execFileSync, spawnSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { zipSync, strToU8 } from 'fflate';
import { readKitPages } from '../../course/kit/pages.js';
import { shaderSources, replaceShaders } from '../../lesson/shader-tags.js';
import { formatReadme } from '../../lesson/readme.js';
import { kgramHashes, winnow, fingerprints, WINNOW } from '../../course/similarity/winnow.js';
import { namesSources, citationOf, citeKeys } from '../../course/similarity/citation.js';
import { readOutside, parseAgainst } from '../../course/similarity/outside-corpus.js';
import { fetchOutside } from '../../course/similarity/fetch.js';
import { matchOutside } from '../../course/similarity/outside.js';
import { outsideHtml } from '../../course/similarity/outside-html.js';
import { outsideSection } from '../../course/grade/report.js';
import { independentVariants } from '../fixtures/moodle-variants.js';
import { outsideVariants, reorderedCopy, independentOf } from '../fixtures/outside-pages.js';
import { bulkZip, submissionFolder } from '../fixtures/moodle-bulk.js';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'shader-lab-outside-test-'));
after(() => fs.rmSync(tmp, { recursive: true, force: true }));
const { kit, solution } = readKitPages(ROOT);
const LESSON_PAGES = ['phong.html', 'envMapping.html', 'normalMapping.html'];
const kitSources = Object.fromEntries(LESSON_PAGES.map((p) => [p, shaderSources(kit[p])]));
const phongPage = (shaders) => replaceShaders(kit['phong.html'], shaders);
// A guard against a hung command, not a tolerance: a grading on a busy machine takes minutes.
const run = (script, args) =>
  spawnSync(process.execPath, [path.join(ROOT, script), ...args], { cwd: tmp, encoding: 'utf8', timeout: 900_000 });

describe('winnowing (Schleimer, Wilkerson, Aiken 2003)', () => {
  // Tokens that occur once each, so only the run put in on purpose is shared.
  const unique = (prefix, n) => Array.from({ length: n }, (_, i) => `${prefix}${i}`);
  const { k, w } = WINNOW;
  for (const { name, run: shared, expect } of [
    { name: `a shared run of w + k - 1 = ${w + k - 1} tokens is always found`, run: w + k - 1, expect: true },
    { name: 'a shared run of 40 tokens is found', run: 40, expect: true },
    { name: `a shared run shorter than k = ${k} tokens never is`, run: k - 1, expect: false },
  ]) {
    test(name, () => {
      for (let trial = 0; trial < 50; trial++) {
        const common = unique(`s${trial}_`, shared);
        const a = fingerprints([...unique(`a${trial}_`, 30), ...common, ...unique(`b${trial}_`, 30)]);
        const b = fingerprints([...unique(`c${trial}_`, 17), ...common, ...unique(`d${trial}_`, 25)]);
        assert.equal(
          [...a].some((h) => b.has(h)),
          expect,
          `trial ${trial}`,
        );
      }
    });
  }
  test('about 2 / (w + 1) of the k-grams are kept', () => {
    const hashes = kgramHashes(unique('t', 20_000));
    const density = winnow(hashes).size / hashes.length;
    assert.ok(Math.abs(density - 2 / (w + 1)) < 0.02, `${density}`);
  });
  test('the same k-gram in another shader is another fingerprint', () => {
    const tokens = unique('x', 20);
    assert.deepEqual(
      [...fingerprints(tokens, 1)].filter((h) => fingerprints(tokens, 2).has(h)),
      [],
    );
  });
});

describe("what a readme's sources name", () => {
  const repo = { source: 'https://github.com/alumno5/vid-p3.git', label: 'github.com/alumno5/vid-p3' };
  for (const [text, names, citation] of [
    ['', false, 'none'],
    [null, false, 'none'],
    ['El guion.', false, 'none'],
    ['Solo el guion y la documentación de three.js', false, 'none'],
    ['Ninguna', false, 'none'],
    ['https://threejs.org/docs/ y el guion', false, 'none'],
    ['La especificación de GLSL ES 3.00 (Khronos)', false, 'none'],
    ['Un tutorial de LearnOpenGL sobre Blinn-Phong', true, 'other'],
    ['https://github.com/otro/shaders', true, 'other'],
    ['Partimos de https://github.com/alumno5/vid-p3 y lo cambiamos', true, 'cited'],
    ['el repositorio alumno5/vid-p3 de GitHub', true, 'cited'],
    ['WWW.GITHUB.COM/Alumno5/VID-P3', true, 'cited'],
  ]) {
    test(`${JSON.stringify(text)}: ${citation}`, () => {
      assert.equal(namesSources(text), names);
      assert.equal(citationOf(text, repo).citation, citation);
    });
  }
  test('a label that is a year is no address to cite', () => {
    assert.deepEqual(citeKeys({ source: null, label: '2024' }), []);
    assert.deepEqual(citeKeys(repo), ['github.com/alumno5/vid-p3', 'alumno5/vid-p3']);
  });
});

// ---- The outside pages on disk, the class in memory.
const SOURCE = 5; // the outside page the copy is made from
const outsidePages = outsideVariants(kitSources['phong.html'], 16);
const earlier = outsideVariants(kitSources['phong.html'], 4, 2024); // last year's class
const git = (args, cwd) => execFileSync('git', args, { cwd, stdio: 'pipe', encoding: 'utf8' }).trim();
const dirs = { repos: path.join(tmp, 'repos'), collected: path.join(tmp, 'collected'), outside: path.join(tmp, 'outside') };
const bulkFile = path.join(tmp, '2024.zip');
const handinZip = (phong, sources) =>
  zipSync({
    'phong.html': strToU8(phong),
    'envMapping.html': strToU8(kit['envMapping.html']),
    'normalMapping.html': strToU8(kit['normalMapping.html']),
    'README.md': strToU8(formatReadme({ group: 1, authors: [{ name: 'A', hours: '3' }], decisions: 'Ninguna.', sources })),
  });
let added;
before(() => {
  // Six "public repositories" (git, with the address they would be cloned from) and the rest collected by hand.
  for (const [i, v] of outsidePages.entries()) {
    const dir = i < 6 ? path.join(dirs.repos, `alumno${i}`) : path.join(dirs.collected, `pagina${i}`);
    fs.mkdirSync(dir, { recursive: true });
    fs.writeFileSync(path.join(dir, 'phong.html'), phongPage(v.shaders));
    if (i >= 6) continue;
    git(['init', '-q'], dir);
    git(['-c', 'user.name=t', '-c', 'user.email=t@example.org', 'add', '.'], dir);
    git(['-c', 'user.name=t', '-c', 'user.email=t@example.org', 'commit', '-qm', 'práctica'], dir);
    git(['remote', 'add', 'origin', `https://github.com/alumno${i}/vid-p3.git`], dir);
  }
  added = fetchOutside({
    out: dirs.outside,
    sources: [...outsidePages.slice(0, 6).map((_, i) => path.join(dirs.repos, `alumno${i}`)), dirs.collected],
  });
  fs.writeFileSync(
    bulkFile,
    bulkZip(
      Object.fromEntries(
        earlier.map((v, i) => [
          submissionFolder({ fullname: `Alumna ${i}`, uniqueid: 1000 + i }),
          { [`VID_practica03_Grupo0${i + 1}.zip`]: handinZip(phongPage(v.shaders), 'El guion.') },
        ]),
      ),
    ),
  );
});

const classOf = (copySources) => {
  const list = independentVariants(kitSources['phong.html'], 10, 99).map((v, i) => ({
    id: `c${i}`,
    label: `class ${i}`,
    sources: { ...kitSources, 'phong.html': v.shaders },
    readmeSources: 'El guion.',
  }));
  list.push(
    {
      id: 'copy',
      label: 'copy',
      sources: { ...kitSources, 'phong.html': reorderedCopy(kitSources['phong.html'], outsidePages[SOURCE]) },
      readmeSources: copySources,
    },
    {
      id: 'indep',
      label: 'independent',
      sources: { ...kitSources, 'phong.html': independentOf(kitSources['phong.html'], outsidePages[SOURCE]) },
      readmeSources: '',
    },
    // Last year's page handed in again, re-indented: the same text.
    { id: 'again', label: 'again', sources: { ...kitSources, 'phong.html': { ...earlier[2].shaders } }, readmeSources: 'El guion.' },
  );
  return list;
};
const against = () => readOutside([parseAgainst(dirs.outside), parseAgainst(bulkFile)]);
const SOURCE_FILE = path.join('outside', 'github.com-alumno5-vid-p3', 'phong.html');

describe('pages from elsewhere (no browser)', () => {
  test('the outside folder records each repository at its commit, and each folder', () => {
    assert.deepEqual(
      added.map((e) => [e.folder, e.label]),
      [...[0, 1, 2, 3, 4, 5].map((i) => [`github.com-alumno${i}-vid-p3`, `github.com/alumno${i}/vid-p3`]), ['collected', 'collected']],
    );
    assert.equal(added[SOURCE].commit, git(['rev-parse', 'HEAD'], path.join(dirs.repos, `alumno${SOURCE}`)));
    assert.equal(added[SOURCE].source, `https://github.com/alumno${SOURCE}/vid-p3.git`);
    assert.ok(fs.existsSync(path.join(dirs.outside, 'github.com-alumno5-vid-p3', 'phong.html')));
    assert.throws(
      () => fetchOutside({ out: dirs.outside, sources: [path.join(tmp, 'nowhere')] }),
      /fetch: .*nowhere is neither a git address nor a file or folder/,
    );
  });

  test('every page is read: the clones, the collected ones, and last year in its Moodle download', async () => {
    const { pages, skipped } = await against();
    assert.deepEqual(skipped, []);
    // Each of last year's hand-ins holds the three lessons.
    assert.equal(pages.length, outsidePages.length + 3 * earlier.length);
    const bulkPage = pages.find((p) => p.label === '2024');
    assert.equal(
      bulkPage.file,
      `2024.zip › ${submissionFolder({ fullname: 'Alumna 0', uniqueid: 1000 })}/VID_practica03_Grupo01.zip › phong.html`,
    );
    assert.equal(pages.find((p) => p.file === SOURCE_FILE).source, `https://github.com/alumno${SOURCE}/vid-p3.git`);
  });

  test('the renamed, re-commented, reordered copy is found and named, first after the pages of the same text', async () => {
    const result = matchOutside(classOf('El guion.'), await against(), kitSources);
    const first = result.matches.find((m) => !m.identical);
    assert.equal(first.handin.id, 'copy', JSON.stringify(result.matches.map((m) => [m.handin.id, m.outside.file, m.score])));
    assert.equal(first.outside.file, SOURCE_FILE);
    assert.equal(first.outside.label, 'github.com/alumno5/vid-p3');
    assert.equal(first.citation, 'none');
    // Every statement it has of its own is the source's: reordering changes no statement.
    assert.equal(first.score, 1);
    assert.ok(result.matches.filter((m) => m.handin.id !== 'copy').every((m) => m.identical || m.score < 0.9));
    // The reordered statements are among those shown side by side, at each file's own line.
    const copied = reorderedCopy(kitSources['phong.html'], outsidePages[SOURCE]).fragmentShader;
    const m = outsidePages[SOURCE].names.m;
    const shown = first.shared.map((s) => copied.split('\n')[s.left.first - 1].trim());
    assert.ok(
      shown.some((l) => l.startsWith(`float ${m}Copiado =`)),
      shown.join('\n'),
    );
    const html = outsideHtml(result);
    assert.match(html, /copy ↔ outside\/github\.com-alumno5-vid-p3\/phong\.html: \d+% alike/);
    assert.match(html, /the readme names no source/);
  });

  test('the page written independently, sharing only the common answer, is not listed', async () => {
    const pages = await against();
    const result = matchOutside(classOf(''), pages, kitSources);
    assert.deepEqual(
      result.matches.filter((m) => m.handin.id === 'indep').map((m) => m.outside.file),
      [],
    );
    // It does share statements with the source, all of them below the listing threshold.
    const all = matchOutside(classOf(''), pages, kitSources, { minScore: 0.01, candidates: 100 });
    const withSource = all.matches.find((m) => m.handin.id === 'indep' && m.outside.file === SOURCE_FILE);
    assert.ok(!withSource || withSource.score < 0.5, `${withSource?.score}`);
  });

  test('last year handed in again is the same text, named by its Moodle folder', async () => {
    const result = matchOutside(classOf(''), await against(), kitSources);
    const again = result.matches.filter((m) => m.handin.id === 'again');
    assert.equal(again[0].identical, true);
    assert.equal(again[0].outside.label, '2024');
    assert.match(again[0].outside.file, /^2024\.zip › Alumna 2_1002_assignsubmission_file\/VID_practica03_Grupo03\.zip › phong\.html$/);
  });

  for (const [sources, citation] of [
    ['Partimos de https://github.com/alumno5/vid-p3 y lo cambiamos.', 'cited'],
    ['Un tutorial de Blinn-Phong de LearnOpenGL.', 'other'],
  ]) {
    test(`a readme that ${citation === 'cited' ? 'cites the source' : 'names another source'} moves the match down and says so`, async () => {
      const result = matchOutside(classOf(sources), await against(), kitSources);
      const at = result.matches.findIndex((m) => m.handin.id === 'copy' && m.outside.file === SOURCE_FILE);
      assert.ok(at > 0, `${at}`);
      assert.equal(result.matches[at].citation, citation);
      const order = { none: 0, other: 1, cited: 2 };
      assert.ok(result.matches.slice(0, at).every((m) => order[m.citation] <= order[citation]));
      assert.ok(result.matches.slice(at + 1).every((m) => order[m.citation] >= order[citation]));
      const said = citation === 'cited' ? 'the readme cites it' : 'the readme names other sources, not this one';
      assert.ok(outsideHtml(result).includes(said));
      const row = outsideSection({
        ...result,
        matches: [{ ...result.matches[at], handin: { ...result.matches[at].handin, file: 'VID_practica03_Grupo07.zip' } }],
      });
      assert.match(row, new RegExp(`VID_practica03_Grupo07\\.zip.*github\\.com/alumno5/vid-p3.*${said}`, 's'));
      if (citation === 'cited') assert.equal(result.matches[at].citedAs, 'github.com/alumno5/vid-p3');
    });
  }
});

describe('--against arguments', () => {
  for (const [spec, expected] of [
    ['2023=/data/moodle/2023', { label: '2023', dir: '/data/moodle/2023' }],
    ['/data/moodle/2024.zip', { label: '2024', dir: '/data/moodle/2024.zip' }],
    ['outside/', { label: 'outside', dir: 'outside/' }],
  ]) {
    test(spec, () => assert.deepEqual(parseAgainst(spec), expected));
  }
});

describe('a page under another name (no browser)', () => {
  test('is compared as the lesson whose kit skeleton it shares most with', async () => {
    const dir = path.join(tmp, 'renamed-page');
    fs.mkdirSync(dir);
    fs.writeFileSync(path.join(dir, 'Blinn-Phong final.HTML'), phongPage(outsidePages[SOURCE].shaders));
    const pages = await readOutside([{ label: 'blog', dir }]);
    assert.deepEqual(
      pages.pages.map((p) => [p.file, p.lesson]),
      [[path.join('renamed-page', 'Blinn-Phong final.HTML'), null]],
    );
    const result = matchOutside(classOf(''), pages, kitSources);
    const copy = result.matches.find((m) => m.handin.id === 'copy');
    assert.deepEqual([copy.page, copy.outside.label, copy.score], ['phong.html', 'blog', 1]);
  });
});

describe('the CLIs (no browser)', () => {
  test('usage and bad arguments', () => {
    for (const [script, args] of [
      ['tools/outside.js', []],
      ['tools/similarity.js', []],
      ['tools/similarity.js', ['--frobnicate']],
    ]) {
      const r = run(script, args);
      assert.equal(r.status, 2, `${script} ${args}: ${r.stderr}`);
      assert.match(r.stderr, /usage: npm run (outside|similarity)/);
    }
    const missing = run('tools/similarity.js', [tmp, '--against', path.join(tmp, 'nowhere')]);
    assert.equal(missing.status, 1);
    assert.match(missing.stderr, /nowhere does not exist/);
  });

  test('npm run outside builds a folder from a repository; npm run similarity compares a graded class with it', () => {
    const built = run('tools/outside.js', [`repos/alumno${SOURCE}`, '--out', 'fetched']);
    assert.equal(built.status, 0, built.stderr);
    assert.match(built.stdout, /-> fetched\/github\.com-alumno5-vid-p3 \(label github\.com\/alumno5\/vid-p3, commit [0-9a-f]{12}\)/);
    const handins = path.join(tmp, 'class');
    fs.mkdirSync(handins);
    const copy = reorderedCopy(kitSources['phong.html'], outsidePages[SOURCE]);
    fs.writeFileSync(path.join(handins, 'VID_practica03_Grupo07.zip'), handinZip(phongPage(copy), 'El guion.'));
    fs.writeFileSync(path.join(handins, 'VID_practica03_Grupo08.zip'), handinZip(solution['phong.html'], 'El guion.'));
    const r = run('tools/similarity.js', [handins, '--against', 'fetched', '--out', 'graded']);
    assert.equal(r.status, 0, r.stderr);
    assert.match(r.stdout, /code from elsewhere: 1 match\(es\) with 1 pages from elsewhere, 1 where the readme names no source/);
    const html = fs.readFileSync(path.join(tmp, 'graded', 'similarity.html'), 'utf8');
    assert.match(html, /VID_practica03_Grupo07\.zip ↔ fetched\/github\.com-alumno5-vid-p3\/phong\.html/);
    assert.deepEqual(fs.readdirSync(path.join(tmp, 'graded')), ['similarity.html']);
  });
});

// ---- In Chromium: the same class graded with and without --against, one scene per page.
describe('grading with --against (Chromium)', () => {
  const SCENES = {
    size: '128x128',
    pages: Object.fromEntries(['phong', 'envMapping', 'normalMapping'].map((k) => [k, [{ name: 'default', points: 1, params: {} }]])),
  };
  const zip = (pages, sources) =>
    zipSync({
      ...Object.fromEntries(LESSON_PAGES.map((p) => [p, strToU8(pages[p])])),
      'README.md': strToU8(formatReadme({ group: 1, authors: [{ name: 'A', hours: '3' }], decisions: 'Ninguna.', sources })),
    });
  const runs = {};
  before(() => {
    const inputs = path.join(tmp, 'graded-class');
    fs.mkdirSync(inputs);
    const copy = phongPage(reorderedCopy(kitSources['phong.html'], outsidePages[SOURCE]));
    fs.writeFileSync(path.join(inputs, 'VID_practica03_Grupo01.zip'), zip(solution, 'El guion.'));
    fs.writeFileSync(path.join(inputs, 'VID_practica03_Grupo02.zip'), zip({ ...solution, 'phong.html': copy }, ''));
    // The kit's Phong page, failing in both runs (handed in as the kit gave it, so no mistake is
    // named on it and the catalogue is not drawn); its other pages solved.
    fs.writeFileSync(
      path.join(inputs, 'VID_practica03_Grupo03.zip'),
      zip({ ...solution, 'phong.html': kit['phong.html'] }, 'Partimos de github.com/alumno5/vid-p3'),
    );
    fs.writeFileSync(path.join(tmp, 'scenes.json'), JSON.stringify(SCENES));
    for (const [name, extra] of [
      ['plain', []],
      ['against', ['--against', dirs.outside, '--against', bulkFile]],
    ]) {
      runs[name] = run('tools/grade.js', [inputs, '--out', name, '--scenes', 'scenes.json', '--jobs', '1', ...extra]);
      assert.equal(runs[name].status, 0, runs[name].stderr);
    }
  });
  const read = (run, file) => fs.readFileSync(path.join(tmp, run, file));
  const tree = (dir) => fs.readdirSync(path.join(tmp, dir), { recursive: true }).sort();

  test('grades, reasons and feedback are byte for byte the same', () => {
    assert.ok(read('plain', 'grades.csv').equals(read('against', 'grades.csv')));
    assert.deepEqual(tree('against/feedback'), tree('plain/feedback'));
    assert.ok(tree('plain/feedback').length >= 3);
    for (const file of tree('plain/feedback'))
      assert.ok(read('plain', `feedback/${file}`).equals(read('against', `feedback/${file}`)), file);
  });

  test('the copy is in report.html and similarity.html, named, only with --against', () => {
    assert.match(
      runs.against.stdout,
      /code from elsewhere: \d+ match\(es\) with 2\d pages from elsewhere, 1 where the readme names no source/,
    );
    const report = read('against', 'report.html').toString();
    assert.match(report, /<h2 id="elsewhere">Code from elsewhere<\/h2>/);
    assert.match(report, /VID_practica03_Grupo02\.zip.*outside\/github\.com-alumno5-vid-p3\/phong\.html.*the readme names no source/s);
    assert.match(
      read('against', 'similarity.html').toString(),
      /VID_practica03_Grupo02\.zip ↔ outside\/github\.com-alumno5-vid-p3\/phong\.html/,
    );
    assert.doesNotMatch(read('plain', 'report.html').toString(), /Code from elsewhere/);
    assert.doesNotMatch(read('plain', 'similarity.html').toString(), /Code from elsewhere/);
  });
});
