// GLSL ES 1.00 habits that GLSL ES 3.00 refuses. three.js (r187, WebGLProgram.js) compiles a
// ShaderMaterial's text as `#version 300 es` behind its own prefix, with texture2D and a few
// other 1.00 names turned into 3.00's by #define; students (and most shader tutorials) write
// 1.00. The driver's message says what it refused, never that the code was fine in the language
// the student learnt: findHabits reads the text for those habits, explainErrors gives each
// compile error the habit at its line as data ({ id, name, use }), and hintText words it.
// Names follow the GLSL ES 3.00.6 specification: section 3.8 (keywords and reserved words) and
// chapter 8 (built-in functions), less what GLSL ES 1.00.17 already had.

import { translator } from './i18n.js';

// Built-in functions of GLSL ES 3.00 that GLSL ES 1.00 does not have (dFdx, dFdy and fwidth
// were an extension there). A user function of one of these names is refused in 3.00 (6.1).
const NEW_BUILTINS = new Set(
  `sinh cosh tanh asinh acosh atanh trunc round roundEven modf isnan isinf floatBitsToInt floatBitsToUint
  intBitsToFloat uintBitsToFloat packSnorm2x16 unpackSnorm2x16 packUnorm2x16 unpackUnorm2x16 packHalf2x16
  unpackHalf2x16 outerProduct transpose determinant inverse dFdx dFdy fwidth texture textureSize textureProj
  textureLod textureOffset texelFetch texelFetchOffset textureProjOffset textureLodOffset textureProjLod
  textureProjLodOffset textureGrad textureGradOffset textureProjGrad textureProjGradOffset`.split(/\s+/),
);

// Keywords and reserved words of GLSL ES 3.00 a student may have used as a name (types left
// out). attribute and varying too: three.js #defines them away (attribute only in the vertex
// shader). A few were reserved in 1.00 too (input, output).
const RESERVED = new Set(
  `layout centroid flat smooth switch case default coherent volatile restrict readonly writeonly resource
  noperspective patch sample subroutine common partition active asm class union enum typedef template this
  goto inline noinline public static extern external interface long short double half fixed unsigned superp
  input output filter sizeof cast namespace using`.split(/\s+/),
);

// GLSL ES 1.00 texture functions three.js does not #define in that stage, and their 3.00 names.
const OLD_TEXTURE = {
  vertex: { textureCube: 'texture', texture2DProj: 'textureProj', texture2DLod: 'textureLod', textureCubeLod: 'textureLod' },
  fragment: { texture2DLod: 'textureLod', textureCubeLod: 'textureLod', texture2DProjLod: 'textureProjLod' },
};
// Under three.js these all call texture() (or a sibling), which a variable named texture hides.
const TEXTURE_CALL = /\b(?:texture2D|textureCube|texture2DProj|texture)\s*\(/;

const TYPE = String.raw`(?:void|bool|int|uint|float|[biu]?vec[234]|mat[234](?:x[234])?|sampler\w+)`;
const PRECISION = String.raw`(?:(?:highp|mediump|lowp)\s+)?`;
const FUNCTION = new RegExp(String.raw`\b${TYPE}\s+(\w+)\s*\(`, 'g');
// A variable or parameter: a type, a name, then what can follow a declared name.
const VARIABLE = new RegExp(String.raw`\b${PRECISION}${TYPE}\s+(\w+)\s*(?=[=;,)[])`, 'g');
// A declared name: after a type (a variable, a parameter, a function).
const NAMED = new RegExp(String.raw`\b${TYPE}\s+(\w+)`, 'g');

/** The text without comments, line breaks kept (a copy of the lint's: this module stands alone). */
const stripComments = (source) =>
  source.replace(/\/\*[\s\S]*?\*\//g, (c) => c.replace(/[^\n]/g, ' ')).replace(/\/\/[^\n]*/g, (c) => ' '.repeat(c.length));

/**
 * The habits in one stage's text: [{ id, name, use, line, at }] with `line` where the habit is
 * written and `at` the lines a compiler reports it at (1-based, in `source`). `fails`: whether
 * GLSL ES 3.00 refuses it (every habit but a lowered precision, which compiles).
 */
export function findHabits(source, stage) {
  const code = stripComments(String(source));
  const lines = code.split('\n');
  const found = [];
  const add = (id, n, extra = {}) => found.push({ id, name: '', use: '', line: n, at: [n], fails: true, ...extra });
  // A variable named like a 3.00 built-in hides it from where it is declared on (its own
  // initialiser still sees the function): the calls after it are what fails.
  const declaredAt = new Map();
  for (const m of code.matchAll(VARIABLE)) {
    if (!NEW_BUILTINS.has(m[1]) || declaredAt.has(m[1])) continue;
    const end = m.index + m[0].length;
    const initialised = /^\s*=/.test(code.slice(end));
    declaredAt.set(m[1], initialised ? code.indexOf(';', end) + 1 || code.length : end);
  }
  const lineAt = (offset) => code.slice(0, offset).split('\n').length;
  for (const [name, from] of declaredAt) {
    const call = name === 'texture' ? TEXTURE_CALL : new RegExp(String.raw`\b${name}\s*\(`);
    const lineCalls = new Set();
    for (const m of code.slice(from).matchAll(new RegExp(call.source, 'g'))) lineCalls.add(lineAt(from + m.index));
    for (const n of lineCalls)
      found.push({ id: name === 'texture' ? 'textureName' : 'hiddenBuiltin', name, use: '', line: n, at: [n], fails: true });
  }
  lines.forEach((text, i) => {
    const n = i + 1;
    const directive = /^\s*#\s*(extension|version)\b\s*(\w*)/.exec(text);
    // ANGLE reports an #extension at the line break after it (the token it stopped at).
    if (directive?.[1] === 'extension') add('extension', n, { name: directive[2], at: [n, n + 1] });
    if (directive?.[1] === 'version') add('version', n);
    if (directive) return;
    const precision = /^\s*precision\s+(mediump|lowp)\s+float\s*;/.exec(text);
    if (precision) add('precisionLowered', n, { name: precision[1], fails: false });
    for (const m of text.matchAll(FUNCTION)) if (NEW_BUILTINS.has(m[1])) add('builtinFunction', n, { name: m[1] });
    for (const m of text.matchAll(NAMED)) if (RESERVED.has(m[1])) add('reservedWord', n, { name: m[1] });
    if (stage === 'fragment' && /\battribute\b/.test(text)) add('attributeInFragment', n);
    if (stage === 'fragment' && /\bgl_FragData\b/.test(text)) add('fragData', n);
    for (const [name, use] of Object.entries(OLD_TEXTURE[stage] ?? {})) {
      if (new RegExp(String.raw`\b${name}\s*\(`).test(text)) add('oldTextureFunction', n, { name, use });
    }
  });
  return found.sort((a, b) => a.line - b.line);
}

const hintOf = ({ id, name, use }) => ({ id, name, use });

/**
 * Gives each compile error of one stage the habit it comes from: `entries` are
 * { shaderLine (in `source`), ... } in the log's order; returns, index for index, { id, name,
 * use } or null. A habit goes to the first error at one of its lines; one GLSL ES 3.00 refuses
 * that no error's line names (a log without lines) goes to the first error left without one.
 */
export function explainErrors(entries, source, stage) {
  const hints = entries.map(() => null);
  const habits = findHabits(source, stage).filter((h) => h.fails);
  const unplaced = [];
  for (const habit of habits) {
    if (hints.some((h) => h && h.id === habit.id && h.name === habit.name)) continue;
    const i = entries.findIndex((e, k) => hints[k] === null && habit.at.includes(e.shaderLine));
    if (i >= 0) hints[i] = hintOf(habit);
    else unplaced.push(habit);
  }
  for (const habit of unplaced) {
    if (hints.some((h) => h && h.id === habit.id && h.name === habit.name)) continue;
    const i = hints.indexOf(null);
    if (i >= 0 && entries.length) hints[i] = hintOf(habit);
  }
  return hints;
}

/** The hint as one sentence or two in `lang` ('es' | 'en'), for the stage it is in. */
export function hintText(hint, lang, stage = '') {
  if (!hint) return '';
  return translator(lang)(`hint_${hint.id}`, { name: hint.name, use: hint.use, stage });
}

/** The hints of a list of shader errors ({ stage, hint }: lab.shaderErrors), each said once, in `lang`. */
export function errorHints(shaderErrors, lang) {
  const texts = (shaderErrors ?? []).filter((e) => e?.hint).map((e) => hintText(e.hint, lang, e.stage));
  return [...new Set(texts)];
}

/** A described error (text) with its hint under it, when `error` ({ stage, hint }) has one. */
export function withHint(text, error, lang) {
  return error?.hint ? `${text}\n→ ${hintText(error.hint, lang, error.stage)}` : text;
}
