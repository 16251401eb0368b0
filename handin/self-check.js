// The self-check of one lesson page as a student reads it on the hand-in page: every public
// scene drawn on the student's page and compared with its reference, then shown failing scenes
// first, each with the reference, the render, the difference and a link that opens the
// student's own page with that scene (and the inspector, when the mistake it looks like names a
// quantity); the passing ones after, folded, without a difference image; the known mistake the
// page looks like; and one line for the page's summary. The renderer is said once, by the caller.
import { lessonKey } from '../lesson/pages.js';
import { diffImage } from '../lesson/metric.js';
import { compareFor, limitsFor } from '../lesson/metric-across.js';
import { lessonUrl, sceneParams } from '../lesson/url.js';
import { sceneNote } from '../lesson/scene-note.js';
import { checkedScene, decodeSignatures } from '../lesson/signature.js';
import { lookalikes, lookalikeLines, memberText } from '../lesson/lookalike-search.js';
import { imagePixels, pixelsUrl } from './check.js';
import { selfCheckStrings } from './strings.js';
import { el } from './elements.js';

/**
 * Draws and compares every scene of `page` on `frame` (openFrame's), appends the scenes
 * to `box`; resolves to { line (the page's summary), renderer, limits }. `state` is the hand-in
 * page's (scenes, madeBy, mistakes, compiled); `kitRoot` the kit's URL; `here` the hand-in folder's.
 */
export async function selfCheck({ page, box, frame, state, lang, kitRoot, here }) {
  const t = selfCheckStrings(lang);
  const compiled = state.compiled[page];
  const scenes = state.scenes?.pages?.[lessonKey(page)] ?? [];
  const checked = []; // { name, pass, cells } per scene: what the known mistakes are compared with
  const shown = [];
  let limits = {};
  let renderer = null;
  for (const scene of scenes) {
    const result = scene.name === compiled.firstScene ? compiled : await frame.capture(scene.params);
    const refUrl = new URL(`references/${lessonKey(page)}/${scene.name}.png`, here).href;
    try {
      if (!result.png) throw new Error(result.failure ?? 'no image');
      const [reference, mine] = await Promise.all([imagePixels(refUrl), imagePixels(result.png)]);
      // The references' own renderer, multisampled as they were drawn, is held to the grader's
      // rule; any other (the student's GPU, another browser, no multisampling) to the
      // comparison across renderers (compareFor picks it).
      renderer = result.renderer ?? compiled.renderer ?? renderer;
      limits = limitsFor(state.madeBy?.renderer, renderer, { antialias: result.antialias ?? compiled.antialias, lesson: lessonKey(page) });
      const cmp = compareFor(reference, mine, limits);
      checked.push(checkedScene(scene.name, cmp.pass, reference, mine));
      const diff = !cmp.pass && cmp.diffs ? pixelsUrl(diffImage(reference, cmp.diffs)) : null;
      shown.push({
        scene,
        pass: cmp.pass,
        refUrl,
        png: result.png,
        diff,
        verdict: cmp.pass ? t.matches(cmp.offShare, lang) : t.differs(cmp.offShare, lang),
      });
    } catch (err) {
      checked.push({ name: scene.name, pass: false, cells: null });
      shown.push({ scene, pass: false, refUrl, png: null, diff: null, verdict: t.noImage(err.message) });
    }
  }
  // Which known mistakes a failing page looks like, judged as its scenes were (limits).
  const entries = decodeSignatures(state.mistakes?.pages?.[lessonKey(page)]);
  const found = entries.length ? lookalikes({ entries, results: checked, limits }) : null;
  const inspect = found?.find((m) => m.inspect)?.inspect ?? null;
  const row = ({ scene, pass, refUrl, png, diff, verdict }) => {
    const figure = el('figure', { className: `scene ${pass ? 'good' : 'bad'}` });
    figure.append(el('img', { src: refUrl, alt: t.reference, title: t.reference }));
    if (png) figure.append(el('img', { src: png, alt: t.yours, title: t.yours }));
    if (diff) figure.append(el('img', { src: diff, alt: t.difference, title: t.difference }));
    const note = sceneNote(scene.note, lang);
    const caption = el('figcaption', {}, el('b', { textContent: scene.name }), `: ${verdict}`);
    if (note) caption.append(el('div', { className: 'note', textContent: note }));
    if (!pass) {
      const params = sceneParams(scene, { size: state.scenes.size, lang, inspect });
      const link = el('a', { className: 'open', href: lessonUrl(kitRoot, page, params), target: '_blank', textContent: `${t.open} ↗` });
      caption.append(el('div', {}, link, inspect ? ` (${t.inspect(inspect.inspect)})` : ''));
    }
    figure.append(caption);
    return figure;
  };
  const failing = shown.filter((s) => !s.pass);
  const passing = shown.filter((s) => s.pass);
  box.append(el('p', { className: 'legend', textContent: t.legend }));
  if (failing.length) box.append(el('div', { className: 'scenes' }, ...failing.map(row)));
  if (passing.length) {
    const list = el('div', { className: 'scenes' }, ...passing.map(row));
    box.append(
      failing.length ? el('details', { className: 'passing' }, el('summary', { textContent: t.passing(passing.length) }), list) : list,
    );
  }
  const lines = lookalikeLines(found).map((line) => line[lang] ?? line.en);
  if (lines.length) box.append(el('ul', { className: 'lookalike' }, ...lines.map((text) => el('li', { textContent: text }))));
  const names = (found ?? []).map((m) => memberText(m, t.quote, t.or)).join(t.and);
  const line = failing.length
    ? `${t.fails(failing.length, shown.length, failing.map((s) => s.scene.name).join(', '))}${names ? ` — ${t.looksLike(names)}` : ''}`
    : t.allPass(shown.length);
  return { line, pass: !failing.length, renderer, limits };
}
