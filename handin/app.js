// The hand-in page (handin/index.html): checks the student's pages where they are served
// (python3 -m http.server in the kit), asks for the readme's fields and downloads the zip.
// Everything runs in the browser; the checks and the zip are the same modules the CLI uses.
import { LESSONS, lessonKey } from '../lesson/pages.js';
import { buildHandin, nonShaderChanges } from './bundle.js';
import { readmeProblems, formatReadme } from '../lesson/readme.js';
import { describeChanges } from '../lesson/line-diff.js';
import { compareFor, diffImage, limitsFor, BLOCK } from '../lesson/metric.js';
import { openFrame, imagePixels, pixelsUrl } from './check.js';
import { compiles, describeShaderError } from '../lesson/capture.js';
import { lessonUrl, parseSize } from '../lesson/url.js';
import { cellDiffs, decodeSignatures, lookalikes, lookalikeLines } from '../lesson/signature.js';
import { withHint } from '../js/glsl-habits.js';

const KIT_ROOT = new URL('../', import.meta.url);
const HERE = new URL('./', import.meta.url);
const DEFAULT_SIZE = '256x256';

const el = (tag, props = {}, ...children) => {
  const node = Object.assign(document.createElement(tag), props);
  node.append(...children.filter((c) => c !== null && c !== undefined));
  return node;
};
const both = ({ es, en }) => el('li', {}, el('span', { lang: 'es', textContent: es }), ' · ', el('span', { lang: 'en', textContent: en }));

async function loadJson(url) {
  const response = await fetch(url, { cache: 'no-store' }).catch(() => null);
  return response?.ok ? response.json() : null;
}

async function fetchPages() {
  const pages = {};
  for (const name of LESSONS) {
    const response = await fetch(new URL(name, KIT_ROOT), { cache: 'no-store' }).catch(() => null);
    if (response?.ok) pages[name] = await response.text();
  }
  return pages;
}

// The page as the grader opens it; each scene is then drawn on it through lab.reset (check.js).
const pageUrl = (page, size) => lessonUrl(KIT_ROOT.href, page, { size, ui: '0' });

// Whether a page started and its shaders compiled: lab.shaderErrors, as data.
const ran = (compiled) => !compiled.failure && compiles(compiled);

export function startHandin(doc = document) {
  const $ = (sel) => doc.querySelector(sel);
  const state = { manifest: null, scenes: null, madeBy: null, mistakes: null, compiled: {} };
  // made-by.json says which renderer drew the references, mistakes.json the known mistakes'
  // signatures (course/grade/references.js; lesson/signature.js).
  const ready = Promise.all(
    ['kit-manifest.json', '../lesson/scenes.json', 'references/made-by.json', 'references/mistakes.json'].map((f) =>
      loadJson(new URL(f, HERE)),
    ),
  ).then(([manifest, scenes, madeBy, mistakes]) => Object.assign(state, { manifest, scenes, madeBy, mistakes }));
  const size = () => state.scenes?.size ?? DEFAULT_SIZE;
  const dims = () => parseSize(size());

  function status(message) {
    $('#status').replaceChildren(...(message ? [both(message)] : []));
  }

  /** Opens one page and draws its first scene; records its errors. Returns the open frame. */
  async function compile(page, text) {
    const first = state.scenes?.pages?.[lessonKey(page)]?.[0];
    const frame = openFrame($('#stage'), pageUrl(page, size()), dims());
    const result = await frame.capture(first?.params ?? null);
    state.compiled[page] = { text, ...result, firstScene: first?.name ?? null };
    return frame;
  }

  function showPage(page, compiled, changes) {
    const box = el('section', { className: 'page', id: `page-${lessonKey(page)}` }, el('h3', { textContent: page }));
    if (compiled.failure) box.append(el('p', { className: 'bad', textContent: `✗ ${compiled.failure}` }));
    else if (!ran(compiled)) {
      box.append(el('p', { className: 'bad', textContent: '✗ El shader no compila · The shader does not compile' }));
      for (const e of compiled.shaderErrors)
        // The page speaks both languages: a GLSL ES 1.00 habit's hint in each.
        box.append(
          el('pre', { className: 'error', textContent: withHint(withHint(describeShaderError(e, compiled.text), e, 'es'), e, 'en') }),
        );
    } else box.append(el('p', { className: 'good', textContent: '✓ Compila · Compiles' }));
    for (const w of compiled.warnings ?? []) box.append(el('pre', { className: 'lint', textContent: w }));
    if (changes?.length) {
      box.append(
        el('p', {
          className: 'warn',
          textContent: `Cambios fuera de los shaders (se ignoran al corregir) · Changes outside the shaders (ignored when grading): ${describeChanges(changes)}`,
        }),
      );
    }
    return box;
  }

  async function selfCheck(page, box, frame) {
    const table = el('div', { className: 'scenes' });
    box.append(
      el('p', {
        className: 'legend',
        textContent: 'Referencia · Reference — tu render · yours — diferencias en rojo · differences in red',
      }),
      table,
    );
    const checked = []; // { name, pass, cells } per scene: what the known mistakes are compared with
    let limits = {};
    for (const scene of state.scenes?.pages?.[lessonKey(page)] ?? []) {
      const compiled = state.compiled[page];
      const result = scene.name === compiled.firstScene ? compiled : await frame.capture(scene.params);
      const refUrl = new URL(`references/${lessonKey(page)}/${scene.name}.png`, HERE).href;
      const row = el('figure', { className: 'scene' });
      table.append(row);
      let verdict;
      try {
        if (!result.png) throw new Error(result.failure ?? 'no image');
        const [reference, mine] = await Promise.all([imagePixels(refUrl), imagePixels(result.png)]);
        // The references' own renderer, multisampled as they were drawn, is held to the grader's
        // rule; any other (the student's GPU, another browser, no multisampling) to the
        // comparison across renderers (metric.js compareAcrossRenderers).
        const renderer = result.renderer ?? compiled.renderer;
        limits = limitsFor(state.madeBy?.renderer, renderer, { antialias: result.antialias ?? compiled.antialias });
        const other = Boolean(limits.across);
        const cmp = compareFor(reference, mine, limits);
        checked.push({ name: scene.name, pass: cmp.pass, cells: cmp.pass ? null : cellDiffs(reference, mine) });
        row.append(
          el('img', { src: refUrl, alt: 'reference', title: 'Referencia · Reference' }),
          el('img', { src: result.png, alt: 'yours', title: 'Tu render · Yours' }),
        );
        if (cmp.diffs)
          row.append(el('img', { src: pixelsUrl(diffImage(reference, cmp.diffs)), alt: 'difference', title: 'Diferencias · Differences' }));
        const limit = other
          ? `; ${renderer ?? '?'}: otro renderizador que las referencias, comparación entre renderizadores y límite calibrado (${(100 * limits.maxOffShare).toFixed(2)}% de bloques ${BLOCK}×${BLOCK}) · a renderer other than the references', compared across renderers with the calibrated limit (${(100 * limits.maxOffShare).toFixed(2)}% of ${BLOCK}×${BLOCK} blocks)`
          : `; ${renderer ?? '?'}: el de las referencias, límite del corrector · the references' renderer, the grader's limit`;
        verdict = cmp.pass
          ? `✓ coincide · matches (${(100 * cmp.offShare).toFixed(2)}%${limit})`
          : `✗ difiere · differs: ${(100 * cmp.offShare).toFixed(1)}% de píxeles · of pixels${limit}`;
        row.classList.add(cmp.pass ? 'good' : 'bad');
      } catch (err) {
        verdict = `sin imagen de referencia o sin render · no reference image or no render (${err.message})`;
        checked.push({ name: scene.name, pass: false, cells: null });
      }
      row.append(el('figcaption', { textContent: `${scene.name}: ${verdict}` }));
    }
    // Which known mistake a failing page looks like, under the same limits as its scenes.
    const entries = decodeSignatures(state.mistakes?.pages?.[lessonKey(page)]);
    const lines = entries.length ? lookalikeLines(lookalikes({ entries, results: checked, limits })) : [];
    if (lines.length) box.append(el('ul', { className: 'lookalike' }, ...lines.map(both)));
  }

  async function check({ full }) {
    await ready;
    const pages = await fetchPages();
    const changes = nonShaderChanges(pages, state.manifest);
    const results = $('#results');
    results.replaceChildren();
    for (const page of LESSONS) {
      if (typeof pages[page] !== 'string') {
        results.append(el('p', { className: 'bad', textContent: `✗ ${page}: no se encuentra · not found` }));
        continue;
      }
      status({ es: `Comprobando ${page}…`, en: `Checking ${page}…` });
      const frame = await compile(page, pages[page]);
      try {
        const compiled = state.compiled[page];
        const box = showPage(page, compiled, changes[page]);
        results.append(box);
        if (full && ran(compiled)) await selfCheck(page, box, frame);
      } finally {
        frame.close();
      }
    }
    status(null);
    return pages;
  }

  function fields() {
    return {
      group: $('#group').value,
      authors: [...doc.querySelectorAll('.author')].map((row) => ({
        name: row.querySelector('.author-name').value,
        hours: row.querySelector('.author-hours').value,
      })),
      decisions: $('#decisions').value,
      sources: $('#sources').value,
    };
  }

  async function build() {
    const problems = $('#problems');
    problems.replaceChildren();
    const form = fields();
    const found = readmeProblems(form);
    await ready;
    const pages = await fetchPages();
    const stale = LESSONS.some((p) => state.compiled[p]?.text !== pages[p]);
    if (stale) await check({ full: false });
    for (const page of LESSONS) {
      const c = state.compiled[page];
      if (c && !ran(c)) {
        found.push({
          es: `${page}: el shader no compila; corrige los errores indicados arriba.`,
          en: `${page}: the shader does not compile; fix the errors listed above.`,
        });
      }
    }
    const readme = found.length ? '' : formatReadme(form);
    const handin = found.length
      ? { problems: found, warnings: [] }
      : buildHandin({ group: form.group, pages, readme, manifest: state.manifest });
    if (handin.problems.length) {
      problems.append(
        el('p', { className: 'bad', textContent: 'No se ha creado el zip · The zip was not built:' }),
        el('ul', {}, ...handin.problems.map(both)),
      );
      return null;
    }
    if (handin.warnings.length) problems.append(el('ul', { className: 'warn' }, ...handin.warnings.map(both)));
    const link = el('a', {
      href: URL.createObjectURL(new Blob([handin.bytes], { type: 'application/zip' })),
      download: handin.fileName,
      textContent: handin.fileName,
    });
    problems.append(el('p', { className: 'good' }, '✓ Zip creado · Zip built: ', link));
    link.click();
    return handin.fileName;
  }

  function addAuthor() {
    const row = el(
      'div',
      { className: 'author' },
      el('input', { className: 'author-name', placeholder: 'Nombre y apellidos · Full name', type: 'text' }),
      el('input', { className: 'author-hours', placeholder: 'Horas · Hours', type: 'text', inputMode: 'decimal', size: 6 }),
    );
    $('#authors').append(row);
  }

  addAuthor();
  addAuthor();
  $('#add-author').addEventListener('click', addAuthor);
  $('#check').addEventListener('click', () => check({ full: true }));
  $('#build').addEventListener('click', () => build());
  // The page's own API, for the tests: the same actions as the buttons.
  window.handin = { check, build, ready };
}
