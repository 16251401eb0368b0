// The hand-in page's script: checks the student's pages where they are served
// (python3 -m http.server in the kit), asks for the readme's fields and downloads the zip.
// Everything runs in the browser; the checks and the zip are the same modules the CLI uses.
import { LESSONS, lessonKey } from '../lesson/pages.js';
import { buildHandin, nonShaderChanges } from './bundle.js';
import { readmeProblems, formatReadme } from '../lesson/readme.js';
import { BLOCK, LESSON_BLOCKS } from '../lesson/metric-across.js';
import { openFrame } from './check.js';
import { selfCheck } from './self-check.js';
import { selfCheckStrings, studentLanguage, percent } from './strings.js';
import { translator } from '../js/i18n.js';
import { lessonUrl, parseSize } from '../lesson/url.js';
import { el } from './elements.js';
import { pageResult, ran } from './page-result.js';

const KIT_ROOT = new URL('../', import.meta.url);
const HERE = new URL('./', import.meta.url);
const DEFAULT_SIZE = '256x256';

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

// The page as the grader opens it, in the student's language (its warnings are shown as it words
// them); each scene is then drawn on it through lab.reset (openFrame's frame).
const pageUrl = (page, size, lang) => lessonUrl(KIT_ROOT.href, page, { size, ui: '0', lang });

export function startHandin(doc = document) {
  const $ = (sel) => doc.querySelector(sel);
  // The self-check speaks the student's language, the compile errors in the lesson pages' words.
  const lang = studentLanguage();
  const t = selfCheckStrings(lang);
  const pageWords = translator(lang);
  const state = { manifest: null, scenes: null, madeBy: null, mistakes: null, compiled: {} };
  // The made-by record says which renderer drew the references, the mistakes record the known
  // mistakes' signatures (both written beside the references when they are drawn).
  const ready = Promise.all(
    ['kit-manifest.json', '../lesson/scenes.json', 'references/made-by.json', 'references/mistakes.json'].map((f) =>
      loadJson(new URL(f, HERE)),
    ),
  ).then(([manifest, scenes, madeBy, mistakes]) => Object.assign(state, { manifest, scenes, madeBy, mistakes }));
  const size = () => state.scenes?.size ?? DEFAULT_SIZE;
  const dims = () => parseSize(size());

  function status(message) {
    $('#status').replaceChildren(...(message ? [el('li', { textContent: message[lang] ?? message.en })] : []));
  }

  /** Opens one page and draws its first scene; records its errors. Returns the open frame. */
  async function compile(page, text) {
    const first = state.scenes?.pages?.[lessonKey(page)]?.[0];
    const frame = openFrame($('#stage'), pageUrl(page, size(), lang), dims());
    const result = await frame.capture(first?.params ?? null);
    state.compiled[page] = { text, ...result, firstScene: first?.name ?? null };
    return frame;
  }

  // The renderer the scenes were compared on, said once above the pages.
  function showRenderer(renderer, limits) {
    if (!renderer) return;
    const limit = percent(limits.maxOffShare ?? 0, lang);
    $('#renderer').replaceChildren(
      el('p', { className: 'renderer', textContent: t.renderer(renderer, Boolean(limits.across), limit, BLOCK, LESSON_BLOCKS) }),
    );
  }

  async function check({ full }) {
    await ready;
    const pages = await fetchPages();
    const changes = nonShaderChanges(pages, state.manifest);
    const results = $('#results');
    const summary = el('ul', { className: 'summary', id: 'check-summary' });
    results.replaceChildren(summary);
    $('#renderer').replaceChildren();
    const say = (page, text, good) =>
      summary.append(el('li', { className: good ? 'good' : 'bad' }, el('b', { textContent: page }), `: ${text}`));
    for (const page of LESSONS) {
      if (typeof pages[page] !== 'string') {
        say(page, t.notFound(page), false);
        continue;
      }
      status({ es: `Comprobando ${page}…`, en: `Checking ${page}…` });
      const frame = await compile(page, pages[page]);
      try {
        const compiled = state.compiled[page];
        const box = pageResult(page, compiled, changes[page], { t, pageWords, lang });
        results.append(box);
        if (!ran(compiled)) say(page, compiled.failure ? `✗ ${compiled.failure}` : t.failsCompile, false);
        else if (full) {
          const checked = await selfCheck({ page, box, frame, state, lang, kitRoot: KIT_ROOT.href, here: HERE });
          say(page, checked.line, checked.pass);
          showRenderer(checked.renderer, checked.limits);
        } else say(page, t.compiles, true);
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
