// What a grading run's diagnosis draws, each drawing made at most once a run (the grader's README,
// "Diagnosis"): the catalogue's entries, every scene of their page, drawn when a page of its lesson
// first fails, shared out between the workers that need it at once; the sets of entries the
// search asks for, scene by scene, each drawing stopping at the first scene that rules it out and
// going on from there if a later page asks for it; and a student's page drawn again with every
// alpha read as 1. A grading run that can be started again records each drawing as it is made
// whole (openDrawings), so the run started again after a cut takes them instead of drawing the
// catalogue once more. A drawing that fails twice is never cached as one that cannot be made: the
// page is told its search could not be made (DiagnosisTrouble), and the next page asking draws it again.
import fs from 'node:fs';
import path from 'node:path';
import { lessonKey } from '../../lesson/pages.js';
import { compareImages } from '../../lesson/metric.js';
import { replaceShaders, shaderSources } from '../../lesson/shader-tags.js';
import { decodePng } from '../../infra/png.js';
import { DRAWN, withMistakes } from '../mistakes/catalogue.js';
import { drawHandin, handinJob } from './render-jobs.js';

const keyOf = (entries) =>
  entries
    .map((m) => m.id)
    .sort()
    .join('+');

/** A drawing of the catalogue that failed twice (timed out on a busy machine, crashed): the page's mistakes were not searched. */
export class DiagnosisTrouble extends Error {
  constructor(what, trouble) {
    super(`diagnosis: drawing ${what}: ${trouble}`);
    this.trouble = trouble;
  }
}

/**
 * createSetDrawings({ solution, kit, scenes, references, work, kitUrl, drawings }) -> { stats,
 * request(entries, worker, keep), catalogue(page, worker), opaqueImages(worker, job, page),
 * drawnEntries() }, with createDiagnosis's arguments (diagnosis.js) and its `stats`.
 */
export function createSetDrawings({ solution, kit, scenes, references, work, kitUrl, drawings = null }) {
  const dir = path.join(work, 'mistakes');
  // keyOf(entries) -> { entries, images: { scene: image } so far, pngs (until recorded), fails (an
  // entry's), done (every scene), none (cannot be drawn: does not compile), busy (a worker drawing it) }
  const states = new Map();
  const stats = { entries: 0, sets: 0, entryRenders: 0, setRenders: 0, opaqueRenders: 0, renderSeconds: 0, waitSeconds: 0, recorded: 0 };
  const listOf = (page) => scenes.pages[lessonKey(page)];

  // The state of `entries` made together; a drawing a cut run of the same grading recorded is taken whole.
  function stateOf(entries) {
    const key = keyOf(entries);
    if (states.has(key)) return states.get(key);
    const state = { entries, key, images: {}, pngs: {}, fails: null, done: false, none: false, busy: null };
    states.set(key, state);
    stats[entries.length === 1 ? 'entries' : 'sets']++;
    const list = listOf(entries[0].page);
    const recorded = drawings?.find(
      key,
      list.map((s) => s.name),
    );
    if (recorded) {
      stats.recorded++;
      list.forEach((scene, i) => (state.images[scene.name] = decodePng(recorded[i])));
      finish(state, false);
    }
    return state;
  }

  // Every scene drawn: an entry's failing scenes, and the record of the drawing.
  function finish(state, record = true) {
    const page = state.entries[0].page;
    const list = listOf(page);
    state.done = true;
    if (state.entries.length === 1)
      state.fails = new Set(list.map((s) => s.name).filter((n) => !compareImages(references[page][n].image, state.images[n]).pass));
    if (record)
      drawings?.save(
        state.key,
        list.map((s) => s.name),
        list.map((s) => state.pngs[s.name]),
      );
    state.pngs = {};
  }

  // Draws the scenes of `state` in `list` on `worker`, each handed to `keep(name, image)`, until it says no.
  async function drawScenes(state, list, worker, keep, ordered) {
    const page = state.entries[0].page;
    const html = withMistakes(solution[page], state.entries);
    const sources = shaderSources(html);
    const composedFile = path.join(dir, `${state.key}.html`);
    fs.mkdirSync(dir, { recursive: true });
    fs.writeFileSync(composedFile, replaceShaders(kit[page], sources));
    const job = handinJob({
      page,
      kitUrl: kitUrl(page),
      shaders: { vertex: sources.vertexShader, fragment: sources.fragmentShader },
      html,
      composedFile,
      lint: false,
    });
    let stopped = false;
    const rendered = await drawHandin(worker, job, list, {
      ordered,
      each: (i, r) => {
        if (!r.png) return false;
        const name = list[i].name;
        state.pngs[name] = r.png;
        state.images[name] = decodePng(r.png);
        stopped = !keep(name, state.images[name]);
        return !stopped;
      },
    });
    stats[state.entries.length === 1 ? 'entryRenders' : 'setRenders'] += rendered.scenes.filter(Boolean).length;
    // A step that failed twice (a timeout on a busy machine) says nothing of the mistakes: drawn again when next asked for.
    if (rendered.trouble) throw new DiagnosisTrouble(state.key, rendered.trouble);
    // Not compiling, or a scene without an image, is the same on every run: never drawn.
    if (!stopped && list.some((s) => !state.images[s.name])) state.none = true;
    return !stopped;
  }

  /**
   * The images of `entries` made together on every scene of their page, or null when they cannot
   * be drawn, or when `keep(name, image)`, told each scene (those drawn already first), says no;
   * what is drawn is kept for the next request, which draws only the rest. `first`: scene names
   * to draw in that order before the others (the ones most likely to be said no to: the drawing
   * stops sooner, and what it decides is the same in any order, as long as `keep`'s is).
   */
  async function request(entries, worker, keep = () => true, first = null) {
    const state = stateOf(entries);
    const told = new Set();
    for (;;) {
      if (state.busy) {
        const waited = Date.now();
        while (state.busy) await state.busy;
        stats.waitSeconds += (Date.now() - waited) / 1000;
      }
      if (state.none) return null;
      for (const [name, image] of Object.entries(state.images)) {
        if (told.has(name)) continue;
        told.add(name);
        if (!keep(name, image)) return null;
      }
      if (state.done) return state.images;
      const rank = (s) => (first?.includes(s.name) ? first.indexOf(s.name) : Infinity);
      const rest = listOf(entries[0].page)
        .filter((s) => !state.images[s.name])
        .sort((a, b) => rank(a) - rank(b));
      let drawing;
      state.busy = drawScenes(state, rest, worker, (name, image) => told.add(name) && keep(name, image), Boolean(first))
        .then(
          (whole) => (drawing = { whole }),
          (error) => (drawing = { error }),
        )
        .finally(() => (state.busy = null));
      await state.busy;
      if (drawing.error) throw drawing.error;
      if (!drawing.whole) return null;
      if (!state.none && !state.done && listOf(entries[0].page).every((s) => state.images[s.name])) finish(state);
    }
  }

  // The student's page (its render job) drawn again with every alpha read as 1, or null.
  async function opaqueImages(worker, job, page) {
    const list = listOf(page);
    const rendered = await drawHandin(worker, { ...job, opaque: true, lint: false }, list);
    stats.opaqueRenders += rendered.scenes.filter(Boolean).length;
    if (rendered.trouble) throw new DiagnosisTrouble('the page with alpha 1', rendered.trouble);
    if (!rendered.compile || rendered.scenes.length < list.length || rendered.scenes.some((s) => !s?.png)) return null;
    return Object.fromEntries(list.map((scene, i) => [scene.name, decodePng(rendered.scenes[i].png)]));
  }

  // Every entry of `page`'s catalogue drawn, those no worker has begun by this one, then those
  // another is drawing waited for (and drawn again here if its drawing failed): two workers
  // needing a catalogue at once share it out.
  async function catalogue(page, worker) {
    const started = Date.now();
    const own = DRAWN.filter((m) => m.page === page).map((entry) => stateOf([entry]));
    const drawnBefore = own.every((state) => state.done || state.none);
    for (const state of own) if (!state.busy && !state.done && !state.none) await request(state.entries, worker);
    for (const state of own) await request(state.entries, worker);
    if (!drawnBefore) stats.renderSeconds += (Date.now() - started) / 1000;
    return own.map((state) => ({ entry: state.entries[0], images: state.done ? state.images : null, fails: state.fails }));
  }

  /** The entries of the catalogue drawn whole: [{ mistake, fails: Set, images }]. */
  function drawnEntries() {
    return DRAWN.map((mistake) => ({ mistake, state: states.get(mistake.id) }))
      .filter(({ state }) => state?.done)
      .map(({ mistake, state }) => ({ mistake, fails: state.fails, images: state.images }));
  }

  return { stats, request, catalogue, opaqueImages, drawnEntries };
}
