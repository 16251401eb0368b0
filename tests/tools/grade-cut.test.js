// A grading run cut and started again (the grader's README, "A run cut short"), on a class of
// four zipped by different writers and two scenes a page: `npm run grade` uncut; then into a
// folder holding a previous run, cut with SIGINT once its references are drawn, again with
// SIGKILL after two hand-ins, and started again with the first hand-in changed. After each cut
// no process of the run is left and the output folder does not show the previous run; the run
// started again reuses what the cut had finished, grades the changed hand-in again, and writes
// the uncut run's bytes.
// The catalogue's drawings the cut run made are reused by the run started again, under its
// identity only. The kit builder and the calibration, which draw with the same browsers, cut with
// SIGKILL leave none either; a damaged Moodle download stops the run leaving --out as it was and no
// OUT.partial. The class-of-30 measurement is npm run bench:cut.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { strToU8 } from 'fflate';
import { readKitPages } from '../../course/kit/pages.js';
import { stageOutput } from '../../course/out-folder.js';
import { LESSONS } from '../../lesson/pages.js';
import { withMistakes, mistake } from '../../course/mistakes/catalogue.js';
import { openDrawings } from '../../course/grade/drawings.js';
import { engines } from '../../infra/engines.js';
import { outputsOf, differing } from '../../research/bench/cut.js';
import { runGrade, descendants, alive, marked } from '../../research/bench/grade-run.js';
import { readmeFor } from '../fixtures/handin-zips.js';
import { WRITERS } from '../fixtures/zip-writers.js';
import { bulkZip, submissionFolder, DAMAGED_DOWNLOADS } from '../fixtures/moodle-bulk.js';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'shader-lab-grade-cut-'));
const { solution, kit } = readKitPages(ROOT);
const SCENES = {
  size: '128x128',
  pages: Object.fromEntries(
    ['phong', 'envMapping', 'normalMapping'].map((p) => [
      p,
      [
        { name: 'default', points: 2, params: { axes: '0' } },
        { name: 'side', points: 1, params: { axes: '0', camera: '1.8,-1.8,0' } },
      ],
    ]),
  ),
};
const writer = (name) => WRITERS.find((w) => w.name.includes(name));
const zipOf = (make, pages, group) =>
  make(Object.fromEntries(Object.entries({ ...pages, 'README.md': readmeFor(group) }).map(([k, v]) => [k, strToU8(v)])));
const pages = (edit = {}) => Object.fromEntries(LESSONS.map((p) => [p, edit[p] ?? solution[p]]));
// The first hand-in is graded first (one render worker): it is the one changed after the cut.
const FIRST = 'VID_practica03_Grupo01.zip';
const CLASS = {
  [FIRST]: () => zipOf(writer('fflate').make, pages(), 1),
  'VID_practica03_Grupo02.zip': () => zipOf(writer('writestr(name').make, pages(kit), 2),
  'VID_practica03_Grupo03.zip': () =>
    zipOf(
      writer('zip -r (').make,
      pages({ 'phong.html': withMistakes(solution['phong.html'], [mistake('phong-normal-object-space')]) }),
      3,
    ),
  'VID_practica03_Grupo04.zip': () => zipOf(writer('Windows').make, pages(), 4),
};
// What the first hand-in held when first graded: a phong mistake, so the cut run draws phong's catalogue.
const BEFORE_CUT = () =>
  zipOf(writer('fflate').make, pages({ 'phong.html': withMistakes(solution['phong.html'], [mistake('phong-no-specular')]) }), 1);

const inputs = path.join(tmp, 'in');
const args = (out, extra = []) => ['in', '--out', out, '--jobs', '1', '--scenes', path.join(tmp, 'scenes.json'), ...extra];
const runs = {};
// Where a cut run records the catalogue's drawings.
const DRAWINGS = path.join(tmp, 'cut.partial', '.finished', 'drawings');

before(async () => {
  fs.mkdirSync(inputs);
  fs.writeFileSync(path.join(tmp, 'scenes.json'), JSON.stringify(SCENES));
  for (const [name, make] of Object.entries(CLASS)) fs.writeFileSync(path.join(inputs, name), make());
  runs.uncut = await runGrade(args('uncut'), { cwd: tmp });
  // A previous run of the class, in the folder the cut runs write.
  fs.mkdirSync(path.join(tmp, 'cut'));
  fs.writeFileSync(path.join(tmp, 'cut', 'grades.csv'), 'last week\n');
  // What the folders hold just after a cut.
  const folders = () => ({
    names: fs.readdirSync(tmp).sort(),
    previous: fs.readFileSync(path.join(tmp, 'cut.previous', 'grades.csv'), 'utf8'),
    drawings: fs.existsSync(DRAWINGS) ? fs.readdirSync(DRAWINGS).length : 0,
  });
  runs.interrupted = await runGrade(args('cut'), { cwd: tmp, cut: { done: 0, signal: 'SIGINT' } });
  runs.interrupted.folders = folders();
  fs.writeFileSync(path.join(inputs, FIRST), BEFORE_CUT());
  runs.killed = await runGrade(args('cut'), { cwd: tmp, cut: { done: 2, signal: 'SIGKILL' } });
  runs.killed.folders = folders();
  fs.writeFileSync(path.join(inputs, FIRST), CLASS[FIRST]());
  runs.resumed = await runGrade(args('cut'), { cwd: tmp });
});
after(() => fs.rmSync(tmp, { recursive: true, force: true }));

test('the uncut run grades the class', () => {
  assert.equal(runs.uncut.code, 0, runs.uncut.stderr);
  const csv = fs.readFileSync(path.join(tmp, 'uncut', 'grades.csv'), 'utf8');
  assert.match(csv, /Grupo01\.zip,1,100,100,100,100,\n/);
  assert.match(csv, /Grupo02\.zip,2,0,0,0,0,/);
  assert.match(csv, /Grupo03\.zip,3,[\d.]+,66\.7,100,100,"phong\.html: 66\.7 — matches/);
});

for (const [name, signal, code] of [
  ['killed', 'SIGKILL', null],
  ['interrupted', 'SIGINT', 130],
]) {
  test(`cut with ${signal}: no process of the run is left 5 s later, and the previous run is not shown as this one`, () => {
    const run = runs[name];
    assert.ok(run.cutAt !== null, `the run was cut (${run.stderr})`);
    assert.ok(run.processes >= 3, `the grader's browser was running when cut: ${run.processes} processes`);
    assert.deepEqual(run.left, [], 'processes of the run left');
    if (code !== null) assert.equal(run.code, code, run.stderr);
    else assert.equal(run.signal, 'SIGKILL');
    assert.ok(!run.folders.names.includes('cut'), `the output folder is gone until the run ends: ${run.folders.names}`);
    assert.equal(run.folders.previous, 'last week\n', 'the previous run is kept aside');
  });
}

test('started again: what was finished is reused, the changed hand-in graded again, the bytes of the uncut run', () => {
  assert.match(runs.resumed.stderr, /last VID_practica03_Grupo01\.zip: 100\b/, 'the first hand-in, changed since the cut, graded again');
  assert.ok(runs.resumed.reused >= 1, `reused ${runs.resumed.reused}: ${runs.resumed.stderr}`);
  // The first hand-in failed phong when the cut run graded it, so that run drew phong's catalogue;
  // the third's failing phong page is diagnosed from those drawings.
  assert.ok(runs.killed.folders.drawings > 0, 'the cut run recorded the drawings it made');
  assert.ok(runs.resumed.drawingsReused > 0, `the catalogue's drawings reused: ${runs.resumed.stdout}`);
  assert.equal(runs.uncut.drawingsReused, 0);
  assert.equal(runs.resumed.code, 0, runs.resumed.stderr);
  assert.deepEqual(differing(outputsOf(path.join(tmp, 'uncut')), outputsOf(path.join(tmp, 'cut'))), []);
  assert.deepEqual(
    fs.readdirSync(tmp).filter((f) => f.startsWith('cut')),
    ['cut'],
    'the previous run and the partial one are gone once the run is whole',
  );
  assert.deepEqual(fs.readdirSync(path.join(tmp, 'cut')).sort(), ['feedback', 'grades.csv', 'images', 'report.html', 'similarity.html']);
});

test('--fresh forgets what a cut run finished; without it the records and images stay, the rest is written anew', () => {
  const out = path.join(tmp, 'staged');
  for (const f of ['.finished/a.v8', 'images/h001/phong/default.png', 'grades.csv']) {
    fs.mkdirSync(path.dirname(path.join(`${out}.partial`, f)), { recursive: true });
    fs.writeFileSync(path.join(`${out}.partial`, f), 'x');
  }
  stageOutput(out);
  assert.deepEqual(fs.readdirSync(`${out}.partial`).sort(), ['.finished', 'images']);
  stageOutput(out, { fresh: true });
  assert.deepEqual(fs.readdirSync(`${out}.partial`), []);
});

test("the catalogue's drawings are found under the run's identity only, with the same scenes", () => {
  const dir = path.join(tmp, 'drawings');
  const pngs = [Buffer.of(1, 2, 3), Buffer.of(4)];
  openDrawings({ dir, identity: () => 'run a' }).save('phong-no-nl', ['default', 'side'], pngs);
  const cases = [
    { identity: 'run a', name: 'phong-no-nl', scenes: ['default', 'side'], found: pngs },
    { identity: 'run b', name: 'phong-no-nl', scenes: ['default', 'side'], found: null },
    { identity: 'run a', name: 'phong-no-nl+phong-no-r2', scenes: ['default', 'side'], found: null },
    { identity: 'run a', name: 'phong-no-nl', scenes: ['default'], found: null },
    { identity: 'run a', name: 'phong-no-nl', scenes: ['side', 'default'], found: null },
  ];
  for (const c of cases)
    assert.deepEqual(openDrawings({ dir, identity: () => c.identity }).find(c.name, c.scenes), c.found, JSON.stringify(c));
  assert.deepEqual(
    fs.readdirSync(dir).filter((f) => !f.endsWith('.v8')),
    [],
    'no temporary file left',
  );
});

test('a damaged Moodle download stops the run before grading: --out as it was, no OUT.partial, and what to do', async () => {
  const folder = path.join(tmp, 'moodle');
  fs.mkdirSync(path.join(folder, 'grading'), { recursive: true });
  fs.writeFileSync(path.join(folder, 'grading', 'grades.csv'), 'last week\n');
  const download = bulkZip({ [submissionFolder({ fullname: 'Ana García', uniqueid: 1001 })]: { [FIRST]: CLASS[FIRST]() } });
  fs.writeFileSync(path.join(folder, 'PRACTICA03-42.zip'), DAMAGED_DOWNLOADS['cut to 55 %'](download));
  const run = await runGrade(['PRACTICA03-42.zip', '--out', 'grading'], { cwd: folder });
  assert.equal(run.code, 1, run.stderr);
  assert.match(run.stderr, /PRACTICA03-42\.zip starts as Moodle's .* Download it again from Moodle/);
  assert.deepEqual(fs.readdirSync(folder).sort(), ['PRACTICA03-42.zip', 'grading']);
  assert.equal(fs.readFileSync(path.join(folder, 'grading', 'grades.csv'), 'utf8'), 'last week\n');
});

// What draws with the grader's browsers besides the grader, each cut with SIGKILL once its browser
// has forked its children (Chromium's zygote and GPU process; Firefox's content processes, and
// Xvfb). Its processes are its descendants then and every process carrying the run's mark.
const DRAWERS = [
  { name: 'the kit builder', args: ['kit.js', '--out', path.join(tmp, 'kit')] },
  { name: 'the calibration in Chromium', args: ['calibrate.js', '--engines', 'chromium'] },
  ...(engines().includes('firefox') ? [{ name: 'the calibration in Firefox', args: ['calibrate.js', '--engines', 'firefox'] }] : []),
];
for (const drawer of DRAWERS) {
  test(`${drawer.name} cut with SIGKILL while it draws leaves no browser behind`, async () => {
    const token = `grade-cut-${process.pid}-${drawer.args.join('-')}`;
    const child = spawn(process.execPath, [path.join(ROOT, 'tools', drawer.args[0]), ...drawer.args.slice(1)], {
      stdio: 'ignore',
      env: { ...process.env, SHADER_LAB_RUN: token },
    });
    let seen = [];
    for (let i = 0; i < 600 && seen.length < 4 && child.exitCode === null; i++) {
      await new Promise((r) => setTimeout(r, 100));
      seen = descendants(child.pid);
    }
    assert.ok(seen.length >= 4, `${drawer.name} started its browser: ${seen.length} processes`);
    const exited = new Promise((r) => child.once('exit', r));
    child.kill('SIGKILL');
    await exited;
    await new Promise((r) => setTimeout(r, 5000));
    assert.deepEqual([...new Set([...seen.filter(alive), ...marked(token)])], []);
  });
}
