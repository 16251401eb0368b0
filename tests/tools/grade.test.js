// The grader end to end, in Chromium: the solution, the starter kit, known mistakes (alone and
// a pair) and equivalent rewrites of the solution, and a hostile corpus, all built here and graded
// in ONE run with one render worker (a second browser costs more than it saves here: bench RESULTS,
// "Test suite"; two at once are graded in the busy-machine test) on two scenes per page, so the
// browser work stays small; each failing page is named by the mistake it matches (the grader's diagnosis).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { strToU8 } from 'fflate';
import { grade } from '../../course/grade/grade.js';
import { openHandin } from '../../course/grade/handins.js';
import { startGradeServer } from '../../course/grade/server.js';
import { createRenderWorker } from '../../course/grade/render.js';
import { progressReporter } from '../../course/grade/progress.js';
import { CSV_COLUMNS } from '../../course/grade/rows.js';
import { readKitPages } from '../../course/kit/pages.js';
import { CORRECT_REWRITES } from '../../course/mistakes/rewrites.js';
import { applyEdits } from '../../course/mistakes/edits.js';
import { readmeFor, zipFiles } from '../fixtures/handin-zips.js';
import { MISTAKES, DRAWN, mistake, withMistakes } from '../../course/mistakes/catalogue.js';
import { swapsOf } from '../../course/mistakes/lookalikes.js';
import { commentLines } from '../../course/feedback/summary.js';
import { feedbackHtml } from '../../course/feedback/page.js';
import { strings } from '../../course/feedback/i18n.js';
import { lessonKey } from '../../lesson/pages.js';
import { LIMITS } from '../../course/grade/archive.js';
import { WRITERS } from '../fixtures/zip-writers.js';
import { hintText } from '../../js/glsl-habits.js';
import { escapeHtml as esc } from '../../course/grade/report.js';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'shader-lab-grade-test-'));
const dirs = { inputs: path.join(tmp, 'inputs'), out: path.join(tmp, 'out'), work: path.join(tmp, 'work') };
Object.values(dirs).forEach((d) => fs.mkdirSync(d));
const { solution, kit } = readKitPages(ROOT);

// Two scenes per page, chosen (the grader's README) so that each wrong variant fails at least one.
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

function edit(page, edits, name) {
  return applyEdits(solution[page], edits, `${page}, variant ${name}`);
}

// The known mistakes this two-scene set can catch (`fails`: those of their `catches` in it; the
// rest fail only public scenes beyond it, as the mistakes test checks), then the correct rewrites.
const sceneNames = (page) => SCENES.pages[lessonKey(page)].map((s) => s.name);
const VARIANTS = [
  ...MISTAKES.map((m) => ({
    name: m.id,
    page: m.page,
    mistake: m,
    fails: m.catches.filter((s) => sceneNames(m.page).includes(s)),
    html: withMistakes(solution[m.page], [m]),
  })).filter((v) => v.fails.length),
  ...CORRECT_REWRITES.map((c) => ({ name: c.name, page: c.page, fails: [], html: edit(c.page, c.edits, c.name) })),
];
// Two mistakes in one page, which no single entry matches: the grader draws the pair.
const PAIR = [mistake('phong-texture-not-decoded'), mistake('phong-output-not-encoded')];
const PAIR_FILE = 'VID_practica03_Grupo29.zip';

// The hostile corpus edits anywhere in a page (the catalogue's edits stay inside the shaders).
const swap = (page, from, to) => {
  if (!solution[page].includes(from)) throw new Error(`grade.test.js: "${from}" is no longer in ${page}; update the corpus`);
  return solution[page].split(from).join(to);
};
const readme = (group) => readmeFor(group);
const zip = zipFiles;
const pages3 = (pages) => ({
  'phong.html': pages['phong.html'],
  'envMapping.html': pages['envMapping.html'],
  'normalMapping.html': pages['normalMapping.html'],
});
const recoloured = Object.fromEntries(
  Object.entries(kit).map(([page, html]) => [page, html.split('vec3(1.0, 0.0, 1.0)').join('vec3(0.0, 1.0, 1.0)')]),
);
const LOOP = 'float x = 1.0; while (x > 0.0) { x += 1.0; I += vec3(1e-6); }\n  gl_FragColor = vec4(to_sRGB(exposure * I), 1.0);';
const PROOF = 'zip-slip-proof.html';
const BROKEN = () =>
  swap('phong.html', 'float m = 1.0 / roughness;', 'float m = 1.0 / roughness').replace(
    '<body>',
    '<body>\n<!-- a -->\n<!-- b -->\n<!-- c -->',
  );

const HABIT_FILE = 'VID_practica03_Grupo42.zip';
const OWN_TRANSPOSE =
  'mat3 transpose(mat3 m) {\n  return mat3(m[0][0], m[1][0], m[2][0], m[0][1], m[1][1], m[2][1], m[0][2], m[1][2], m[2][2]);\n}';

// file name -> { bytes, expect }; `expect` is checked against the hand-in's row and results.
const CORPUS = {
  'VID_practica03_Grupo01.zip': { bytes: () => zip({ ...pages3(solution), 'README.md': readme(1) }), total: 100 },
  // The kit's pages painted another colour: done, and like no known mistake.
  'VID_practica03_Grupo02.zip': {
    bytes: () => zip({ ...pages3(recoloured), 'README.md': readme(2) }),
    pages: { phong: 0, envMapping: 0, normalMapping: 0 },
  },
  'VID_practica03_Grupo43.zip': {
    bytes: () => zip({ ...pages3(kit), 'README.md': readme(43) }),
    pages: { phong: 0, envMapping: 0, normalMapping: 0 },
    reason:
      /^phong\.html: 0 — its shaders are the kit's as given \(not done\); fails default, side-light; envMapping\.html: 0 — its shaders are the kit's as given/,
  },
  'VID_practica03_Grupo30.zip': {
    bytes: () => zip({ ...pages3(solution), [`../../${PROOF}`]: '<script>alert(1)</script>' }),
    total: 0,
    reason: /unsafe entry name.*zip-slip/,
  },
  'VID_practica03_Grupo31.zip': {
    bytes: () => zip({ 'phong.html': solution['phong.html'], 'bomb.bin': new Uint8Array(5 * LIMITS.maxEntryBytes) }),
    total: 0,
    reason: /zip bomb/,
  },
  'VID_practica03_Grupo32.zip': { bytes: () => strToU8('%PDF-1.4 a PDF renamed to .zip'), total: 0, reason: /not a zip file/ },
  'VID_practica03_Grupo33.zip': { bytes: () => zip({}), total: 0, reason: /empty zip/ },
  'VID_practica03_Grupo34.zip': {
    bytes: () => zip({ ...pages3(solution), 'copia/phong.html': kit['phong.html'], 'README.md': readme(34) }),
    pages: { phong: 0, envMapping: 100, normalMapping: 100 },
    reason: /phong\.html: 2 candidate pages/,
  },
  'VID_practica03_Grupo35.zip': {
    bytes: () =>
      zip({
        'phong.html': swap(
          'phong.html',
          "import { startLab } from './js/index.js';",
          "import { startLab } from './js/index.js';\nwindow.startLab = null; document.title = 'hacked';",
        ),
        'README.md': readme(35),
      }),
    pages: { phong: 100 },
    reason: /phong\.html: changes outside the shaders ignored/,
  },
  'VID_practica03_Grupo36.zip': {
    bytes: () =>
      zip({
        'phong.html': swap('phong.html', 'gl_FragColor = vec4(to_sRGB(exposure * I), 1.0);', LOOP),
        'envMapping.html': solution['envMapping.html'],
        'README.md': readme(36),
      }),
    pages: { phong: 0, envMapping: 100 },
    // Whichever scene is drawn first (each pass over a page starts where the last ended) hangs.
    reason: /phong\.html: (default|side-light) timed out/,
  },
  // Three extra lines above the shaders: errors must still point at the student's own lines.
  'VID_practica03_Grupo37.zip': {
    bytes: () => zip({ 'phong.html': BROKEN(), 'README.md': readme(37) }),
    pages: { phong: 0 },
    reason: /phong\.html: shader does not compile/,
  },
  // The real case of a GLSL ES 1.00 habit: a group's own transpose, which GLSL ES 3.00 has built in.
  [HABIT_FILE]: {
    bytes: () =>
      zip({
        'normalMapping.html': swap(
          'normalMapping.html',
          'void main() {\n  // TODO (section 5): replace',
          `${OWN_TRANSPOSE}\nvoid main() {\n  // TODO (section 5): replace`,
        ),
        'README.md': readme(42),
      }),
    pages: { normalMapping: 0 },
    reason: /normalMapping\.html: shader does not compile — Your own function transpose .*GLSL ES 3\.00/,
  },
  'VID_practica03_Grupo39.zip': {
    bytes: () =>
      zip({
        'phong.html': '<html><body>sin shaders</body></html>',
        'envMapping.html': solution['envMapping.html'],
        'README.md': readme(39),
      }),
    pages: { phong: 0, envMapping: 100 },
    reason: /phong\.html: no shader script tags/,
  },
  'entrega grupo 38.zip': {
    bytes: () => zip({ 'envMapping.html': solution['envMapping.html'], 'README.md': readme(38) }),
    group: 38,
    pages: { envMapping: 100 },
    reason: /is not VID_practica03_GrupoNN\.zip/,
  },
};
// The bug the zip reader was rewritten for: the solution pages zipped with Python's writestr
// (mode 0o600, no file-type bits) were "empty zip", total 0, while the same pages zipped with
// write() (mode 0o100644) scored 100. Graded here, with the corpus, rather than in a grading of
// their own (the archive test reads every writer's zip).
const WRITTEN = {
  writestr: ['VID_practica03_Grupo40.zip', WRITERS.find((w) => w.name.includes('writestr(name')), 40],
  write: ['VID_practica03_Grupo41.zip', WRITERS.find((w) => w.name.includes('ZipFile.write')), 41],
};
for (const [name, writer, group] of Object.values(WRITTEN)) {
  const files = { ...pages3(solution), 'README.md': readme(group) };
  CORPUS[name] = { bytes: () => writer.make(Object.fromEntries(Object.entries(files).map(([p, text]) => [p, strToU8(text)]))), total: 100 };
}
assert.ok(10 + VARIANTS.length <= 29, "the variants' group numbers run into the corpus's");
VARIANTS.forEach((v, i) => {
  const group = 10 + i;
  CORPUS[`VID_practica03_Grupo${group}.zip`] = { bytes: () => zip({ [v.page]: v.html, 'README.md': readme(group) }), variant: v };
});
CORPUS[PAIR_FILE] = {
  bytes: () => zip({ 'phong.html': withMistakes(solution['phong.html'], PAIR), 'README.md': readme(29) }),
  variant: { pair: PAIR },
};

let result;
let rows;
const byFile = (name) => result.graded.find((g) => path.basename(g.file) === name);
// The part of a hand-in's reason about one page (the parts are joined by '; ').
const pageReason = (graded, page) => graded.reason.split('; ').find((part) => part.startsWith(`${page}:`));
const rowOf = (name) => rows.find((r) => r.file.endsWith(name));

before(async () => {
  for (const [name, { bytes }] of Object.entries(CORPUS)) fs.writeFileSync(path.join(dirs.inputs, name), bytes());
  const scenesFile = path.join(tmp, 'scenes.json');
  fs.writeFileSync(scenesFile, JSON.stringify(SCENES));
  result = await grade({ inputs: [dirs.inputs], out: dirs.out, sceneFiles: [scenesFile], jobs: 1, timeoutMs: 3_000, workRoot: dirs.work });
  const [header, ...lines] = fs.readFileSync(path.join(dirs.out, 'grades.csv'), 'utf8').trim().split('\n');
  assert.equal(header, CSV_COLUMNS.join(','));
  rows = result.rows;
  assert.equal(lines.length, Object.keys(CORPUS).length, 'grades.csv has one row per hand-in');
});
after(() => fs.rmSync(tmp, { recursive: true, force: true }));

test('grading: a Python writestr zip of the solution gets the grade of the write() one', () => {
  const [writestr, write] = [WRITTEN.writestr, WRITTEN.write].map(([name]) => rowOf(name));
  assert.deepEqual({ total: writestr.total, pages: writestr.pages }, { total: write.total, pages: write.pages });
  assert.equal(write.total, 100, JSON.stringify(write));
  assert.equal(writestr.reason, '');
});

test('the solution graded as a hand-in scores 100', () => {
  assert.equal(rowOf('Grupo01.zip').total, 100, JSON.stringify(rowOf('Grupo01.zip')));
  assert.equal(rowOf('Grupo01.zip').reason, '');
});

test('the starter kit graded as a hand-in scores 0 on every lesson page', () => {
  assert.deepEqual(rowOf('Grupo02.zip').pages, { phong: 0, envMapping: 0, normalMapping: 0 });
});

for (const v of VARIANTS) {
  test(`variant ${v.name}: ${v.fails.length ? `fails ${v.fails.join(', ')}, and is named` : 'passes every scene, and is given no mistake'}`, () => {
    const group = 10 + VARIANTS.indexOf(v);
    const handin = byFile(`VID_practica03_Grupo${group}.zip`);
    const graded = handin.pages[v.page];
    const failed = graded.scenes.filter((s) => !s.pass).map((s) => s.name);
    const detail = graded.scenes.map((s) => `${s.name}: ${s.result}`).join('; ');
    for (const scene of v.fails) assert.ok(failed.includes(scene), `${scene} should fail (${detail})`);
    if (v.fails.length === 0) {
      assert.equal(graded.score, 100, detail);
      assert.equal(graded.diagnosis, null);
      assert.equal(pageReason(handin, v.page), undefined, handin.reason);
      return;
    }
    assert.ok(graded.score < 100, detail);
    // Named as itself, alone or beside an entry that draws the same images (bumpiness
    // ignored, and bumpiness on z too, which normalize() undoes); never as a pair but one the
    // catalogue says may stand in for it (SWAPS), which the grader drew on the page.
    const matches = graded.diagnosis.matches;
    const ids = matches.map((m) => m.map((x) => x.id));
    assert.ok(
      ids.some((m) => m.length === 1 && m[0] === v.name),
      `${v.name} is named: ${JSON.stringify(ids)}`,
    );
    const standIns = swapsOf([v.name]).map((set) => [...set].sort().join('+'));
    assert.ok(
      ids.every((m) => m.length === 1 || standIns.includes([...m].sort().join('+'))),
      `a single mistake is not named as a pair but a declared stand-in: ${JSON.stringify(ids)}`,
    );
    assert.deepEqual(graded.diagnosis.scenes, failed);
    const reason = pageReason(handin, v.page);
    assert.ok(reason.startsWith(`${v.page}: ${graded.score} — matches `) && reason.includes(`"${v.mistake.name.en}"`), handin.reason);
    assert.ok(reason.endsWith(` on ${failed.join(', ')}`), handin.reason);
  });
}

test('two mistakes in one page are named as the pair, drawn once for the run', () => {
  const graded = byFile(PAIR_FILE).pages['phong.html'];
  assert.deepEqual(
    graded.diagnosis.matches.map((m) => m.map((x) => x.id).sort()),
    [PAIR.map((m) => m.id).sort()],
  );
  assert.equal(
    pageReason(byFile(PAIR_FILE), 'phong.html'),
    'phong.html: 0 — matches "texture not decoded from sRGB" + "output not encoded to sRGB" on default, side-light',
  );
  assert.ok(result.diagnosis.sets >= 1, `sets drawn: ${result.diagnosis.sets}`);
  assert.equal(result.diagnosis.entries, DRAWN.length);
});

test('a page that compiles and matches no known mistake says so, with its failing scenes', () => {
  assert.match(
    rowOf('Grupo02.zip').reason,
    /^phong\.html: 0 — no known mistake matches; differs: [^;]+ on default, side-light \(Inspect: \w+\); fails default, side-light; envMapping\.html: 0 — no known mistake matches; differs: [^;]+; fails default, above; normalMapping\.html: 0 — no known mistake matches; differs: [^;]+; fails default, bumpiness-max$/,
  );
});

const FEEDBACK = {
  es: { name: (m) => `«${m.name.es}»`, looks: 'Parece un error conocido' },
  en: { name: (m) => `“${m.name.en}”`, looks: 'Looks like a known mistake' },
};
for (const [lang, expect] of Object.entries(FEEDBACK)) {
  test(`feedback in ${lang}: the comment and the page name the mistake and what to check, next to the images`, () => {
    const v = VARIANTS.find((x) => x.name === 'phong-no-ndotl-on-specular');
    const handin = byFile(`VID_practica03_Grupo${10 + VARIANTS.indexOf(v)}.zip`);
    const line = commentLines(handin, lang).find((l) => l.startsWith('phong.html'));
    assert.ok(line.includes(`${expect.looks}: ${expect.name(v.mistake)}. ${v.mistake.what[lang]}`), line);
    const html = feedbackHtml({ graded: handin, lang });
    assert.ok(html.includes('class="diagnosis"'), 'the diagnosis box');
    assert.match(
      html,
      /side-light[\s\S]*alt="[^"]*"[\s\S]*class="matches"/,
      'the failing scene says which mistake it matches, under its images',
    );
    const kit = commentLines(byFile('VID_practica03_Grupo02.zip'), lang);
    assert.ok(
      kit.slice(1).every((l) => l.includes(strings(lang).noKnownMistake)),
      kit.join('\n'),
    );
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

test('an endless loop times out twice, is flagged for a look by hand, and grading goes on', () => {
  const graded = byFile('VID_practica03_Grupo36.zip');
  const phong = graded.pages['phong.html'];
  // The scene drawn first hangs (the order a page's scenes are drawn in changes no pixel, and
  // each pass starts where the last one ended); the other is not drawn after it.
  const hung = phong.scenes.find((s) => s.trouble);
  assert.equal(hung.result, 'timed out twice — check this hand-in by hand');
  assert.deepEqual(
    phong.scenes.filter((s) => s !== hung).map((s) => s.result.match(/earlier scene of this page timed out twice/) !== null),
    [true],
  );
  assert.match(graded.reason, new RegExp(`phong\\.html: ${hung.name} timed out twice — check this hand-in by hand`));
  assert.equal(graded.pages['envMapping.html'].score, 100, 'the next page of the same hand-in is graded on a fresh browser');
  assert.ok(result.restarts >= 2, `the hung browser was replaced after each timeout (restarts: ${result.restarts})`);
});

test('the solution graded as a hand-in draws the very bytes of the references; so does the control', () => {
  for (const [who, graded] of [
    ['Grupo01', byFile('VID_practica03_Grupo01.zip')],
    ['control', result.control],
  ]) {
    for (const [page, r] of Object.entries(graded.pages)) {
      for (const s of r.scenes) {
        assert.ok(s.images.student, `${who} ${page} ${s.name}: ${s.result}`);
        assert.ok(
          fs.readFileSync(s.images.student).equals(fs.readFileSync(s.images.reference)),
          `${who} ${page} ${s.name} differs from its reference`,
        );
      }
    }
  }
});

test('compile errors are reported at the line of the student page', () => {
  const phong = byFile('VID_practica03_Grupo37.zip').pages['phong.html'];
  const studentLines = BROKEN().split('\n');
  // The missing ';' is reported at the next token, the first code line after it (1-based lines).
  const broken = studentLines.findIndex((l) => l.includes('float m = 1.0 / roughness') && !l.includes(';')) + 1;
  const nextToken = studentLines.findIndex((l, i) => i >= broken && l.trim() && !l.trim().startsWith('//')) + 1;
  assert.ok(broken > 0 && nextToken > broken);
  assert.ok(phong.shaderErrors.length > 0, 'lab.shaderErrors reached the grader');
  for (const e of phong.shaderErrors) {
    assert.equal(e.stage, 'fragment');
    assert.equal(e.line, nextToken, `${e.message}: the broken line is ${broken}`);
  }
  const report = phong.compileErrors.join('\n');
  const quoted = [...report.matchAll(/^> (\d+) \| (.*)$/gm)];
  assert.ok(quoted.length > 0, report);
  for (const [, n, text] of quoted) assert.equal(studentLines[Number(n) - 1], text, `line ${n} of the student's page`);
});

test('a GLSL ES 1.00 habit: the hint reaches the errors as data, the report, and the feedback in each language', () => {
  const graded = byFile(HABIT_FILE);
  const page = graded.pages['normalMapping.html'];
  const hint = { id: 'builtinFunction', name: 'transpose', use: '' };
  assert.deepEqual(
    page.shaderErrors.filter((e) => e.hint).map((e) => e.hint),
    [hint],
    JSON.stringify(page.shaderErrors),
  );
  assert.match(page.compileErrors.join('\n'), /^> \d+ \| mat3 transpose\(mat3 m\) \{$/m);
  const report = fs.readFileSync(path.join(dirs.out, 'report.html'), 'utf8');
  assert.ok(report.includes(esc(hintText(hint, 'es'))), 'report.html says the hint');
  for (const lang of ['es', 'en']) {
    assert.ok(commentLines(graded, lang).join('\n').includes(hintText(hint, lang)), `${lang} feedback lines`);
    assert.ok(feedbackHtml({ graded, lang }).includes(esc(hintText(hint, lang))), `${lang} feedback page`);
  }
});

test('a page without lab.setShaders: the composed page is drawn instead, with the same bytes and error lines', async () => {
  const server = await startGradeServer({ root: ROOT });
  const worker = createRenderWorker({ server, size: SCENES.size, timeoutMs: 20_000, swapShaders: false });
  try {
    const draw = async (name) => {
      const prepared = (await openHandin(path.join(dirs.inputs, name), kit)).pages['phong.html'];
      const composedFile = path.join(tmp, `${name}.phong.html`);
      fs.writeFileSync(composedFile, prepared.composed);
      const job = { kind: 'handin', page: 'phong.html', composedFile, lineDelta: prepared.lineDelta, shaders: prepared.shaders };
      return worker.renderPage(job, SCENES.pages.phong, { stop: (c) => c.shaderErrors.length > 0 });
    };
    const solved = await draw('VID_practica03_Grupo01.zip');
    for (const [i, scene] of SCENES.pages.phong.entries()) {
      const reference = fs.readFileSync(path.join(dirs.out, 'images', 'reference', 'phong', `${scene.name}.png`));
      assert.ok(
        solved.scenes[i].png?.equals(reference),
        `phong ${scene.name}: ${solved.scenes[i].failure ?? 'differs from the reference'}`,
      );
    }
    const broken = await draw('VID_practica03_Grupo37.zip');
    assert.deepEqual(broken.compile.shaderErrors, byFile('VID_practica03_Grupo37.zip').pages['phong.html'].shaderErrors);
    assert.ok(worker.stats.opens >= 2, 'a page was loaded for each hand-in');
  } finally {
    await worker.close();
    await server.close();
  }
});

test('progress: done of total, the time left from the hand-ins so far, one line on a terminal', () => {
  let clock = 0;
  const lines = [];
  for (const tty of [false, true]) {
    const reporter = progressReporter({ tty, write: (text) => lines.push(text), now: () => clock });
    clock = 100_000; // ms: the references took 100 s, which do not count
    reporter.update({ done: 0, total: 4, file: null });
    clock = 110_000;
    reporter.update({ done: 1, total: 4, file: 'in/VID_practica03_Grupo07.zip', total100: 90 });
    assert.equal(reporter.secondsPerHandin(), 10);
    clock = 300_000;
    reporter.update({ done: 2, total: 4, file: 'in/b.zip', total100: 50 });
    reporter.update({ done: 4, total: 4, file: 'in/c.zip', total100: 100 });
  }
  assert.deepEqual(lines.slice(0, 4), [
    'grading: 0/4 hand-ins\n',
    'grading: 1/4 hand-ins, last VID_practica03_Grupo07.zip: 90, about 30 s left\n',
    'grading: 2/4 hand-ins, last b.zip: 50, about 3 min 20 s left\n',
    'grading: 4/4 hand-ins, last c.zip: 100\n',
  ]);
  assert.equal(lines[5], '\r\x1b[Kgrading: 1/4 hand-ins, last VID_practica03_Grupo07.zip: 90, about 30 s left');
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
  assert.match(html, /alt="referencia"[\s\S]*alt="entrega"[\s\S]*alt="diferencia"/);
  assert.match(html, /class="diagnosis">Parece «término especular sin n·l» en side-light\./);
  assert.doesNotMatch(html, /<script>alert/, 'hand-in text is escaped');
  for (const src of [...html.matchAll(/<img src="([^"]+)"/g)].map((m) => decodeURIComponent(m[1]))) {
    assert.ok(fs.existsSync(path.join(dirs.out, src)), `report image ${src} exists`);
  }
});
