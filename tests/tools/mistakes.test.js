// The catalogue of known mistakes (MISTAKES), in Chromium on the public scenes at their
// size: every entry compiles and fails at least two public scenes under the grading metric,
// among them the scenes meant to catch it (`catches`), or draws what the catalogue says it cannot
// be told from (INDISTINCT); every correct rewrite passes them all; the diagnosis (explainPage)
// names sampled entries and combinations as themselves; and the self-check's signatures, the file
// the kit ships (the kit builder's, drawn once for the test files that build a kit), name each
// entry's own renders as that entry alone (or the entry it draws the same as, INDISTINCT), and a
// correct page as nothing. The entries the kit builder drew are checked on its renders, which a
// lab page draws to the same bytes; the rest on one page per lesson that stays open (drawer).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { REPO_ROOT, startLab } from '../../infra/browser.js';
import { compareImages } from '../../lesson/metric.js';
import { checkedScene, decodeSignatures } from '../../lesson/signature.js';
import { lookalikes, namedIds } from '../../lesson/lookalike-search.js';
import { judgeNaming } from '../../course/grade/calibration-naming.js';
import { SIGNATURES } from '../../course/kit/self-check.js';
import { keptSelfCheck } from '../harness/drawn-once.js';
import { decodePng } from '../../infra/png.js';
import { LESSONS, lessonKey } from '../../lesson/pages.js';
import { loadScenes, DEFAULT_SCENES } from '../../course/grade/scenes.js';
import { MISTAKES, DRAWN, INDISTINCT, EQUIVALENT, mistake } from '../../course/mistakes/catalogue.js';
import { explainPage } from '../../course/grade/explain.js';
import { pixelMap } from '../../course/grade/pixel-map.js';
import { drawer } from '../../research/bench/draw-catalogue.js';
import { sampleCombinations, judge } from '../../research/bench/diagnosis.js';
import { CORRECT_REWRITES } from '../../course/mistakes/rewrites.js';
import { applyEdits } from '../../course/mistakes/edits.js';

const scenes = loadScenes([DEFAULT_SCENES]);
const CANDIDATES = [
  ...MISTAKES.map((m) => ({ name: m.id, page: m.page, wrong: true, catches: m.catches, mistake: m })),
  ...CORRECT_REWRITES.map((c) => ({ name: c.name, page: c.page, wrong: false, catches: [], edits: c.edits })),
];
const results = new Map(); // name -> { compiled, images, scenes: { name: { pass, offShare, cells } } }
const drawers = {}; // page -> research/bench/draw-catalogue.js drawer, for the combinations
const selfCheck = fs.mkdtempSync(path.join(os.tmpdir(), 'shader-lab-mistakes-test-'));
let signatures = null; // the kit's signatures file
let lab;

before(async () => {
  // Started first: drawn meanwhile by its own browsers, or copied (or waited for) when another file drew it.
  const kept = keptSelfCheck({ root: REPO_ROOT, sceneFiles: [DEFAULT_SCENES], dir: selfCheck, jobs: 1 });
  kept.catch(() => {}); // awaited below, once the pages are open
  lab = await startLab();
  for (const page of LESSONS) drawers[page] = await drawer(lab, page, scenes);
  const { drawings } = await kept;
  signatures = JSON.parse(fs.readFileSync(path.join(selfCheck, SIGNATURES), 'utf8'));
  for (const page of LESSONS) {
    const d = drawers[page];
    const names = scenes.pages[lessonKey(page)].map((s) => s.name);
    for (const c of CANDIDATES.filter((x) => x.page === page)) {
      // An entry the kit builder drew is checked on its renders there, the ones its signatures come
      // from (a lab page draws the same bytes: tested below); the others are drawn on the lab page.
      const pngs = c.wrong ? drawings.find(c.name, names) : null;
      const drawn = pngs
        ? { compiled: true, images: Object.fromEntries(names.map((n, i) => [n, decodePng(pngs[i])])) }
        : await d.draw(c.wrong ? [c.mistake] : applyEdits(d.solution, c.edits, c.name));
      const entry = { compiled: drawn.compiled, images: drawn.images, kept: Boolean(pngs), scenes: {} };
      for (const [name, image] of Object.entries(drawn.images ?? {})) {
        const { pass, offShare } = compareImages(d.references[name], image);
        entry.scenes[name] = { offShare, ...checkedScene(name, pass, d.references[name], image) };
      }
      results.set(c.name, entry);
    }
  }
});
after(async () => {
  for (const d of Object.values(drawers)) await d.close();
  await lab?.close();
  fs.rmSync(selfCheck, { recursive: true, force: true });
});

const failing = (r) =>
  Object.entries(r.scenes)
    .filter(([, s]) => !s.pass)
    .map(([name, s]) => `${name} ${(100 * s.offShare).toFixed(2)}%`);

for (const c of CANDIDATES) {
  const among = c.catches.length ? `, ${c.catches.join(' and ')} among them` : '';
  const indistinct = INDISTINCT[c.name];
  const claim = !c.wrong
    ? 'passes every public scene'
    : indistinct?.unseen
      ? 'passes every public scene, as the catalogue says'
      : indistinct?.same
        ? `draws the images of ${indistinct.same}, as the catalogue says`
        : `fails >= 2 public scenes${among}`;
  test(`${c.wrong ? 'mistake' : 'correct rewrite'} ${c.name} (${c.page}) ${claim}`, (t) => {
    const r = results.get(c.name);
    assert.equal(r.compiled, true, 'compiles');
    const fails = failing(r);
    t.diagnostic(`fails: ${fails.join(', ') || 'none'}`);
    if (!c.wrong || indistinct?.unseen) return assert.deepEqual(fails, []);
    if (indistinct?.same) {
      const other = results.get(indistinct.same).images;
      for (const [name, image] of Object.entries(r.images))
        assert.ok(compareImages(other[name], image).pass, `${name} differs from ${indistinct.same}`);
      return;
    }
    assert.ok(fails.length >= 2, `fails ${fails.length} public scene(s): ${fails.join(', ')}`);
    for (const scene of c.catches) assert.equal(r.scenes[scene]?.pass, false, `${scene} is meant to catch it`);
  });
}

// What the entries above were checked on, the kit builder's renders (its render workers, the
// solution page with the entry's shaders swapped in), is what a lab page draws, byte for byte: the
// references, and an entry of each lesson drawn here again.
for (const page of LESSONS.filter((p) => DRAWN.some((m) => m.page === p))) {
  test(`a lab page draws the kit builder's references and renders of ${page} to the byte`, async () => {
    const d = drawers[page];
    for (const [name, image] of Object.entries(d.references)) {
      const built = decodePng(fs.readFileSync(path.join(selfCheck, lessonKey(page), `${name}.png`)));
      assert.ok(built.data.equals(image.data), `reference ${name}`);
    }
    const entry = DRAWN.find((m) => m.page === page && results.get(m.id)?.kept);
    assert.ok(entry, `the kit builder recorded the renders of ${page}'s entries`);
    const { images } = await d.draw([entry]);
    for (const [name, image] of Object.entries(images))
      assert.ok(results.get(entry.id).images[name].data.equals(image.data), `${entry.id} ${name}`);
  });
}

// The diagnosis (explainPage) on the catalogue: a sample of entries alone and of
// combinations of two to four (seeded, sampleCombinations; npm run bench:diagnosis
// measures them all), each drawn as a student's page and explained against the catalogue.
const SAMPLE = { singles: 2, combos: 1 }; // per page
for (const page of LESSONS.filter((p) => DRAWN.some((m) => m.page === p))) {
  test(`the diagnosis names sampled entries and combinations of ${page} as themselves (or a part, or nothing), and nothing wrong`, async (t) => {
    const d = drawers[page];
    const singles = DRAWN.filter((m) => m.page === page).map((entry) => {
      const r = results.get(entry.id);
      const fails = new Set(
        Object.entries(r.scenes)
          .filter(([, s]) => !s.pass)
          .map(([n]) => n),
      );
      return { entry, images: r.images, fails };
    });
    const visible = singles.filter((s) => s.fails.size && !INDISTINCT[s.entry.id]?.same);
    const cache = new Map();
    const drawSet = async (set) => {
      const key = set
        .map((m) => m.id)
        .sort()
        .join('+');
      if (!cache.has(key)) cache.set(key, (await d.draw(set)).images);
      return cache.get(key);
    };
    const truths = [
      ...visible.filter((_, i) => i % Math.ceil(visible.length / SAMPLE.singles) === 0).map((s) => [s.entry]),
      ...sampleCombinations(
        visible.map((s) => s.entry),
        SAMPLE.combos,
        7,
      ),
    ];
    for (const truth of truths) {
      const student = await drawSet(truth);
      const failing = new Set(Object.keys(student).filter((n) => !compareImages(d.references[n], student[n]).pass));
      const found = await explainPage({ reference: d.references, student, failing, singles, drawSet });
      const verdict = judge(found, truth);
      t.diagnostic(`${truth.map((m) => m.id).join(' + ')}: ${found.verdict} ${found.set.map((m) => m.id).join(' + ')}`);
      assert.notEqual(verdict, 'wrong', `${truth.map((m) => m.id).join(' + ')} named ${found.set.map((m) => m.id).join(' + ')}`);
      // An entry alone is named as itself; a combination as itself, in part with "something else
      // differs too" where one member hides another, or not at all where a part's members do not
      // each show on two scenes (a wrong name is worse than none; npm run bench:diagnosis counts how often).
      const allowed = truth.length === 1 ? ['right', 'same render'] : ['right', 'same render', 'part', 'none'];
      assert.ok(
        allowed.includes(verdict),
        `${truth.map((m) => m.id).join(' + ')}: ${found.verdict} ${found.set.map((m) => m.id).join(' + ')}`,
      );
    }
  });
}

// A mistake the catalogue says another hides: made with it, the page draws what that one draws alone.
for (const [id, { hiddenBy, why }] of Object.entries(INDISTINCT).filter(([, v]) => v.hiddenBy)) {
  test(`${id} beside ${hiddenBy} draws what ${hiddenBy} draws alone (${why})`, async () => {
    const m = MISTAKES.find((x) => x.id === id);
    const both = (await drawers[m.page].draw([m, MISTAKES.find((x) => x.id === hiddenBy)])).images;
    const alone = results.get(hiddenBy).images;
    for (const [name, image] of Object.entries(both)) assert.ok(compareImages(alone[name], image).pass, name);
  });
}

// A set the catalogue declares draws what an entry draws: beside `with`, on every public scene;
// without it some scene tells them apart (else `with` would be a needless condition).
for (const { id, set, with: beside, why } of EQUIVALENT) {
  test(`${id} draws what ${set.join(' + ')} draw beside ${beside.join(' + ')}, and not without (${why})`, async () => {
    const d = drawers[mistake(id).page];
    const draw = async (ids) => (await d.draw(ids.map(mistake))).images;
    const [one, other] = [await draw([id, ...beside]), await draw([...set, ...beside])];
    for (const [name, image] of Object.entries(one)) assert.ok(compareImages(image, other[name]).pass, name);
    const [alone, otherAlone] = [results.get(id).images, await draw(set)];
    assert.ok(
      Object.keys(alone).some((name) => !compareImages(alone[name], otherAlone[name]).pass),
      'the sets draw the same without `with` too',
    );
  });
}

// An output mistake's renders are a function of the solution's, pixel by pixel (pixelMap), which
// is how the search predicts it with another entry; a mistake of the lighting is not.
test('the output mistakes are pixel maps of the solution, the lighting mistakes are not', () => {
  for (const [page, prefix] of [
    ['phong.html', 'phong'],
    ['normalMapping.html', 'normal'],
  ]) {
    const reference = drawers[page].references;
    for (const id of ['output-not-encoded', 'no-exposure']) assert.ok(pixelMap(results.get(`${prefix}-${id}`).images, reference), id);
    for (const id of ['no-ndotl-on-specular', 'texture-not-decoded', 'no-green-flip'].filter((i) => results.has(`${prefix}-${i}`)))
      assert.equal(pixelMap(results.get(`${prefix}-${id}`).images, reference), null, id);
  }
});

// Output alpha 0 reads back black and hides every other mistake; the page drawn again with alpha
// read as 1 (lab.snapshot({ opaque })) shows them, and both are named.
test('a page writing alpha 0 is named that and the mistakes its colour shows', async () => {
  const page = 'normalMapping.html';
  const d = drawers[page];
  const truth = ['normal-output-alpha-zero', 'normal-no-ndotl-on-specular'].map((id) => MISTAKES.find((m) => m.id === id));
  const singles = DRAWN.filter((m) => m.page === page).map((entry) => ({ entry, images: results.get(entry.id).images }));
  const student = (await d.draw(truth)).images;
  const failing = new Set(Object.keys(student).filter((n) => !compareImages(d.references[n], student[n]).pass));
  const found = await explainPage({
    reference: d.references,
    student,
    failing,
    singles,
    drawSet: async (set) => (await d.draw(set)).images,
    opaque: async () => (await d.draw(truth, { opaque: true })).images,
  });
  assert.deepEqual(
    { verdict: found.verdict, set: found.set.map((m) => m.id).sort() },
    { verdict: 'explained', set: truth.map((m) => m.id).sort() },
  );
});

// Entries that draw the same images as another (bumpiness ignored, and on z too) are named as either.
for (const c of CANDIDATES) {
  test(`the self-check's signatures name ${c.name} ${c.wrong ? 'as itself' : 'as nothing'}`, () => {
    const file = signatures;
    assert.ok(!JSON.stringify(file).includes('edits'), 'no edits in the signatures');
    const entries = decodeSignatures(file.pages[lessonKey(c.page)]);
    const mine = Object.values(results.get(c.name).scenes);
    const found = lookalikes({ entries, results: mine });
    if (!c.wrong || INDISTINCT[c.name]?.unseen) return assert.equal(found, null);
    const named = namedIds(found);
    assert.equal(judgeNaming(named, [c.name]), 'right', `named: ${named.map((g) => g.join(' or ')).join(' + ') || 'nothing'}`);
  });
}
