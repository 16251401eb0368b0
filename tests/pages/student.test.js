// The student's loop: errors at the HTML line, reload without losing the scene, debug
// views, both languages, the screenshot button.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs/promises';
import os from 'node:os';
import path from 'node:path';
import { startLab, REPO_ROOT } from '../../infra/browser.js';
import { openPage, screenshot } from '../../infra/open-page.js';
import { expectMatchesReference, decodePng } from '../harness/compare.js';
import { madeBy } from '../harness/made-by.js';
import { innerText, clickText, download } from '../harness/page-ui.js';
import { strings } from '../../js/i18n.js';
import { KEYS, FOLDERS } from '../../js/keys.js';
import { RESEARCH_KEYS, RESEARCH_FOLDERS } from '../../research/page/keys.js';
import { RESEARCH_ENTRY } from '../../research/entry.js';
import { expectHabitHints } from '../harness/habits.js';

let lab;
let research; // the same browser, pages served with the research entry
before(async () => {
  lab = await startLab();
  research = await startLab({ browser: lab.browser, imports: RESEARCH_ENTRY });
});
after(async () => {
  await research?.close();
  await lab?.close();
});

const until = (page, fn, arg) => page.waitForFunction(fn, { timeout: 15000 }, arg);
const GOOD_LINE = '  vec3 v = normalize(-vPosition);';
const BAD_LINE = '  vec3 v = normalize(-vPositon);';
const WARNING_RGB = [0xff, 0x5a, 0x1e];

test('a shader error names its HTML line and quotes it; Reload shaders fixes it and keeps the scene', async () => {
  const original = await fs.readFile(path.join(REPO_ROOT, 'phong.html'), 'utf8');
  assert.ok(original.includes(GOOD_LINE), 'phong.html no longer has the line this test breaks');
  const badLine = original.split('\n').indexOf(GOOD_LINE) + 1;
  const copy = path.join(REPO_ROOT, '.test-shader-error.html'); // at the root: the page's paths are relative
  await fs.writeFile(copy, original.replace(GOOD_LINE, BAD_LINE));
  const camera = '-2,1.5,4';
  const opened = await openPage(lab, path.basename(copy), { camera, lang: 'en' }, { allowErrors: true });
  const { page } = opened;
  try {
    const [error] = await page.evaluate(() => window.lab.errors);
    assert.match(error, /fragment/);
    assert.match(error, new RegExp(`line ${badLine}: .*vPositon`));
    assert.ok(error.includes(`> ${badLine} | ${BAD_LINE}`), `the bad line is not quoted in:\n${error}`);
    assert.ok((await innerText(page, '.lab-error')).includes(`line ${badLine}`));
    const [structured] = await page.evaluate(() => window.lab.shaderErrors);
    assert.equal(structured.stage, 'fragment');
    assert.equal(structured.line, badLine);
    assert.match(structured.message, /vPositon/);
    const { width, height, data } = decodePng(await screenshot(page));
    const centre = (Math.floor(height / 2) * width + Math.floor(width / 2)) * 4;
    assert.deepEqual([...data.subarray(centre, centre + 3)], WARNING_RGB, 'the mesh is not in the warning colour');

    // A texture dropped by the student must survive the reload.
    await page.evaluate(async () => {
      const blob = await (await fetch('data/textures/uvgrid.png')).blob();
      await window.lab.loadFile('texture', new File([blob], 'my-grid.png', { type: 'image/png' }));
    });
    await fs.writeFile(copy, original);
    await page.keyboard.press('r');
    await until(page, () => window.lab.errors.length === 0 && !document.querySelector('.lab-error'));
    assert.deepEqual(await page.evaluate(() => window.lab.shaderErrors), []);
    await page.evaluate(() => window.lab.render());
    assert.equal(await page.evaluate(() => window.lab.uniforms.diffuseTexture.value.name), 'my-grid.png');
    assert.deepEqual(await page.evaluate(() => window.lab.state.camera), camera.split(',').map(Number));
    expectMatchesReference(await screenshot(page), 'phong/reloaded-grid', {
      made: await madeBy(lab, page),
      scene: {
        page: 'phong.html',
        params: { camera },
        note: 'a copy of phong.html opened with a shader error, uvgrid.png loaded as my-grid.png, then fixed with Reload shaders (R)',
      },
    });
  } finally {
    await opened.close();
    await fs.rm(copy, { force: true });
  }
});

test('each GLSL ES 1.00 habit GLSL ES 3.00 refuses is explained under its error, in Spanish and English', async () => {
  await expectHabitHints(lab);
});

test('a page whose own file holds a habit (an own transpose): the hint is under the error when it opens, and not also a warning', async () => {
  const original = await fs.readFile(path.join(REPO_ROOT, 'simpleTexture.html'), 'utf8');
  const own = 'mat3 transpose(mat3 m) { return m; }\nvoid main() {';
  const copy = path.join(REPO_ROOT, '.test-habit.html');
  await fs.writeFile(copy, original.replace(/(id="fragmentShader"[\s\S]*?)void main\(\) \{/, `$1${own}`));
  const opened = await openPage(lab, path.basename(copy), { lang: 'es' }, { allowErrors: true });
  try {
    const got = await opened.page.evaluate(() => ({
      hints: window.lab.shaderErrors.map((e) => e.hint),
      warnings: [...window.lab.warnings],
    }));
    assert.deepEqual(got, { hints: [{ id: 'builtinFunction', name: 'transpose', use: '' }], warnings: [] });
  } finally {
    await opened.close();
    await fs.rm(copy, { force: true });
  }
});

test('a link error (both stages compile, the program does not link) reaches lab.shaderErrors without a line', async () => {
  const opened = await openPage(lab, 'phong.html', { lang: 'en' });
  const { page } = opened;
  try {
    const result = await page.evaluate(async () => {
      const read = (type) => document.querySelector(`script[type="x-shader/${type}"]`).textContent;
      // A varying the fragment shader reads and the vertex shader never declares: each stage
      // compiles on its own; only linking the two finds the missing output.
      const fragment = read('x-fragment').replace(
        /void\s+main\s*\(\s*\)\s*\{/,
        'varying vec3 vNeverWritten;\nvoid main() {\n  if (vNeverWritten.x > 2.0) discard;',
      );
      const compiled = await window.lab.setShaders({ vertex: read('x-vertex'), fragment });
      return { compiled, shaderErrors: window.lab.shaderErrors.map((e) => ({ ...e })), errors: [...window.lab.errors] };
    });
    assert.equal(result.compiled, false);
    assert.ok(result.shaderErrors.length > 0, `no shader error for a link failure; page errors: ${result.errors}`);
    for (const e of result.shaderErrors) {
      assert.equal(e.stage, 'link');
      assert.equal(e.line, null);
    }
    assert.match(result.shaderErrors.map((e) => e.message).join('\n'), /vNeverWritten/);
    // Back to the page's own shaders: the list empties.
    assert.equal(await page.evaluate(() => window.lab.reloadShaders().then(() => window.lab.shaderErrors.length)), 0);
  } finally {
    await opened.close();
  }
});

test('lab.setShaders with draw: false and lint: false: the same compile result and the same next snapshot, no warnings looked for', async () => {
  const opened = await openPage(lab, 'phong.html', { lang: 'en' });
  try {
    const result = await opened.page.evaluate(async () => {
      const read = (type) => document.querySelector(`script[type="x-shader/${type}"]`).textContent;
      const vertex = read('x-vertex');
      // A uniform declared and never read: a lint warning, and the same pixels.
      const warned = read('x-fragment').replace(/void\s+main\s*\(\s*\)\s*\{/, 'uniform float neverRead;\nvoid main() {');
      const broken = warned.replace(/void\s+main\s*\(\s*\)\s*\{/, 'void main() {\n  undeclaredName = 1.0;');
      const run = async (fragment, options) => {
        const compiled = await window.lab.setShaders({ vertex, fragment }, options);
        const snapshot = await window.lab.snapshot();
        return { compiled, warnings: [...window.lab.warnings], errors: window.lab.shaderErrors.length, snapshot };
      };
      const quick = { draw: false, lint: false };
      return { full: await run(warned), quick: await run(warned, quick), broken: await run(broken, quick) };
    });
    assert.equal(result.full.compiled, true);
    assert.match(result.full.warnings.join('\n'), /neverRead/);
    assert.equal(result.quick.compiled, true);
    assert.deepEqual(result.quick.warnings, []);
    assert.equal(
      result.quick.snapshot,
      result.full.snapshot,
      'the snapshot after draw: false differs from the one after a full setShaders',
    );
    assert.equal(result.broken.compiled, false, 'a shader that does not compile said it compiled with draw: false');
    assert.ok(result.broken.errors > 0);
  } finally {
    await opened.close();
  }
});

test('each debug view matches its reference, without touching the lesson shader', async () => {
  const opened = await openPage(lab, 'normalMapping.html', { camera: '2,1.5,4' });
  const { page } = opened;
  try {
    const views = await page.evaluate(() => window.lab.debugViews);
    assert.deepEqual(views, ['none', 'normals', 'uvs', 'tangents', 'bitangents', 'lightVector']);
    const lesson = await page.evaluate(() => window.lab.material.fragmentShader);
    const made = await madeBy(lab, page);
    for (const view of views.slice(1)) {
      await page.evaluate((v) => window.lab.set({ debugView: v }), view);
      const scene = { page: 'normalMapping.html', params: { camera: '2,1.5,4', debugView: view } };
      expectMatchesReference(await screenshot(page), `normalMapping/debug-${view}`, { made, scene });
    }
    await page.evaluate(() => window.lab.set({ debugView: 'none' }));
    assert.equal(await page.evaluate(() => window.lab.mesh.material === window.lab.material), true);
    assert.equal(await page.evaluate(() => window.lab.material.fragmentShader), lesson);
  } finally {
    await opened.close();
  }
});

const PAGES = ['simpleTexture.html', 'phong.html', 'envMapping.html', 'normalMapping.html'];
// What a control shows: a key's label and tooltip come from its row (js/keys.js, or the research
// plugin's research/page/keys.js); buttons and folders from js/i18n.js and the folder tables.
function expectedText(lang) {
  const table = strings(lang);
  const rows = { ...KEYS, ...RESEARCH_KEYS };
  return {
    name: (key) => rows[key]?.label[lang] ?? table[key],
    tip: (key) => rows[key]?.tip[lang] ?? table[`tip_${key}`],
    folders: new Set(Object.values({ ...FOLDERS, ...RESEARCH_FOLDERS }).map((f) => f[lang])),
  };
}
for (const lang of ['es', 'en']) {
  for (const withResearch of [false, true]) {
    test(`lang=${lang}${withResearch ? ', research entry' : ''}: every label and tooltip of the panel is in that language`, async () => {
      const want = expectedText(lang);
      const other = expectedText(lang === 'es' ? 'en' : 'es');
      // A small canvas: what is read here is the panel, which does not depend on it. One tab,
      // each page loaded in it in turn.
      const params = { ui: 1, lang, size: '128x128' };
      const opened = await openPage(withResearch ? research : lab, PAGES[0], params);
      try {
        for (const pagePath of PAGES) {
          if (pagePath !== PAGES[0]) await opened.goto(pagePath, params);
          const controls = await opened.page.evaluate(() =>
            [...document.querySelectorAll('.lil-gui .lil-controller')].map((c) => ({
              key: c.dataset.key,
              name: c.querySelector('.lil-name')?.textContent.trim(),
              title: c.title,
            })),
          );
          assert.ok(controls.length >= 8, `${pagePath}: only ${controls.length} controls found`);
          assert.equal(
            controls.some((c) => c.key in RESEARCH_KEYS),
            withResearch,
            `${pagePath}: research controls only with the research entry`,
          );
          for (const { key, name, title } of controls) {
            assert.equal(name, want.name(key), `${pagePath}: label of ${key}`);
            assert.equal(title, want.tip(key), `${pagePath}: tooltip of ${key}`);
            if (want.name(key) !== other.name(key)) assert.notEqual(name, other.name(key));
          }
          const folders = await opened.page.evaluate(() =>
            [...document.querySelectorAll('.lil-gui .lil-gui > .lil-title')].map((e) => e.textContent.trim()),
          );
          for (const folder of folders) assert.ok(want.folders.has(folder), `${pagePath}: folder '${folder}'`);
          // The box of the page's language is the one shown (checkVisibility: CSSOM View).
          const tasks = await opened.page.$$eval('.lab-task', (list) =>
            list.filter((t) => t.checkVisibility()).map((t) => t.querySelector('summary')?.innerText),
          );
          assert.deepEqual(tasks, [lang === 'es' ? 'Qué hacer' : 'What to do']);
        }
      } finally {
        await opened.close();
      }
    });
  }
}

test('the screenshot button downloads the canvas as a PNG named after the page', async () => {
  const opened = await openPage(lab, 'phong.html', { ui: 1, lang: 'en' });
  const { page } = opened;
  const dir = await fs.mkdtemp(path.join(os.tmpdir(), 'shader-lab-download-'));
  try {
    const saved = await download(page, dir, () => clickText(page, 'Screenshot (PNG)'));
    assert.match(saved.name, /^phong-\d{4}-\d{2}-\d{2}-\d{2}-\d{2}-\d{2}\.png$/);
    const file = await fs.readFile(saved.file);
    assert.ok(file.equals(await screenshot(page)), 'the downloaded PNG differs from the canvas');
  } finally {
    await opened.close();
    await fs.rm(dir, { recursive: true, force: true });
  }
});
