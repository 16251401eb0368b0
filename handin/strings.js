// The self-check's words, in the student's language: `lang=es|en` in the
// hand-in page's address, else the browser's (pickLanguage), as on the lesson pages.
import { pickLanguage } from '../js/i18n.js';

const pct = (share, lang, digits = 2) => {
  const text = (100 * share).toFixed(digits);
  return lang === 'es' ? `${text.replace('.', ',')} %` : `${text}%`;
};

const STRINGS = {
  es: {
    checking: 'Comprobando',
    notFound: (page) => `✗ ${page}: no se encuentra`,
    notCompiled: '✗ El shader no compila',
    compiles: '✓ Compila',
    changes: (what) => `Cambios fuera de los shaders (se ignoran al corregir): ${what}`,
    legend: 'Referencia — tu render — diferencias en rojo (solo en las escenas que fallan)',
    allPass: (n) => `✓ pasa las ${n} escenas`,
    fails: (n, of, names) => `✗ fallan ${n} de ${of} escenas: ${names}`,
    failsCompile: '✗ no compila',
    looksLike: (names) => `parece ${names}`,
    quote: (n) => `«${n.es}»`,
    or: ' o ',
    and: ' y ',
    renderer: (name, across, limit, block, others = {}) =>
      across
        ? `Comparado con tu navegador: ${name}, otro renderizador que el de las referencias, así que cada escena se compara entre renderizadores con el límite calibrado (${limit} de bloques ${block}×${block}${Object.entries(
            others,
          )
            .map(([lesson, b]) => `; ${b}×${b} en ${lesson}.html`)
            .join('')}).`
        : `Comparado con tu navegador: ${name}, el mismo renderizador que las referencias, con el límite del corrector.`,
    matches: (share, lang) => `✓ coincide (${pct(share, lang)})`,
    differs: (share, lang) => `✗ difiere: ${pct(share, lang, 1)} de píxeles`,
    noImage: (why) => `sin imagen de referencia o sin render (${why})`,
    passing: (n) => `${n} ${n === 1 ? 'escena que pasa' : 'escenas que pasan'}`,
    open: 'abrir la escena en tu página',
    inspect: (v) => `con el inspector en ${v}`,
    reference: 'Referencia',
    yours: 'Tu render',
    difference: 'Diferencias',
    lineWord: 'línea',
  },
  en: {
    checking: 'Checking',
    notFound: (page) => `✗ ${page}: not found`,
    notCompiled: '✗ The shader does not compile',
    compiles: '✓ Compiles',
    changes: (what) => `Changes outside the shaders (ignored when grading): ${what}`,
    legend: 'Reference — your render — differences in red (on failing scenes only)',
    allPass: (n) => `✓ passes all ${n} scenes`,
    fails: (n, of, names) => `✗ fails ${n} of ${of} scenes: ${names}`,
    failsCompile: '✗ does not compile',
    looksLike: (names) => `looks like ${names}`,
    quote: (n) => `“${n.en}”`,
    or: ' or ',
    and: ' and ',
    renderer: (name, across, limit, block, others = {}) =>
      across
        ? `Compared on your browser: ${name}, a renderer other than the references', so each scene is compared across renderers with the calibrated limit (${limit} of ${block}×${block} blocks${Object.entries(
            others,
          )
            .map(([lesson, b]) => `; ${b}×${b} on ${lesson}.html`)
            .join('')}).`
        : `Compared on your browser: ${name}, the references' renderer, with the grader's limit.`,
    matches: (share, lang) => `✓ matches (${pct(share, lang)})`,
    differs: (share, lang) => `✗ differs: ${pct(share, lang, 1)} of pixels`,
    noImage: (why) => `no reference image or no render (${why})`,
    passing: (n) => `${n} passing ${n === 1 ? 'scene' : 'scenes'}`,
    open: 'open the scene on your page',
    inspect: (v) => `with the inspector on ${v}`,
    reference: 'Reference',
    yours: 'Your render',
    difference: 'Differences',
    lineWord: 'line',
  },
};

/** The student's language: the address's `lang`, else the browser's. */
export const studentLanguage = (search = location.search, languages = navigator.languages ?? []) =>
  pickLanguage(new URLSearchParams(search).get('lang'), languages);

/** The self-check's strings in `lang` (English for an unknown one, as the lesson pages). */
export const selfCheckStrings = (lang) => STRINGS[lang] ?? STRINGS.en;

/** A share as the language writes a percentage. */
export const percent = pct;
