// The hand-in page names the known mistake a failing page looks like (handin/signature.js), from
// the signatures the kit ships beside its references (course/grade/references.js
// renderReferenceSet, handin/references/mistakes.json): a kit is built here, with the leak check
// over what the render wrote, and a student's pages with one known mistake each (and one correct)
// are self-checked in Chromium, the references' own renderer.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { buildKit, KIT_NAME } from '../../course/kit/build.js';
import { renderReferenceSet, SIGNATURES } from '../../course/grade/references.js';
import { DEFAULT_SCENES } from '../../course/grade/scenes.js';
import { readKitPages } from '../../course/kit/pages.js';
import { MISTAKES, mistake, withMistakes } from '../../course/mistakes/catalogue.js';
import { replaceShaders, shaderSources } from '../../handin/shader-tags.js';
import { lessonKey } from '../../js/lessons.js';
import { startLab } from '../../infra/browser.js';
import { labContext } from '../../infra/open-page.js';
import { innerTexts } from '../harness/page-ui.js';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'shader-lab-lookalike-test-'));
const kitDir = path.join(tmp, KIT_NAME);
const { solution } = readKitPages(ROOT);
const KIT_LIMIT_BYTES = 3 * 1024 * 1024;
// page -> the mistake made in it (null: solved), and what the self-check must say of it.
const PAGES = {
  'phong.html': {
    mistake: mistake('phong-no-ndotl-on-specular'),
    says: [/Looks like a known mistake: “specular term without n·l”/, /Parece un error conocido: «término especular sin n·l»/],
  },
  'envMapping.html': { mistake: null, says: [] },
  'normalMapping.html': { mistake: mistake('normal-no-green-flip'), says: [/“green not flipped”/, /DirectX/] },
};
let lab;
let built;

before(async () => {
  built = await buildKit({
    root: ROOT,
    out: tmp,
    renderReferences: (dir) => renderReferenceSet({ root: ROOT, sceneFiles: [DEFAULT_SCENES], dir, jobs: 1 }),
  });
  lab = await startLab({ root: kitDir });
});
after(async () => {
  await lab?.close();
  fs.rmSync(tmp, { recursive: true, force: true });
});

test("the kit ships each mistake's signature on its page's public scenes, never its edits, and stays under 3 MB", () => {
  const file = JSON.parse(fs.readFileSync(path.join(kitDir, 'handin/references', SIGNATURES), 'utf8'));
  const text = JSON.stringify(file);
  const scenes = JSON.parse(fs.readFileSync(DEFAULT_SCENES, 'utf8')).pages;
  for (const m of MISTAKES) {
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
  const page = await (await labContext(lab.browser)).newPage();
  try {
    await page.goto(`${lab.baseUrl}/handin/index.html`);
    await page.waitForFunction(() => window.handin !== undefined);
    await page.evaluate(() => window.handin.ready);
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
    }
  } finally {
    await page.close();
  }
});
