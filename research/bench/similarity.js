// The similarity benchmark (npm run bench:similarity): a class of hand-ins and a base of pages
// from elsewhere, generated, then the similarity step of a grading timed part by part: reading
// the outside pages from disk (zips of earlier years' hand-ins, as readOutside reads them),
// matching the class against them (matchOutside: fingerprints indexed, a few candidates scored
// per page), the class against itself (compareHandins) and writing similarity.html.
//
// The pages are the kit's three lessons with a generated body in each fragment and vertex
// shader: statements drawn from a small GLSL grammar over the lesson's names, so no two
// families of pages share more than chance does, with families as copying makes them: some
// outside pages are edited copies of others (a year copying an earlier one), and a share of
// the class edited copies of outside pages (statements renamed, dropped, changed, reordered).
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { readKitPages } from '../../course/kit/pages.js';
import { replaceShaders, shaderSources } from '../../lesson/shader-tags.js';
import { LESSONS } from '../../lesson/pages.js';
import { readmeFor, zipFiles } from './handin-zips.js';
import { readOutside } from '../../course/similarity/outside-corpus.js';
import { matchOutside } from '../../course/similarity/outside.js';
import { compareHandins } from '../../course/similarity/compare.js';
import { similarityHtml } from '../../course/similarity/report.js';
import { outsideHtml } from '../../course/similarity/outside-html.js';
import { kitSources } from '../../course/similarity/write.js';
import { random } from './random.js';

const pick = (rnd, list) => list[Math.floor(rnd() * list.length)];
const NAMES = 'N V L H kd ks m d2 ndl ndh acc tint fres spec diff amb refl rim tex n2 t b q p w'.split(' ');
const FUNCS = [
  ['normalize', 1],
  ['dot', 2],
  ['max', 2],
  ['min', 2],
  ['pow', 2],
  ['mix', 3],
  ['clamp', 3],
  ['reflect', 2],
  ['length', 1],
  ['sqrt', 1],
  ['abs', 1],
];
const NUMBERS = ['0.0', '1.0', '0.5', '2.0', '1e-6', '4.0', '0.25'];

function expression(rnd, names, depth) {
  const r = rnd();
  if (depth <= 0 || r < 0.25) return rnd() < 0.7 ? pick(rnd, names) : pick(rnd, NUMBERS);
  if (r < 0.6) {
    const [f, arity] = pick(rnd, FUNCS);
    return `${f}(${Array.from({ length: arity }, () => expression(rnd, names, depth - 1)).join(', ')})`;
  }
  return `${expression(rnd, names, depth - 1)} ${pick(rnd, ['+', '-', '*', '/'])} ${expression(rnd, names, depth - 1)}`;
}

function statement(rnd, names) {
  const r = rnd();
  const target = pick(rnd, names);
  if (r < 0.6) return `${pick(rnd, ['float', 'vec3'])} ${target}${Math.floor(rnd() * 9)} = ${expression(rnd, names, 3)};`;
  if (r < 0.85) return `${target} ${pick(rnd, ['=', '+=', '*='])} ${expression(rnd, names, 3)};`;
  return `if (${expression(rnd, names, 1)} < 0.0) ${target} = ${expression(rnd, names, 1)};`;
}

// A page's generated body: [fragment statements], [vertex statements].
function body(rnd) {
  const names = NAMES.map((n) => `${n}${Math.floor(rnd() * 3) || ''}`);
  return {
    fragment: Array.from({ length: 24 + Math.floor(rnd() * 24) }, () => statement(rnd, names)),
    vertex: Array.from({ length: 3 + Math.floor(rnd() * 4) }, () => statement(rnd, names)),
  };
}

// An edited copy: a share of statements changed, some dropped, neighbours swapped, names renamed.
function copyOf(rnd, original, edits) {
  const rename = (l) => l.replace(/\b([A-Za-z]+)(\d?)\b/g, (w, a, d) => (NAMES.includes(a) ? `${a}_c${d}` : w));
  const edit = (lines) => {
    const out = [];
    for (const l of lines) {
      const r = rnd();
      if (r < edits / 3) continue;
      out.push(r < edits ? statement(rnd, NAMES) : rename(l));
    }
    for (let i = 1; i < out.length; i += 8) [out[i - 1], out[i]] = [out[i], out[i - 1]];
    return out;
  };
  return { fragment: edit(original.fragment), vertex: edit(original.vertex) };
}

// The lesson page with `b` put into its shaders (the fragment statements in a helper before main).
function pageWith(kitPage, b, seed) {
  const { vertexShader, fragmentShader } = shaderSources(kitPage);
  return replaceShaders(kitPage, {
    vertexShader: vertexShader.replace('void main() {', `void main() {\n  ${b.vertex.join('\n  ')}`),
    fragmentShader: fragmentShader.replace(
      'void main() {',
      `// generated ${seed}\nvec3 generated(vec3 p) {\n  ${b.fragment.join('\n  ')}\n  return p;\n}\n\nvoid main() {`,
    ),
  });
}

/**
 * Writes `outsidePages` outside pages (a third of them per lesson, three to a zip, in year
 * folders) under `dir` and returns { dir, handins: the class in memory as the grader holds it
 * ({ id, file, sources, readme }), kit, copies: how many of the class are copies }.
 */
export function buildCorpus({ dir, handins, outsidePages, seed = 2003, copyShare = 0.1 }) {
  const rnd = random(seed);
  const { kit } = readKitPages(path.resolve(path.dirname(new URL(import.meta.url).pathname), '../..'));
  const groups = Math.ceil(outsidePages / LESSONS.length);
  const outside = [];
  fs.mkdirSync(dir, { recursive: true });
  for (let g = 0; g < groups; g++) {
    // A fifth of the outside hand-ins copy an earlier one, as years do.
    const bodies = LESSONS.map((_, p) => (g > 10 && rnd() < 0.2 ? copyOf(rnd, outside[Math.floor(rnd() * g)][p], 0.3) : body(rnd)));
    outside.push(bodies);
    const year = String(2015 + (g % 10));
    fs.mkdirSync(path.join(dir, year), { recursive: true });
    const files = Object.fromEntries(LESSONS.map((page, p) => [page, pageWith(kit[page], bodies[p], g)]));
    fs.writeFileSync(
      path.join(dir, year, `VID_practica03_Grupo${String(g).padStart(4, '0')}.zip`),
      zipFiles({ ...files, 'README.md': readmeFor(g) }),
    );
  }
  let copies = 0;
  const cls = Array.from({ length: handins }, (_, i) => {
    const copy = rnd() < copyShare;
    copies += copy;
    const sources = {};
    for (const [p, page] of LESSONS.entries()) {
      const b = copy ? copyOf(rnd, outside[Math.floor(rnd() * groups)][p], 0.1) : body(rnd);
      const html = pageWith(kit[page], b, `c${i}`);
      sources[page] = Object.fromEntries(Object.entries(shaderSources(html)).map(([id, text]) => [id, { text, firstLine: 1 }]));
    }
    return {
      id: `h${i + 1}`,
      file: `VID_practica03_Grupo${i + 1}.zip`,
      label: `group ${i + 1}`,
      sources,
      readmeSources: i % 2 ? 'El guion.' : '',
    };
  });
  return { dir, handins: cls, kit, copies };
}

/** Times the similarity step on a generated class and base: { rows: [{ step, seconds, cpu }], ... }. */
export async function benchSimilarity({
  handins,
  outsidePages,
  dir = fs.mkdtempSync(path.join(os.tmpdir(), 'shader-lab-bench-similarity-')),
}) {
  const built = buildCorpus({ dir: path.join(dir, 'outside'), handins, outsidePages });
  const rows = [];
  // Wall time, and the CPU time this process spent (what a busy machine does not change).
  const time = async (step, run) => {
    const [started, cpu] = [performance.now(), process.cpuUsage()];
    const value = await run();
    const used = process.cpuUsage(cpu);
    rows.push({ step, seconds: (performance.now() - started) / 1000, cpu: (used.user + used.system) / 1e6 });
    return value;
  };
  const kitShaders = kitSources(built.kit);
  const against = await time('read the outside pages (zips)', () => readOutside([{ label: 'earlier years', dir: built.dir }]));
  const outside = await time('class against outside pages', () => matchOutside(built.handins, against, kitShaders));
  const self = await time('class against itself', () => compareHandins(built.handins, kitShaders));
  await time('similarity.html written', () =>
    fs.writeFileSync(path.join(dir, 'similarity.html'), similarityHtml(self, handins, outsideHtml(outside))),
  );
  rows.push({ step: 'total', seconds: rows.reduce((s, r) => s + r.seconds, 0), cpu: rows.reduce((s, r) => s + r.cpu, 0) });
  const found = new Set(outside.matches.map((m) => m.handin.id));
  fs.rmSync(dir, { recursive: true, force: true });
  return {
    rows,
    pages: against.pages.length,
    scored: outside.scored,
    matches: outside.matches.length,
    copies: built.copies,
    handinsMatched: found.size,
  };
}

/** The rows as a Markdown table. */
export function similarityTable(rows) {
  return [
    '| step | seconds | CPU seconds |',
    '| --- | ---: | ---: |',
    ...rows.map((r) => `| ${r.step} | ${r.seconds.toFixed(2)} | ${r.cpu.toFixed(2)} |`),
  ].join('\n');
}
