// The "What to do" boxes (<details class="lab-task">, outside the shaders) speak only of what the
// student's kit page holds: `npm run kit` strips every solution block, comments included, so a
// box that points at the solution's text, or at a name only the solution declares, sends the
// student looking for something that is not there. Nor may a box ask the student to mind
// three.js: the handout says the library is transparent to them (section 1, "para nosotros esto
// será transparente") and asks only for its own formulas (sections 2–5).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { FN_BUILT_INS } from '@shaderfrog/glsl-parser/parser/grammar.js';
import { readKitPages } from '../../course/kit/pages.js';
import { PAGES } from '../../lesson/pages.js';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const { kit } = readKitPages(ROOT);

// The handout's own names for the vectors and the exponent (sections 3 and 4: n, l, h, v, r, m),
// which the boxes use as it does and define where they use them.
const HANDOUT_SYMBOLS = new Set(['n', 'l', 'h', 'v', 'r', 'm']);
// Sentences no box may hold, whatever else it says.
const FORBIDDEN = [
  { what: 'the solution (the kit has none of it)', pattern: /\bsoluci[óo]n\b|\bsolution\b/i },
  { what: 'three.js (transparent to the student, handout section 1)', pattern: /\bthree\.?js\b/i },
];

const boxesOf = (html) => [...html.matchAll(/<details class="lab-task"[^>]*>([\s\S]*?)<\/details>/g)].map((m) => m[1]);
const shadersOf = (html) => [...html.matchAll(/<script type="x-shader\/[^"]*"[^>]*>([\s\S]*?)<\/script>/g)].map((m) => m[1]).join('\n');
const controlsOf = (html) => [...(html.match(/controls:\s*\[([^\]]*)\]/)?.[1] ?? '').matchAll(/'(\w+)'/g)].map((m) => m[1]);
const textOf = (fragment) =>
  fragment
    .replace(/<[^>]+>/g, ' ')
    .replace(/\s+/g, ' ')
    .trim();

/** What a page's boxes mention that its kit text does not hold: a list of strings, [] when none. */
export function taskBoxProblems(kitHtml) {
  const words = new Set(shadersOf(kitHtml).match(/\w+/g));
  const known = (name) => words.has(name) || FN_BUILT_INS.has(name) || HANDOUT_SYMBOLS.has(name) || controlsOf(kitHtml).includes(name);
  const problems = [];
  for (const box of boxesOf(kitHtml)) {
    for (const [, code] of box.matchAll(/<code>([\s\S]*?)<\/code>/g)) {
      if (/^data\//.test(code) && fs.existsSync(path.join(ROOT, code))) continue; // a file the kit ships (data/ whole)
      for (const [token] of code.matchAll(/[A-Za-z_][\w.]*/g)) {
        if (PAGES.includes(token)) continue; // another page of the kit, named by its file
        for (const name of token.split('.'))
          if (name && !known(name)) problems.push(`<code>${code}</code>: '${name}' is not in the kit page`);
      }
    }
    for (const { what, pattern } of FORBIDDEN) {
      const sentence = textOf(box)
        .split(/(?<=[.;:])\s+/)
        .find((s) => pattern.test(s));
      if (sentence) problems.push(`mentions ${what}: "${sentence}"`);
    }
  }
  return problems;
}

for (const page of PAGES) {
  test(`${page}: the kit page has its two task boxes (es, en) and they mention only what it holds`, () => {
    assert.deepEqual(
      [...kit[page].matchAll(/<details class="lab-task" lang="(\w+)"/g)].map((m) => m[1]),
      ['es', 'en'],
    );
    assert.deepEqual(taskBoxProblems(kit[page]), []);
  });
}

// Real lines that must be flagged, put into the real kit page in place of the line they stood for
// (the envMapping lines are the ones the boxes held while the solution flipped x itself).
const ENV_ES = '<li>Lee el color con <code>textureCube(environmentMap, r)</code>. <code>exposure</code> no se usa aquí.';
const ENV_EN = '<li>Read the colour with <code>textureCube(environmentMap, r)</code>. <code>exposure</code> is not used here.';
const FLAGGED = [
  {
    name: 'a pointer to the solution comment (es)',
    page: 'envMapping.html',
    from: ENV_ES,
    problem: /mentions the solution/,
    to: '<li>Lee el color con <code>textureCube(environmentMap, r)</code>; mira el comentario de la solución sobre el eje x de three.js. <code>exposure</code> no se usa aquí.',
  },
  {
    name: "three.js's x axis (en)",
    page: 'envMapping.html',
    from: ENV_EN,
    problem: /mentions three\.js/,
    to: "<li>Read the colour with <code>textureCube(environmentMap, r)</code>, minding three.js's x axis for cube maps. <code>exposure</code> is not used here.",
  },
  {
    name: 'a name only the solution declares',
    page: 'envMapping.html',
    from: ENV_EN,
    problem: /'normalLength2' is not in the kit page/,
    to: '<li>Read the colour with <code>textureCube(environmentMap, r)</code>, guarding <code>normalLength2</code>. <code>exposure</code> is not used here.',
  },
  {
    name: 'an identifier the page never declares',
    page: 'phong.html',
    from: '<code>roughness</code> holds 1/m.',
    problem: /'shininess' is not in the kit page/,
    to: '<code>shininess</code> holds 1/m.',
  },
];

for (const { name, page, from, to, problem } of FLAGGED) {
  test(`task boxes: ${page} with ${name} is flagged`, () => {
    assert.equal(kit[page].split(from).length, 2, `"${from}" should be once in the kit ${page}; update this case`);
    const problems = taskBoxProblems(kit[page].replace(from, to));
    assert.ok(
      problems.some((p) => problem.test(p)),
      `expected ${problem} among ${JSON.stringify(problems)}`,
    );
  });
}
