// The three CLIs' arguments and exit codes, the scene files they read and the grades.csv the
// grader writes. No browser: the runs that need one are in the kit's and the grader's tests.
import { test, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { spawnSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { unzipSync } from 'fflate';
import { validateScenes, loadScenes, DEFAULT_SCENES } from '../../course/grade/scenes.js';
import { gradesCsv, CSV_COLUMNS } from '../../course/grade/rows.js';
import { formatReadme } from '../../lesson/readme.js';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'shader-lab-cli-'));
after(() => fs.rmSync(tmp, { recursive: true, force: true }));

const run = (script, args) =>
  spawnSync(process.execPath, [path.join(ROOT, script), ...args], { cwd: ROOT, encoding: 'utf8', timeout: 60_000 });
const README = path.join(tmp, 'LEEME.md');
fs.writeFileSync(README, formatReadme({ group: 5, authors: [{ name: 'Ana', hours: '4' }], decisions: 'Ninguna.', sources: 'El guion.' }));
fs.writeFileSync(path.join(tmp, 'empty.md'), '');

const CLI_CASES = [
  { name: 'grade without hand-ins', script: 'tools/grade.js', args: [], code: 2, stderr: /usage: npm run grade/ },
  { name: 'grade with --jobs 0', script: 'tools/grade.js', args: ['x.zip', '--jobs', '0'], code: 2, stderr: /--jobs >= 1/ },
  { name: 'grade with an unknown option', script: 'tools/grade.js', args: ['--frobnicate'], code: 2, stderr: /usage/ },
  {
    name: 'grade of a file that does not exist',
    script: 'tools/grade.js',
    args: [path.join(tmp, 'nope.zip'), '--out', path.join(tmp, 'g')],
    code: 1,
    stderr: /nope\.zip does not exist/,
  },
  {
    name: 'grade with a bad scene file',
    script: 'tools/grade.js',
    args: [tmp, '--scenes', README, '--out', path.join(tmp, 'g')],
    code: 1,
    stderr: /cannot read scene file/,
  },
  { name: 'kit with an unknown option', script: 'tools/kit.js', args: ['--frobnicate'], code: 2, stderr: /usage: npm run kit/ },
  {
    name: 'handin without --group',
    script: 'handin/cli.js',
    args: ['--readme', README],
    code: 2,
    stderr: /--group and --readme are required/,
  },
  {
    name: 'handin with a missing readme file',
    script: 'handin/cli.js',
    args: ['--group', '5', '--readme', path.join(tmp, 'none.md')],
    code: 2,
    stderr: /cannot read the readme/,
  },
  {
    name: 'handin with an empty readme',
    script: 'handin/cli.js',
    args: ['--group', '5', '--readme', path.join(tmp, 'empty.md'), '--out', tmp],
    code: 1,
    stderr: /no zip written[\s\S]*At least one author[\s\S]*al menos un autor/,
  },
  {
    name: 'handin of the repository pages',
    script: 'handin/cli.js',
    args: ['--group', '5', '--readme', README, '--out', tmp],
    code: 0,
    stdout: /VID_practica03_Grupo05\.zip/,
  },
];

for (const { name, script, args, code, stderr, stdout } of CLI_CASES) {
  test(`CLI: ${name} exits ${code}`, () => {
    const result = run(script, args);
    assert.equal(result.status, code, `stdout: ${result.stdout}\nstderr: ${result.stderr}`);
    if (stderr) assert.match(result.stderr, stderr);
    if (stdout) assert.match(result.stdout, stdout);
  });
}

test('the hand-in CLI zip holds exactly the lesson pages and README.md', () => {
  const entries = unzipSync(fs.readFileSync(path.join(tmp, 'VID_practica03_Grupo05.zip')));
  assert.deepEqual(Object.keys(entries).sort(), ['README.md', 'envMapping.html', 'normalMapping.html', 'phong.html']);
});

const scene = (over = {}) => ({ name: 'default', points: 1, params: {}, ...over });
const BAD_SCENES = [
  { name: 'no size', data: { pages: { phong: [scene()] } }, expect: /size: must be WIDTHxHEIGHT/ },
  { name: 'an unknown page', data: { size: '64x64', pages: { toon: [scene()] } }, expect: /pages\.toon: unknown page/ },
  {
    name: 'an unknown parameter',
    data: { size: '64x64', pages: { phong: [scene({ params: { shininess: '3' } })] } },
    expect: /unknown parameter "shininess"/,
  },
  {
    name: 'a bad camera',
    data: { size: '64x64', pages: { phong: [scene({ params: { camera: '1,2' } })] } },
    expect: /camera must be 3 numbers/,
  },
  {
    name: 'a parameter the grader sets',
    data: { size: '64x64', pages: { phong: [scene({ params: { size: '512x512' } })] } },
    expect: /"size" is set by the grader/,
  },
  {
    name: 'two scenes with one name',
    data: { size: '64x64', pages: { phong: [scene(), scene()] } },
    expect: /duplicate scene name "default"/,
  },
  { name: 'no points', data: { size: '64x64', pages: { phong: [scene({ points: 0 })] } }, expect: /"points" must be a number above 0/ },
  { name: 'a name unfit for a file', data: { size: '64x64', pages: { phong: [scene({ name: '../x' })] } }, expect: /needs a "name"/ },
];
for (const { name, data, expect } of BAD_SCENES) {
  test(`validateScenes refuses ${name}`, () => {
    assert.throws(
      () => validateScenes(data, 'bad.json'),
      (err) => /^scenes: bad\.json: /.test(err.message) && expect.test(err.message),
    );
  });
}

test('the public scene file covers every lesson page and validates', () => {
  const scenes = loadScenes([DEFAULT_SCENES]);
  assert.deepEqual(Object.keys(scenes.pages), ['phong', 'envMapping', 'normalMapping']);
  for (const list of Object.values(scenes.pages)) assert.ok(list.length >= 3 && list[0].name === 'default');
});

test('a hidden scene file adds scenes; clashing names and sizes are refused', () => {
  const hidden = path.join(tmp, 'hidden.json');
  fs.writeFileSync(hidden, JSON.stringify({ size: '256x256', pages: { phong: [scene({ name: 'secret', params: { mesh: 'teapot' } })] } }));
  const merged = loadScenes([DEFAULT_SCENES, hidden]);
  assert.equal(merged.pages.phong.at(-1).name, 'secret');
  fs.writeFileSync(hidden, JSON.stringify({ size: '256x256', pages: { phong: [scene()] } }));
  assert.throws(() => loadScenes([DEFAULT_SCENES, hidden]), /phong\/default is already defined/);
  fs.writeFileSync(hidden, JSON.stringify({ size: '64x64', pages: { phong: [scene({ name: 'x' })] } }));
  assert.throws(() => loadScenes([DEFAULT_SCENES, hidden]), /use one size/);
});

// [what, row, its line in grades.csv]: cells a spreadsheet would run as a formula get a leading
// quote, cells with a comma, a quote or a line break are quoted, an unknown group is empty.
const pages = (phong, envMapping, normalMapping) => ({ phong, envMapping, normalMapping });
const CSV_ROWS = [
  [
    'a plain row',
    { file: 'in/VID_practica03_Grupo01.zip', group: 1, total: 100, pages: pages(100, 100, 100), reason: '' },
    'in/VID_practica03_Grupo01.zip,1,100,100,100,100,',
  ],
  [
    'no group, a page missing',
    {
      file: 'entrega grupo 38.zip',
      group: null,
      total: 33.3,
      pages: { envMapping: 100 },
      reason: 'file name entrega grupo 38.zip is not VID_practica03_GrupoNN.zip',
    },
    'entrega grupo 38.zip,,33.3,0,100,0,file name entrega grupo 38.zip is not VID_practica03_GrupoNN.zip',
  ],
  [
    'a reason with commas and quotes',
    { file: 'a.zip', group: 2, total: 0, pages: pages(0, 0, 0), reason: 'unsafe entry name "../x", archive refused' },
    'a.zip,2,0,0,0,0,"unsafe entry name ""../x"", archive refused"',
  ],
  [
    'a formula for a file name',
    { file: '=HYPERLINK("http://x")', group: 3, total: 0, pages: pages(0, 0, 0), reason: '' },
    `"'=HYPERLINK(""http://x"")",3,0,0,0,0,`,
  ],
  [
    '+, -, @ and a tab in front',
    { file: '+1.zip', group: 4, total: 0, pages: pages(0, 0, 0), reason: '-1; @SUM(A1)' },
    "'+1.zip,4,0,0,0,0,'-1; @SUM(A1)",
  ],
  [
    'a tab and a carriage return in front',
    { file: '\tx.zip', group: 5, total: 0, pages: pages(0, 0, 0), reason: '\rx' },
    '\'\tx.zip,5,0,0,0,0,"\'\rx"',
  ],
  [
    'line breaks inside',
    { file: 'b.zip', group: 6, total: 50, pages: pages(50, 50, 50), reason: 'one\ntwo\rthree' },
    'b.zip,6,50,50,50,50,"one\ntwo\rthree"',
  ],
];
for (const [what, row, line] of CSV_ROWS) {
  test(`grades.csv: ${what}`, () => {
    assert.equal(gradesCsv([row]), `${CSV_COLUMNS.join(',')}\n${line}\n`);
  });
}
test('grades.csv without hand-ins is its header', () =>
  assert.equal(gradesCsv([]), 'file,group,total,phong,envMapping,normalMapping,reason\n'));
