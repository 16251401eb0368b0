// The grader end to end (issue 4, section 3), in Chromium: the solution, the starter kit, wrong
// and equivalent variants of the solution, and a hostile corpus, all built here and graded in
// ONE run (one browser, --jobs 2) on two scenes per page, so the browser work stays small.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { zipSync, strToU8 } from 'fflate';
import { grade } from '../../course/grade/grade.js';
import { CSV_COLUMNS } from '../../course/grade/score.js';
import { readKitPages } from '../../course/kit/pages.js';
import { formatReadme } from '../../course/handin/readme.js';
import { LIMITS } from '../../course/grade/archive.js';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'shader-lab-grade-test-'));
const dirs = { inputs: path.join(tmp, 'inputs'), out: path.join(tmp, 'out'), work: path.join(tmp, 'work') };
Object.values(dirs).forEach((d) => fs.mkdirSync(d));
const { solution, kit } = readKitPages(ROOT);

// Two scenes per page, chosen (course/grade/README.md) so that each wrong variant fails at least one.
const SCENES = {
  size: '256x256',
  pages: {
    phong: [
      { name: 'default', points: 2, params: {} },
      { name: 'side-light', points: 1, params: { camera: '1.8,-1.8,0', roughness: '-3' } },
    ],
    envMapping: [
      { name: 'default', points: 2, params: {} },
      { name: 'above', points: 1, params: { camera: '1.6,1.2,1.8' } },
    ],
    normalMapping: [
      { name: 'default', points: 2, params: {} },
      { name: 'bumpiness-max', points: 1, params: { bumpiness: '4', camera: '0,0,2.5' } },
    ],
  },
};

// Each edit is [text in the solution, replacement]; a missing text fails the test loudly, so a
// change to the lesson pages cannot silently turn a variant into the solution.
const VARIANTS = [
  { name: 'phong-no-inverse-square', page: 'phong.html', fails: ['default', 'side-light'], edits: [[' * lightColors[i] * nDotL / r2;', ' * lightColors[i] * nDotL;']] },
  { name: 'phong-no-ndotl-on-specular', page: 'phong.html', fails: ['side-light'], edits: [['I += (cDiff + cSpec * pow(nDotH, m)) * lightColors[i] * nDotL / r2;', 'I += (cDiff * nDotL + cSpec * pow(nDotH, m)) * lightColors[i] / r2;']] },
  {
    name: 'phong-world-space', page: 'phong.html', fails: ['side-light'], edits: [
      ['vPosition = viewPosition.xyz;', 'vPosition = (modelMatrix * vec4(position, 1.0)).xyz;'],
      ['vNormal = normalMatrix * normal;', 'vNormal = mat3(modelMatrix) * normal;'],
      ['vec3 v = normalize(-vPosition);', 'vec3 v = normalize(cameraPosition - vPosition);'],
    ],
  },
  { name: 'env-v-reversed', page: 'envMapping.html', fails: ['default', 'above'], edits: [['vec3 v = normalize(vPosition);', 'vec3 v = normalize(-vPosition);']] },
  { name: 'env-not-mirrored', page: 'envMapping.html', fails: ['default', 'above'], edits: [['textureCube(environmentMap, vec3(-r.x, r.y, r.z))', 'textureCube(environmentMap, r)']] },
  { name: 'normal-no-green-flip', page: 'normalMapping.html', fails: ['bumpiness-max'], edits: [['nTangent.y = -nTangent.y;', '']] },
  { name: 'normal-bumpiness-ignored', page: 'normalMapping.html', fails: ['bumpiness-max'], edits: [['nTangent.xy *= bumpiness;', '']] },
  { name: 'normal-diffuse-decoded-twice', page: 'normalMapping.html', fails: ['default', 'bumpiness-max'], edits: [['from_sRGB(texture2D(diffuseTexture, vUv).rgb)', 'from_sRGB(from_sRGB(texture2D(diffuseTexture, vUv).rgb))']] },
  // Correct rewrites: the metric must not punish a different way of writing the same maths.
  {
    name: 'ok-phong-normalize', page: 'phong.html', fails: [], edits: [
      ['vec3 l = toLight * inversesqrt(r2);', 'vec3 l = normalize(toLight);'],
      ['vec3 h = halfway2 > 1e-12 ? halfway * inversesqrt(halfway2) : n;', 'vec3 h = normalize(l + v);'],
    ],
  },
  { name: 'ok-env-manual-reflect', page: 'envMapping.html', fails: [], edits: [['vec3 r = reflect(v, n);', 'vec3 r = v - 2.0 * dot(n, v) * n;']] },
  { name: 'ok-normal-columns', page: 'normalMapping.html', fails: [], edits: [['normalize(tangentToView * nTangent)', 'normalize(nTangent.x * T + nTangent.y * B + nTangent.z * N)']] },
];

function edit(page, edits, name) {
  let text = solution[page];
  for (const [from, to] of edits) {
    assert.ok(text.includes(from), `variant ${name}: "${from}" is no longer in ${page}; update this test`);
    text = text.split(from).join(to);
  }
  return text;
}

const swap = (page, from, to) => edit(page, [[from, to]], `corpus ${page}`);
const readme = (group) => strToU8(formatReadme({ group, authors: [{ name: `Autor ${group}`, hours: '6' }], decisions: 'Ninguna.', sources: 'El guion.' }));
const zip = (files) => zipSync(Object.fromEntries(Object.entries(files).map(([k, v]) => [k, typeof v === 'string' ? strToU8(v) : v])));
const pages3 = (pages) => ({ 'phong.html': pages['phong.html'], 'envMapping.html': pages['envMapping.html'], 'normalMapping.html': pages['normalMapping.html'] });
const LOOP = 'float x = 1.0; while (x > 0.0) { x += 1.0; I += vec3(1e-6); }\n  gl_FragColor = vec4(to_sRGB(exposure * I), 1.0);';
const PROOF = 'zip-slip-proof.html';
const BROKEN = () => swap('phong.html', 'float m = 1.0 / roughness;', 'float m = 1.0 / roughness').replace('<body>', '<body>\n<!-- a -->\n<!-- b -->\n<!-- c -->');

// file name -> { bytes, expect }; `expect` is checked against the hand-in's row and results.
const CORPUS = {
  'VID_practica03_Grupo01.zip': { bytes: () => zip({ ...pages3(solution), 'README.md': readme(1) }), total: 100 },
  'VID_practica03_Grupo02.zip': { bytes: () => zip({ ...pages3(kit), 'README.md': readme(2) }), pages: { phong: 0, envMapping: 0, normalMapping: 0 } },
  'VID_practica03_Grupo30.zip': { bytes: () => zip({ ...pages3(solution), [`../../${PROOF}`]: '<script>alert(1)</script>' }), total: 0, reason: /unsafe entry name.*zip-slip/ },
  'VID_practica03_Grupo31.zip': { bytes: () => zip({ 'phong.html': solution['phong.html'], 'bomb.bin': new Uint8Array(5 * LIMITS.maxEntryBytes) }), total: 0, reason: /zip bomb/ },
  'VID_practica03_Grupo32.zip': { bytes: () => strToU8('%PDF-1.4 a PDF renamed to .zip'), total: 0, reason: /not a zip file/ },
  'VID_practica03_Grupo33.zip': { bytes: () => zip({}), total: 0, reason: /empty zip/ },
  'VID_practica03_Grupo34.zip': { bytes: () => zip({ ...pages3(solution), 'copia/phong.html': kit['phong.html'], 'README.md': readme(34) }), pages: { phong: 0, envMapping: 100, normalMapping: 100 }, reason: /phong\.html: 2 candidate pages/ },
  'VID_practica03_Grupo35.zip': {
    bytes: () => zip({ 'phong.html': swap('phong.html', "import { startLab } from './js/index.js';", "import { startLab } from './js/index.js';\nwindow.startLab = null; document.title = 'hacked';"), 'README.md': readme(35) }),
    pages: { phong: 100 }, reason: /phong\.html: changes outside the shaders ignored/,
  },
  'VID_practica03_Grupo36.zip': { bytes: () => zip({ 'phong.html': swap('phong.html', 'gl_FragColor = vec4(to_sRGB(exposure * I), 1.0);', LOOP), 'envMapping.html': solution['envMapping.html'], 'README.md': readme(36) }), pages: { phong: 0, envMapping: 100 }, reason: /phong\.html: default timed out/ },
  // Three extra lines above the shaders: errors must still point at the student's own lines.
  'VID_practica03_Grupo37.zip': { bytes: () => zip({ 'phong.html': BROKEN(), 'README.md': readme(37) }), pages: { phong: 0 }, reason: /phong\.html: shader does not compile/ },
  'VID_practica03_Grupo39.zip': { bytes: () => zip({ 'phong.html': '<html><body>sin shaders</body></html>', 'envMapping.html': solution['envMapping.html'], 'README.md': readme(39) }), pages: { phong: 0, envMapping: 100 }, reason: /phong\.html: no shader script tags/ },
  'entrega grupo 38.zip': { bytes: () => zip({ 'envMapping.html': solution['envMapping.html'], 'README.md': readme(38) }), group: 38, pages: { envMapping: 100 }, reason: /is not VID_practica03_GrupoNN\.zip/ },
};
VARIANTS.forEach((v, i) => {
  const group = 10 + i;
  CORPUS[`VID_practica03_Grupo${group}.zip`] = { bytes: () => zip({ [v.page]: edit(v.page, v.edits, v.name), 'README.md': readme(group) }), variant: v };
});

let result;
let rows;
const byFile = (name) => result.graded.find((g) => path.basename(g.file) === name);
const rowOf = (name) => rows.find((r) => r.file.endsWith(name));

before(async () => {
  for (const [name, { bytes }] of Object.entries(CORPUS)) fs.writeFileSync(path.join(dirs.inputs, name), bytes());
  const scenesFile = path.join(tmp, 'scenes.json');
  fs.writeFileSync(scenesFile, JSON.stringify(SCENES));
  result = await grade({ inputs: [dirs.inputs], out: dirs.out, sceneFiles: [scenesFile], jobs: 2, timeoutMs: 15_000, workRoot: dirs.work });
  const [header, ...lines] = fs.readFileSync(path.join(dirs.out, 'grades.csv'), 'utf8').trim().split('\n');
  assert.equal(header, CSV_COLUMNS.join(','));
  rows = result.rows;
  assert.equal(lines.length, Object.keys(CORPUS).length, 'grades.csv has one row per hand-in');
});
after(() => fs.rmSync(tmp, { recursive: true, force: true }));

test('the solution graded as a hand-in scores 100', () => {
  assert.equal(rowOf('Grupo01.zip').total, 100, JSON.stringify(rowOf('Grupo01.zip')));
  assert.equal(rowOf('Grupo01.zip').reason, '');
});

test('the starter kit graded as a hand-in scores 0 on every lesson page', () => {
  assert.deepEqual(rowOf('Grupo02.zip').pages, { phong: 0, envMapping: 0, normalMapping: 0 });
});

for (const v of VARIANTS) {
  test(`variant ${v.name}: ${v.fails.length ? `fails ${v.fails.join(', ')}` : 'passes every scene'}`, () => {
    const group = 10 + VARIANTS.indexOf(v);
    const graded = byFile(`VID_practica03_Grupo${group}.zip`).pages[v.page];
    const failed = graded.scenes.filter((s) => !s.pass).map((s) => s.name);
    const detail = graded.scenes.map((s) => `${s.name}: ${s.result}`).join('; ');
    for (const scene of v.fails) assert.ok(failed.includes(scene), `${scene} should fail (${detail})`);
    if (v.fails.length === 0) assert.equal(graded.score, 100, detail);
    else assert.ok(graded.score < 100, detail);
  });
}

for (const [name, expect] of Object.entries(CORPUS).filter(([, e]) => !e.variant && (e.reason || e.group))) {
  test(`hostile or odd hand-in ${name}: its row says ${expect.reason ?? `group ${expect.group}`}`, () => {
    const row = rowOf(name);
    if (expect.reason) assert.match(row.reason, expect.reason);
    if (expect.total !== undefined) assert.equal(row.total, expect.total);
    if (expect.group) assert.equal(row.group, expect.group);
    for (const [page, score] of Object.entries(expect.pages ?? {})) assert.equal(row.pages[page], score, `${page}: ${row.reason}`);
  });
}

test('an endless loop times out that scene only; the browser is restarted and grading goes on', () => {
  const phong = byFile('VID_practica03_Grupo36.zip').pages['phong.html'];
  assert.equal(phong.scenes[0].result, 'timed out');
  assert.match(phong.scenes[1].result, /earlier scene of this page timed out/);
  assert.ok(result.restarts >= 1, 'the hung browser was replaced');
});

test('compile errors are reported at the line of the student page', () => {
  const phong = byFile('VID_practica03_Grupo37.zip').pages['phong.html'];
  const studentLines = BROKEN().split('\n');
  const report = phong.compileErrors.join('\n');
  const quoted = [...report.matchAll(/^> (\d+) \| (.*)$/gm)];
  assert.ok(quoted.length > 0, report);
  for (const [, n, text] of quoted) assert.equal(studentLines[Number(n) - 1], text, `line ${n} of the student's page`);
});

test('nothing is written outside the output folder; the work folder is removed', () => {
  assert.deepEqual(fs.readdirSync(dirs.work), [], 'the temporary work folder is gone');
  assert.deepEqual(fs.readdirSync(dirs.out).sort(), ['grades.csv', 'images', 'report.html']);
  for (const dir of [tmp, dirs.inputs, dirs.out, dirs.work, path.dirname(tmp), ROOT, path.dirname(ROOT), process.cwd()]) {
    assert.ok(!fs.existsSync(path.join(dir, PROOF)), `the zip-slip entry was written to ${dir}`);
  }
  assert.deepEqual(fs.readdirSync(dirs.inputs).sort(), Object.keys(CORPUS).sort(), 'the inputs are untouched');
});

test('report.html: a section per hand-in with the three images, readme authors and reasons', () => {
  const html = fs.readFileSync(path.join(dirs.out, 'report.html'), 'utf8');
  for (const g of result.graded) assert.ok(html.includes(`id="${g.id}"`), g.file);
  assert.match(html, /Autor 1/);
  assert.match(html, /alt="reference"[\s\S]*alt="student"[\s\S]*alt="difference"/);
  assert.doesNotMatch(html, /<script>alert/, 'hand-in text is escaped');
  for (const src of [...html.matchAll(/<img src="([^"]+)"/g)].map((m) => decodeURIComponent(m[1]))) {
    assert.ok(fs.existsSync(path.join(dirs.out, src)), `report image ${src} exists`);
  }
});
