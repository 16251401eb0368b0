// The starter kit and the hand-in page, in Chromium: the kit is
// built once into a temporary folder, served by a plain static server (as python3 -m
// http.server would), its pages load without errors and show the placeholder, and a student
// who solved the lab fills the hand-in page, downloads the zip, and it grades 100; last, the
// self-check names the known mistake a failing page looks like (the signature match of lookalikes), from the
// signatures the kit ships beside its references, and says nothing of a correct page.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { unzipSync, strFromU8 } from 'fflate';
import { buildKit, KIT_NAME } from '../../course/kit/build.js';
import { SIGNATURES } from '../../course/grade/references.js';
import { keptReferenceSet } from '../harness/drawn-once.js';
import { DEFAULT_SCENES } from '../../course/grade/scenes.js';
import { grade } from '../../course/grade/grade.js';
import { readKitPages } from '../../course/kit/pages.js';
import { DRAWN, mistake, withMistakes } from '../../course/mistakes/catalogue.js';
import { replaceShaders, shaderSources } from '../../lesson/shader-tags.js';
import { lessonKey } from '../../lesson/pages.js';
import { startLab } from '../../infra/browser.js';
import { openPage, screenshot, labContext, openLabPage } from '../../infra/open-page.js';
import { createSchema } from '../../js/params.js';
import { decodePng } from '../harness/compare.js';
import { innerText, innerTexts, fill, download } from '../harness/page-ui.js';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'shader-lab-kit-test-'));
const kitDir = path.join(tmp, KIT_NAME);
const LESSON_PAGES = ['phong.html', 'envMapping.html', 'normalMapping.html'];
const { solution } = readKitPages(ROOT);
const KIT_LIMIT_BYTES = 3 * 1024 * 1024;
const SCENES = JSON.parse(fs.readFileSync(DEFAULT_SCENES, 'utf8')).pages;
// page -> the mistake made in it (null: solved), and what the self-check must say of it.
const PAGES = {
  'phong.html': {
    mistake: mistake('phong-no-ndotl-on-specular'),
    says: [/Looks like a known mistake: “specular term without n·l”/],
  },
  'envMapping.html': { mistake: null, says: [] },
  'normalMapping.html': { mistake: mistake('normal-no-green-flip'), says: [/“green not flipped”/, /DirectX/] },
};
let lab;
let built;

before(async () => {
  // One render worker (npm run kit uses two, for the wall clock): the suite is CPU-bound, and a
  // second browser is a launch more for the same three pages.
  built = await buildKit({
    root: ROOT,
    out: tmp,
    renderReferences: (dir) => keptReferenceSet({ root: ROOT, sceneFiles: [DEFAULT_SCENES], dir, jobs: 1 }),
  });
  lab = await startLab({ root: kitDir });
});
after(async () => {
  await lab?.close();
  fs.rmSync(tmp, { recursive: true, force: true });
});

const walk = (dir, rel = '') =>
  fs
    .readdirSync(path.join(dir, rel), { withFileTypes: true })
    .flatMap((e) => (e.isDirectory() ? walk(dir, path.posix.join(rel, e.name)) : [path.posix.join(rel, e.name)]));

test('the kit folder and zip hold the same files, and none holds solution markers', () => {
  const files = walk(kitDir).sort();
  const entries = unzipSync(fs.readFileSync(built.zip));
  assert.deepEqual(
    Object.keys(entries)
      .map((n) => n.slice(KIT_NAME.length + 1))
      .sort(),
    files,
  );
  for (const [name, bytes] of Object.entries(entries)) {
    if (/\.(html|js|mjs|json|md|css)$/.test(name)) assert.doesNotMatch(strFromU8(bytes), /BEGIN SOLUTION|END SOLUTION/, name);
  }
  for (const needed of [
    'README.md',
    'simpleTexture.html',
    'js/lab.js',
    'data/meshes/sphere.obj',
    'handin/index.html',
    'handin/kit-manifest.json',
    'handin/references/phong/default.png',
    'node_modules/fflate/esm/browser.js',
  ]) {
    assert.ok(files.includes(needed), `the kit has ${needed}`);
  }
  // The student's tree is the repository's shipped tree: no course/, infra/ or tools/ in it.
  const top = [...new Set(files.map((f) => f.split('/')[0]))].sort();
  assert.deepEqual(top, [
    'README.md',
    'data',
    'envMapping.html',
    'handin',
    'js',
    'lesson',
    'node_modules',
    'normalMapping.html',
    'package.json',
    'phong.html',
    'simpleTexture.html',
  ]);
  assert.equal(
    fs.readFileSync(path.join(kitDir, 'simpleTexture.html'), 'utf8'),
    fs.readFileSync(path.join(ROOT, 'simpleTexture.html'), 'utf8'),
    'simpleTexture.html is complete',
  );
});

const centre = (png) => {
  const { width, height, data } = decodePng(png);
  const i = ((height >> 1) * width + (width >> 1)) * 4;
  return [data[i], data[i + 1], data[i + 2]];
};

for (const page of LESSON_PAGES) {
  test(`kit ${page} loads with no error or warning from a static server and shows the magenta placeholder`, async () => {
    const opened = await openPage(lab, page, { size: '256x256' });
    try {
      assert.deepEqual(centre(await screenshot(opened.page)), [255, 0, 255]);
      // What the kit declares is not the student's to use yet (data-given on its shader tags).
      assert.deepEqual(await opened.page.evaluate(() => window.lab.warnings), []);
    } finally {
      await opened.close();
    }
  });
}

test('kit simpleTexture.html renders like the repository one', async () => {
  const repo = await startLab({ root: ROOT, browser: lab.browser });
  try {
    const shots = [];
    for (const where of [lab, repo]) {
      const opened = await openPage(where, 'simpleTexture.html', { size: '256x256' });
      shots.push(decodePng(await screenshot(opened.page)).data);
      await opened.close();
    }
    assert.ok(Buffer.compare(shots[0], shots[1]) === 0);
  } finally {
    await repo.close();
  }
});

async function openHandinPage() {
  const page = await (await labContext(lab.browser)).newPage();
  await page.goto(`${lab.baseUrl}/handin/index.html`);
  await page.waitForFunction(() => window.handin !== undefined);
  await page.evaluate(() => window.handin.ready);
  return { page, close: () => page.close() };
}

const problemsText = (page) => innerText(page, '#problems');

test('the hand-in page refuses to build with empty fields, saying what to fill in', async () => {
  const { page, close } = await openHandinPage();
  try {
    await page.click('#build');
    await page.waitForSelector('#problems li', { timeout: 120_000 });
    const text = await problemsText(page);
    for (const expected of [
      /Falta el número de grupo/,
      /group number is missing/,
      /At least one author/,
      /Design decisions are missing/,
      /Sources consulted are missing/,
    ]) {
      assert.match(text, expected);
    }
  } finally {
    await close();
  }
});

async function fillForm(page, group) {
  await fill(page, '#group', String(group));
  await fill(page, '.author-name', 'Ana García', 0);
  await fill(page, '.author-hours', '12,5', 0);
  await fill(page, '.author-name', 'Luis Pérez', 1);
  await fill(page, '.author-hours', '10', 1);
  await fill(page, '#decisions', 'Normal nula: se usa la de la cara.');
  await fill(page, '#sources', 'Solo el guion y la documentación de la API.');
}

test('a shader that does not compile: the page shows its HTML line and refuses the zip', async () => {
  const file = path.join(kitDir, 'phong.html');
  const kitPhong = fs.readFileSync(file, 'utf8');
  fs.writeFileSync(file, kitPhong.replace('vec3 I = vec3(1.0, 0.0, 1.0) / exposure;', 'vec3 I = vec3(1.0, 0.0, 1.0) / exposure'));
  const { page, close } = await openHandinPage();
  try {
    await fillForm(page, 7);
    await page.click('#build');
    await page.waitForSelector('#problems li', { timeout: 120_000 });
    assert.match(await problemsText(page), /phong\.html: the shader does not compile/);
    assert.match(await innerText(page, '#page-phong pre.error'), /line \d+:/);
  } finally {
    await close();
    fs.writeFileSync(file, kitPhong);
  }
});

test('a solved kit: the self-check matches the references, the zip downloads and grades 100', async () => {
  // What a student who solved the lab has: the kit pages with the solution's shaders.
  for (const page of LESSON_PAGES) {
    const file = path.join(kitDir, page);
    fs.writeFileSync(file, replaceShaders(fs.readFileSync(file, 'utf8'), shaderSources(solution[page])));
  }
  const { page, close } = await openHandinPage();
  let zipFile;
  try {
    await page.click('#check');
    await page.waitForFunction(
      (n) => document.querySelectorAll('.scene figcaption').length === n && !document.querySelector('#status li'),
      { timeout: 240_000 },
      Object.values(JSON.parse(fs.readFileSync(DEFAULT_SCENES, 'utf8')).pages).flat().length,
    );
    const verdicts = await innerTexts(page, '.scene figcaption');
    assert.ok(
      verdicts.every((v) => /matches/.test(v)),
      verdicts.join('\n'),
    );
    await fillForm(page, 7);
    const saved = await download(page, path.join(tmp, 'downloads'), () => page.click('#build'), { timeout: 120_000 });
    assert.equal(saved.name, 'VID_practica03_Grupo07.zip');
    zipFile = saved.file;
  } finally {
    await close();
  }
  const entries = unzipSync(fs.readFileSync(zipFile));
  assert.deepEqual(Object.keys(entries).sort(), ['README.md', 'envMapping.html', 'normalMapping.html', 'phong.html']);
  assert.match(strFromU8(entries['README.md']), /- Ana García: 12\.5 h/);
  const scenes = path.join(tmp, 'scenes.json');
  const one = (name, params = {}) => [{ name, points: 1, params }];
  fs.writeFileSync(
    scenes,
    JSON.stringify({ size: '256x256', pages: { phong: one('default'), envMapping: one('default'), normalMapping: one('default') } }),
  );
  // One hand-in: one render worker (a second would only open pages of its own).
  const { rows } = await grade({ inputs: [zipFile], out: path.join(tmp, 'grading'), sceneFiles: [scenes], jobs: 1 });
  assert.equal(rows[0].total, 100, rows[0].reason);
  assert.equal(rows[0].group, 7);
});

test("the kit ships each mistake's signature on its page's public scenes, never its edits, and stays under 3 MB", () => {
  const file = JSON.parse(fs.readFileSync(path.join(kitDir, 'handin/references', SIGNATURES), 'utf8'));
  const text = JSON.stringify(file);
  const scenes = JSON.parse(fs.readFileSync(DEFAULT_SCENES, 'utf8')).pages;
  // Every entry a diagnosis draws (those no public scene shows have nothing to sign).
  for (const m of DRAWN) {
    const entry = file.pages[lessonKey(m.page)].find((e) => e.id === m.id);
    assert.ok(entry, `${m.id} has a signature`);
    assert.deepEqual(Object.keys(entry.scenes).sort(), scenes[lessonKey(m.page)].map((s) => s.name).sort());
    for (const [, to] of m.edits) if (to.trim().length > 8) assert.ok(!text.includes(to.trim()), `${m.id}: its code is not shipped`);
  }
  const size = fs.statSync(built.zip).size;
  assert.ok(size < KIT_LIMIT_BYTES, `the kit zip is ${size} bytes`);
});

test('the self-check names the known mistake a failing page looks like, and says nothing of a correct one', async () => {
  for (const [page, { mistake: m }] of Object.entries(PAGES)) {
    const file = path.join(kitDir, page);
    fs.writeFileSync(
      file,
      replaceShaders(fs.readFileSync(file, 'utf8'), shaderSources(m ? withMistakes(solution[page], [m]) : solution[page])),
    );
  }
  const { page, close } = await openHandinPage();
  try {
    await page.click('#check');
    const count = Object.values(JSON.parse(fs.readFileSync(DEFAULT_SCENES, 'utf8')).pages).flat().length;
    await page.waitForFunction(
      (n) => document.querySelectorAll('.scene figcaption').length === n && !document.querySelector('#status li'),
      { timeout: 240_000 },
      count,
    );
    for (const [name, { says }] of Object.entries(PAGES)) {
      const text = (await innerTexts(page, `#page-${lessonKey(name)} .lookalike`)).join('\n');
      if (!says.length) assert.equal(text, '', `${name} is correct: nothing is said`);
      for (const expected of says) assert.match(text, expected, name);
      // One summary line per page, failing scenes first, each a link to the student's own page
      // with the scene, which opened has that state (in the browser's language, English here).
      const line = await page.$$eval('#check-summary li', (list, n) => list.find((li) => li.textContent.startsWith(n))?.textContent, name);
      assert.match(line, says.length ? /✗ fails \d+ of \d+ scenes: .* — looks like/ : /✓ passes all \d+ scenes/, name);
      const links = await page.$$eval(`#page-${lessonKey(name)} .scene.bad a.open`, (list) => list.map((a) => a.href));
      const failing = await page.$$eval(`#page-${lessonKey(name)} .scene.bad`, (list) => list.length);
      assert.equal(links.length, failing, `${name}: a link per failing scene`);
      assert.equal(
        await page.$$eval(`#page-${lessonKey(name)} .scene.good img`, (list) => list.length),
        2 * (SCENES[lessonKey(name)].length - failing),
        'no difference image for a passing scene',
      );
      if (links.length) {
        const tab = await openLabPage(lab.browser, links[0]);
        try {
          const state = await tab.page.evaluate(() => window.lab.state);
          for (const [key, value] of new URL(links[0]).searchParams)
            assert.deepEqual(state[key], createSchema().read(key, value), `${links[0]}: ${key}`);
        } finally {
          await tab.close();
        }
      }
    }
    assert.match(await innerText(page, '#renderer'), /SwiftShader/, 'the renderer, said once');
  } finally {
    await close();
  }
});
