// Whether a hand-in's readme names where its code came from. The handout (section 6) forbids
// third-party code and asks that every source consulted beyond the API documentation be named
// in the readme's "Fuentes consultadas" section (parseReadme reads it). A match with a page
// from elsewhere is then one of three things for the instructor, in this order of urgency: the
// readme names no source at all ('none'), it names sources but not this one ('other'), or it
// names this one ('cited': the match is still listed, last, and says so).

// What the handout allows without naming: itself and the API documentation. An item of the
// section made only of these words (and small words) names no source.
const ALLOWED = new RegExp(
  `(?<![\\p{L}\\d])(?:${[
    'guion',
    'guión',
    'handout',
    'enunciado',
    'pr[aá]ctica',
    'api',
    'documentaci[oó]n',
    'documentation',
    'docs?',
    'three(\\.?js)?',
    'webgl2?',
    'glsl(\\s*es)?',
    'opengl(\\s*es)?',
    'khronos',
    'especificaci[oó]n',
    'spec(ification)?',
    'reference',
    'referencia',
    'oficial',
    'official',
    'manual',
    'apuntes',
    'transparencias',
    'slides',
    'clase',
    'class',
    'lectures?',
    'ninguna',
    'ninguno',
    'nada',
    'none',
    'nothing',
    'only',
    's[oó]lo',
    'solamente',
    'usamos',
    'usado',
    'used',
    'we',
    'hemos',
    'the',
    'of',
    'and',
    'or',
    'y',
    'e',
    'o',
    'de',
    'del',
    'la',
    'el',
    'los',
    'las',
    'en',
    'in',
    'con',
    'with',
    'mdn',
  ].join('|')})(?![\\p{L}\\d])`,
  'giu',
);
const API_HOSTS = /^(three\.js|threejs\.org|developer\.mozilla\.org|registry\.khronos\.org|www\.khronos\.org|khronos\.org|docs\.gl)$/i;
const URL = /\b(?:https?:\/\/)?((?:[\w-]+\.)+[a-z]{2,})(\/[^\s)>\]]*)?/gi;

/** An address as compared: no scheme, no "www.", no ".git", no trailing "/", lower case. */
export function normalizeAddress(text) {
  return String(text ?? '')
    .trim()
    .toLowerCase()
    .replace(/^[a-z+]+:\/\//, '')
    .replace(/^git@([^:]+):/, '$1/')
    .replace(/^www\./, '')
    .replace(/\.git$/, '')
    .replace(/\/+$/, '');
}

/** Whether the readme's sources text names anything beyond the handout and the API documentation. */
export function namesSources(text) {
  for (const item of String(text ?? '').split(/[\n;,]+/)) {
    const urls = [...item.matchAll(URL)];
    if (urls.some((m) => !API_HOSTS.test(m[1].replace(/^www\./, '')))) return true;
    const rest = item
      .replace(URL, ' ')
      .replace(ALLOWED, ' ')
      .replace(/[\s\p{P}\p{S}\d]+/gu, '');
    if (rest.length) return true;
  }
  return false;
}

/**
 * The strings a readme citing `page` would contain: its repository's address and owner/name
 * (a page from a clone), and its label when it reads as an address.
 */
export function citeKeys({ source, label }) {
  const keys = new Set();
  for (const text of [source, label]) {
    const address = normalizeAddress(text);
    if (!address.includes('/') && !address.includes('.')) continue;
    keys.add(address);
    const parts = address.split('/');
    if (parts.length >= 3 && parts[0].includes('.')) keys.add(parts.slice(1, 3).join('/'));
  }
  return [...keys].filter((k) => k.length >= 5);
}

/**
 * 'none' | 'other' | 'cited' for a hand-in whose readme sources text is `sources` (null: no
 * readme) matched with `page`, and the key the readme cites it by (or null).
 */
export function citationOf(sources, page) {
  if (!namesSources(sources)) return { citation: 'none', citedAs: null };
  const text = String(sources ?? '')
    .toLowerCase()
    .replace(/[a-z+]+:\/\//g, '')
    .replace(/\bwww\./g, '')
    .replace(/\.git\b/g, '');
  const key = citeKeys(page).find((k) => text.includes(k));
  return key ? { citation: 'cited', citedAs: key } : { citation: 'other', citedAs: null };
}

export const CITATION_ORDER = { none: 0, other: 1, cited: 2 };

/** What the readme says of a match, for the instructor (similarity.html, report.html). */
export const CITATION_TEXT = {
  none: 'the readme names no source',
  other: 'the readme names other sources, not this one',
  cited: 'the readme cites it',
};

/** The anchor of a match on similarity.html (report.html links to it). */
export const outsideAnchor = (index) => `outside${index + 1}`;
