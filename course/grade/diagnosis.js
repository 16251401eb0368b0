// Naming the mistake of a failing page (course/grade/README.md, "Diagnosis"): every entry of the
// catalogue of known mistakes (course/mistakes/) is drawn once per grading run on every grading
// scene of its page, by the render workers and on the pages the hand-ins are drawn on: when a page
// of its lesson first fails (a class that passes draws none), or all at once for the kit's
// signatures (render()). A page that fails is compared, on its failing scenes, with each entry that fails
// exactly those scenes; an entry whose renders match the student's within the grading metric is
// named. Only when none does, pairs of entries are drawn (each pair once per run, cached) and
// compared the same way. A page that passes every scene is never compared: a correct page is never
// given a mistake.
import fs from 'node:fs';
import path from 'node:path';
import { lessonKey } from '../../lesson/pages.js';
import { compareImages } from '../../lesson/metric.js';
import { replaceShaders, shaderSources } from '../../lesson/shader-tags.js';
import { compiles } from '../../lesson/capture.js';
import { decodePng } from '../../infra/png.js';
import { MISTAKES, withMistakes, canPair } from '../mistakes/catalogue.js';
import { runWorkers } from './render.js';

// Pairs drawn at most for one failing page, the likeliest first (predicted below).
const MAX_PAIRS = 4;

// How far the student's renders are from a pair's, predicted without drawing it: each mistake's
// change to the reference added to the other's, per channel (exact for changes that do not
// overlap), as the mean absolute difference over `failing`.
function predictedDistance(a, b, reference, failing, images) {
  let sum = 0;
  for (const name of failing) {
    const [ra, rb, rr, rs] = [a.images[name].data, b.images[name].data, reference[name].image.data, images[name].data];
    for (let i = 0; i < rr.length; i++) {
      if ((i & 3) === 3) continue;
      const predicted = Math.min(255, Math.max(0, ra[i] + rb[i] - rr[i]));
      sum += Math.abs(predicted - rs[i]);
    }
  }
  return sum;
}

const sameSet = (a, b) => a.size === b.size && [...a].every((x) => b.has(x));
const isSubset = (a, b) => [...a].every((x) => b.has(x));

/**
 * createDiagnosis({ solution, kit, scenes, references, lessons, work, kitUrl }) -> { render(workers),
 * drawn(), diagnose({ page, scenes, images, worker }), stats: { entries, pairs, entryRenders,
 * pairRenders, renderSeconds (the catalogue's drawing, wall clock) } }. `kitUrl(page)` is the page
 * a hand-in is drawn on; `references` grade()'s ({ page: { scene: { image } } }); `work` a folder
 * for composed pages.
 */
export function createDiagnosis({ solution, kit, scenes, references, lessons, work, kitUrl }) {
  const dir = path.join(work, 'mistakes');
  const drawn = new Map(); // 'id' or 'id+id' -> Promise of { fails: Set, images: { scene: image } } | null
  const stats = { entries: 0, pairs: 0, entryRenders: 0, pairRenders: 0, renderSeconds: 0 };

  // Draws `entries` (one mistake or a pair) made together on every scene of their page.
  async function draw(worker, entries) {
    const page = entries[0].page;
    const html = withMistakes(solution[page], entries);
    const sources = shaderSources(html);
    const composedFile = path.join(dir, `${entries.map((m) => m.id).join('+')}.html`);
    fs.mkdirSync(dir, { recursive: true });
    fs.writeFileSync(composedFile, replaceShaders(kit[page], sources));
    const list = scenes.pages[lessonKey(page)];
    const job = {
      kind: 'handin',
      page,
      kitUrl: kitUrl(page),
      shaders: { vertex: sources.vertexShader, fragment: sources.fragmentShader },
      html,
      composedFile,
      lineDelta: { vertex: 0, fragment: 0 },
    };
    const rendered = await worker.renderPage(job, list, {
      stop: (c) => !compiles(c) || Boolean(c.failure),
    });
    stats[entries.length === 1 ? 'entryRenders' : 'pairRenders'] += rendered.scenes.filter(Boolean).length;
    if (!rendered.compile || rendered.scenes.length < list.length || rendered.scenes.some((s) => !s?.png)) return null;
    const images = {};
    const fails = new Set();
    for (const [i, scene] of list.entries()) {
      images[scene.name] = decodePng(rendered.scenes[i].png);
      if (!compareImages(references[page][scene.name].image, images[scene.name]).pass) fails.add(scene.name);
    }
    return { fails, images };
  }

  // One entry's drawing, started on `worker` the first time it is asked for.
  function single(m, worker) {
    if (!drawn.has(m.id)) {
      stats.entries++;
      const started = Date.now();
      drawn.set(
        m.id,
        draw(worker, [m]).finally(() => {
          stats.renderSeconds += (Date.now() - started) / 1000;
        }),
      );
    }
    return drawn.get(m.id);
  }
  const entriesOf = (page) => MISTAKES.filter((m) => m.page === page);

  function pairOf(worker, a, b) {
    const key = [a.id, b.id].sort().join('+');
    if (!drawn.has(key)) {
      stats.pairs++;
      drawn.set(key, draw(worker, [a, b]));
    }
    return drawn.get(key);
  }

  // Whether `candidate` (drawn) explains the student's page: it fails exactly `failing` and its
  // images match the student's there. Resolves to the summed off-share (closeness) or null.
  function matches(candidate, failing, images) {
    if (!candidate || !sameSet(candidate.fails, failing)) return null;
    let distance = 0;
    for (const name of failing) {
      const c = compareImages(candidate.images[name], images[name]);
      if (!c.pass) return null;
      distance += c.offShare;
    }
    return distance;
  }

  return {
    stats,
    /** Draws every entry of the catalogue on the lessons graded, spread over `workers`. */
    async render(workers) {
      const list = MISTAKES.filter((m) => lessons.includes(m.page));
      await runWorkers(list, workers, (m, _, worker) => single(m, worker));
    },
    /** After render(): [{ mistake, fails: Set, images: { scene: image } }] of the entries that drew (the kit's signatures). */
    async drawn() {
      const list = MISTAKES.filter((m) => drawn.has(m.id));
      const results = await Promise.all(list.map((m) => drawn.get(m.id)));
      return list.map((mistake, i) => ({ mistake, ...results[i] })).filter((d) => d.images);
    },
    /**
     * The diagnosis of one graded page, or null when there is none to make (it passes, does not
     * compile, or a scene was not compared): { scenes: failing scene names, matches: [[{ id, name,
     * what, inspect }, ...]] }, each match one mistake or a pair, closest first; no match is `matches: []`.
     * `scenes` are page-grade.js's results, `images` the student's decoded renders by scene name.
     */
    async diagnose({ page, scenes: results, images, worker }) {
      if (results.every((s) => s.pass) || results.some((s) => !s.pass && !images[s.name])) return null;
      const failing = new Set(results.filter((s) => !s.pass).map((s) => s.name));
      const found = [];
      const entries = entriesOf(page);
      for (const m of entries) {
        const distance = matches(await single(m, worker), failing, images);
        if (distance !== null) found.push({ entries: [m], distance });
      }
      if (!found.length) {
        // Pairs whose halves each fail only where the student fails (a pair rarely passes a
        // scene either half fails), the closest predicted first.
        const pairs = [];
        for (const [i, a] of entries.entries()) {
          for (const b of entries.slice(i + 1)) {
            const [da, db] = [await single(a, worker), await single(b, worker)];
            if (!da || !db || !da.fails.size || !db.fails.size || !canPair(a, b)) continue;
            if (!isSubset(da.fails, failing) || !isSubset(db.fails, failing)) continue;
            pairs.push({ a, b, predicted: predictedDistance(da, db, references[page], failing, images) });
          }
        }
        pairs.sort((x, y) => x.predicted - y.predicted);
        for (const { a, b } of pairs.slice(0, MAX_PAIRS)) {
          const distance = matches(await pairOf(worker, a, b), failing, images);
          if (distance !== null) found.push({ entries: [a, b], distance });
        }
      }
      found.sort((x, y) => x.distance - y.distance);
      return {
        scenes: results.filter((s) => !s.pass).map((s) => s.name),
        matches: found.map((f) => f.entries.map(({ id, name, what, inspect }) => ({ id, name, what, inspect }))),
      };
    },
  };
}
