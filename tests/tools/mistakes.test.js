// The catalogue of known mistakes (MISTAKES), in Chromium on the public scenes at their
// size: every entry compiles and fails at least two public scenes under the grading metric,
// among them the scenes meant to catch it (`catches`), and every correct rewrite passes them
// all; and the self-check's signatures (decodeSignatures, as the kit ships them) name each
// entry's own renders as that entry and a correct page as nothing. One page per lesson stays
// open; each candidate's shaders are swapped in with lab.setShaders and each scene drawn with
// lab.reset (as the calibration's drawAll draws them).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { startLab, REPO_ROOT } from '../../infra/browser.js';
import { openPage, pngBytes } from '../../infra/open-page.js';
import { decodePng } from '../../infra/png.js';
import { compareImages } from '../../lesson/metric.js';
import { cellDiffs, decodeSignatures, lookalikes } from '../../lesson/signature.js';
import { signatureFile } from '../../course/grade/references.js';
import { shaderSources } from '../../lesson/shader-tags.js';
import { LESSONS, lessonKey } from '../../lesson/pages.js';
import { loadScenes, DEFAULT_SCENES } from '../../course/grade/scenes.js';
import { MISTAKES, withMistakes } from '../../course/mistakes/catalogue.js';
import { CORRECT_REWRITES } from '../../course/mistakes/rewrites.js';
import { applyEdits } from '../../course/mistakes/edits.js';

const scenes = loadScenes([DEFAULT_SCENES]);
const CANDIDATES = [
  ...MISTAKES.map((m) => ({ name: m.id, page: m.page, wrong: true, catches: m.catches, html: (s) => withMistakes(s, [m]) })),
  ...CORRECT_REWRITES.map((c) => ({ name: c.name, page: c.page, wrong: false, catches: [], html: (s) => applyEdits(s, c.edits, c.name) })),
];
const results = new Map(); // name -> { compiled, scenes: { name: { pass, offShare, cells } } }
const drawnMistakes = []; // { mistake, images }, for signatureFile
const referenceImages = {}; // page -> scene -> { image }
let lab;

before(async () => {
  lab = await startLab();
  for (const page of LESSONS) {
    const list = scenes.pages[lessonKey(page)];
    const solution = fs.readFileSync(path.join(REPO_ROOT, page), 'utf8');
    const opened = await openPage(lab, page, { size: scenes.size, ui: '0', lang: 'en' });
    try {
      const draw = async () => {
        const images = {};
        for (const scene of list) images[scene.name] = decodePng(pngBytes((await opened.capture({ params: scene.params })).png));
        return images;
      };
      const references = await draw();
      referenceImages[page] = Object.fromEntries(Object.entries(references).map(([name, image]) => [name, { image }]));
      for (const c of CANDIDATES.filter((x) => x.page === page)) {
        const html = c.html(solution);
        const sources = shaderSources(html);
        const compiled = await opened.capture({
          shaders: { vertex: sources.vertexShader, fragment: sources.fragmentShader, html },
          snapshot: false,
        });
        const ok = !compiled.failure && compiled.shaderErrors.length === 0;
        const entry = { compiled: ok ? true : (compiled.failure ?? compiled.shaderErrors[0].message), scenes: {} };
        if (ok) {
          const images = await draw();
          for (const [name, image] of Object.entries(images)) {
            const { pass, offShare } = compareImages(references[name], image);
            entry.scenes[name] = { pass, offShare, cells: pass ? null : cellDiffs(references[name], image) };
          }
          if (c.wrong) drawnMistakes.push({ mistake: MISTAKES.find((m) => m.id === c.name), images });
        }
        results.set(c.name, entry);
      }
    } finally {
      await opened.close();
    }
  }
});
after(() => lab?.close());

const failing = (r) =>
  Object.entries(r.scenes)
    .filter(([, s]) => !s.pass)
    .map(([name, s]) => `${name} ${(100 * s.offShare).toFixed(2)}%`);

for (const c of CANDIDATES) {
  const among = c.catches.length ? `, ${c.catches.join(' and ')} among them` : '';
  test(`${c.wrong ? 'mistake' : 'correct rewrite'} ${c.name} (${c.page}) ${c.wrong ? `fails >= 2 public scenes${among}` : 'passes every public scene'}`, (t) => {
    const r = results.get(c.name);
    assert.equal(r.compiled, true, 'compiles');
    const fails = failing(r);
    t.diagnostic(`fails: ${fails.join(', ') || 'none'}`);
    if (!c.wrong) return assert.deepEqual(fails, []);
    assert.ok(fails.length >= 2, `fails ${fails.length} public scene(s): ${fails.join(', ')}`);
    for (const scene of c.catches) assert.equal(r.scenes[scene]?.pass, false, `${scene} is meant to catch it`);
  });
}

// Entries that draw the same images as another (bumpiness ignored, and on z too) are named together.
for (const c of CANDIDATES) {
  test(`the self-check's signatures name ${c.name} ${c.wrong ? 'as itself' : 'as nothing'}`, () => {
    const file = JSON.parse(JSON.stringify(signatureFile(drawnMistakes, referenceImages)));
    assert.ok(!JSON.stringify(file).includes('edits'), 'no edits in the signatures');
    const entries = decodeSignatures(file.pages[lessonKey(c.page)]);
    const mine = Object.entries(results.get(c.name).scenes).map(([name, s]) => ({ name, pass: s.pass, cells: s.cells }));
    const found = lookalikes({ entries, results: mine });
    if (!c.wrong) return assert.equal(found, null);
    assert.ok(
      found.some((m) => m.id === c.name),
      `named: ${found.map((m) => `${m.id} ${m.distance.toFixed(3)}`).join(', ') || 'nothing'}`,
    );
    assert.ok(
      found.every((m) => m.distance < 0.01),
      'only what draws the same images',
    );
  });
}
