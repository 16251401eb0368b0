// What still differs between a student's renders and the closest the catalogue comes (the
// solution with the mistakes named, or the solution itself): on which scenes, of which kind
// (brighter, darker, another colour, mirrored) and where (in the highlights, on the side away from
// the lights, all over), and which variable the Inspect folder (js/inspector) could show there.
// Said to the student in both languages (course/feedback/), to the instructor in English.
import { compareImages, PIXEL_THRESHOLD, CLEAR_RGB } from '../../lesson/metric.js';

const lum = (d, i) => 0.299 * d[i] + 0.587 * d[i + 1] + 0.114 * d[i + 2];
const isClear = (d, i) =>
  Math.abs(d[i] - CLEAR_RGB[0]) <= 2 && Math.abs(d[i + 1] - CLEAR_RGB[1]) <= 2 && Math.abs(d[i + 2] - CLEAR_RGB[2]) <= 2;

/** The image mirrored left to right. */
function mirrored({ width, height, data }) {
  const out = new Uint8Array(data.length);
  for (let y = 0; y < height; y++)
    for (let x = 0; x < width; x++) out.set(data.subarray((y * width + x) * 4, (y * width + x) * 4 + 4), (y * width + (width - 1 - x)) * 4);
  return { width, height, data: out };
}

// One scene: the kind and the region of the pixels off between `mine` (the closest render) and `theirs`.
function sceneRemainder(mine, theirs, page) {
  const c = compareImages(mine, theirs);
  if (c.pass) return null;
  const { data } = mine;
  const lit = [];
  for (let p = 0; p < c.diffs.length; p++) if (!isClear(data, p * 4)) lit.push(lum(data, p * 4));
  lit.sort((a, b) => a - b);
  const high = lit[Math.floor(0.9 * (lit.length - 1))] ?? 255;
  const low = lit[Math.floor(0.25 * (lit.length - 1))] ?? 0;
  let off = 0;
  let signed = 0;
  let inHigh = 0;
  let inLow = 0;
  for (let p = 0; p < c.diffs.length; p++) {
    if (c.diffs[p] <= PIXEL_THRESHOLD) continue;
    off++;
    const l = lum(data, p * 4);
    signed += lum(theirs.data, p * 4) - l;
    if (l >= high) inHigh++;
    else if (l <= low) inLow++;
  }
  signed /= Math.max(1, off);
  const mirror = page === 'envMapping.html' && compareImages(mirrored(mine), theirs).meanDiff < 0.5 * c.meanDiff;
  const kind = mirror ? 'mirrored' : signed > 2 ? 'brighter' : signed < -2 ? 'darker' : 'colour';
  const region = inHigh > 0.5 * off ? 'highlights' : inLow > 0.5 * off ? 'away' : 'all';
  return { kind, region, offShare: c.offShare };
}

// The variable to look at, by page and what differs. On the shaded side the normal decides
// which way the surface faces the lights.
function variableFor(page, { kind, region }) {
  if (page === 'envMapping.html') return 'r';
  if (region === 'highlights') return 'nDotH';
  if (region === 'away') return 'n';
  if (page === 'normalMapping.html' && kind === 'colour') return 'n';
  return 'I';
}

/**
 * describeRemainder({ page, images, student, failing }) -> { scenes, kind, region, variable } or
 * null when nothing differs: the scenes where `images` (the closest render) and the student's still
 * differ, and the commonest kind and region among them.
 */
export function describeRemainder({ page, images, student }) {
  const per = Object.keys(student)
    .map((name) => ({ name, r: sceneRemainder(images[name], student[name], page) }))
    .filter((x) => x.r);
  if (!per.length) return null;
  const commonest = (key) => {
    const counts = new Map();
    for (const { r } of per) counts.set(r[key], (counts.get(r[key]) ?? 0) + r.offShare);
    return [...counts.entries()].sort((a, b) => b[1] - a[1])[0][0];
  };
  const found = { scenes: per.map((x) => x.name), kind: commonest('kind'), region: commonest('region') };
  return { ...found, variable: variableFor(page, found) };
}

// Where and of which kind, never in the words of a known mistake's name (a reader, or a tool
// reading the reason, would take "mirrored" or "away from the lights" for a mistake named).
const WORDS = {
  en: {
    kind: { brighter: 'brighter', darker: 'darker', colour: 'another colour', mirrored: 'reversed left to right' },
    region: { highlights: 'in the highlights', away: 'on the shaded side', all: 'all over' },
    where: (k, r, scenes, v) => `${k}${r ? ` ${r}` : ''} on ${scenes} (Inspect: ${v})`,
    also: 'something else differs too',
  },
  es: {
    kind: { brighter: 'más claro', darker: 'más oscuro', colour: 'de otro color', mirrored: 'con izquierda y derecha al revés' },
    region: { highlights: 'en los brillos', away: 'en el lado en sombra', all: 'en toda la superficie' },
    where: (k, r, scenes, v) => `${k}${r ? ` ${r}` : ''} en ${scenes} (Inspeccionar: ${v})`,
    also: 'algo más difiere también',
  },
};

/** Where and how the renders differ, in `lang` ('en' or 'es'): "darker in the highlights on …". */
export function remainderWhere(rest, lang = 'en') {
  const w = WORDS[lang];
  return w.where(w.kind[rest.kind], rest.kind === 'mirrored' ? '' : w.region[rest.region], rest.scenes.join(', '), rest.variable);
}

/** The remainder of a part, in `lang`: "something else differs too: darker … on …". */
export function remainderText(rest, lang = 'en') {
  return `${WORDS[lang].also}: ${remainderWhere(rest, lang)}`;
}
