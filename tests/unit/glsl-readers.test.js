// Where the project's one GLSL parser (@shaderfrog/glsl-parser, through parseGlsl) reads the
// lessons and where a small reader stays in its place: the page-load lint's declarations are held
// equal to the parser's on every lesson shader (solution and kit); the leak scanner reads pieces
// of GLSL in JavaScript strings and the similarity tokens read hand-ins that do not compile,
// which the parser refuses; these cases show it.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import * as parser from '@shaderfrog/glsl-parser';
import { parseGlsl, parseOptions } from '../../js/glsl-parse.js';
import { declarations, stripComments } from '../../js/shader-lint.js';
import { PAGES, SHADER_IDS } from '../../lesson/pages.js';
import { START, OUTPUT } from '../../js/inspector/glsl.js';
import { shaderSources } from '../../lesson/shader-tags.js';
import { readKitPages } from '../../course/kit/pages.js';
import { findLeaks } from '../../course/kit/leaks.js';
import { statements, tokenize } from '../../course/similarity/glsl-tokens.js';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const { solution, kit } = readKitPages(ROOT);
const STAGES = { vertexShader: 'vertex', fragmentShader: 'fragment' };

/** The parser's answer: the global varying and uniform declarations of `source`, in order. */
function parsedDeclarations(source, stage) {
  const found = [];
  for (const node of parseGlsl(parser, source, { stage, name: 'glsl-readers test' }).program) {
    const list = node.type === 'declaration_statement' ? node.declaration : null;
    if (list?.type !== 'declarator_list') continue;
    const qualifier = (list.specified_type.qualifiers ?? []).map((q) => q.token).find((q) => q === 'uniform' || q === 'varying');
    if (!qualifier) continue;
    for (const d of list.declarations) found.push({ qualifier, name: d.identifier.identifier, line: d.identifier.location.start.line });
  }
  return found;
}

test('the lint reads the declarations the parser reads, on every lesson shader (solution and kit)', () => {
  let compared = 0;
  for (const [form, pages] of Object.entries({ solution, kit })) {
    for (const page of PAGES) {
      const sources = shaderSources(pages[page]);
      for (const id of SHADER_IDS) {
        const expected = parsedDeclarations(sources[id], STAGES[id]);
        assert.deepEqual(declarations(stripComments(sources[id])), expected, `${page} ${id} (${form})`);
        compared += expected.length;
      }
    }
  }
  assert.ok(compared > 20, `only ${compared} declarations compared`);
});

const DECLARATION_CASES = [
  ['several names in one declaration', 'uniform float a, b;\nvoid main() {}'],
  ['array sizes and a precision', 'uniform highp vec3 lightPositions[NUM_LIGHTS], lightColors[NUM_LIGHTS];\nvarying lowp vec2 vUv;'],
  [
    'a declaration over lines, one in a comment',
    'uniform float\n  exposure,\n  roughness; // uniform float gone;\n/* varying vec3 old; */',
  ],
];

for (const [what, source] of DECLARATION_CASES) {
  test(`the lint reads the parser's declarations: ${what}`, () => {
    assert.deepEqual(declarations(stripComments(source)), parsedDeclarations(source, 'fragment'));
  });
}

// GLSL as the leak scanner finds it in JavaScript: the inspector's own statements (a shipped
// module's strings), an expression, a shader with a template's `${...}` still in it.
const PIECES = [
  ['the statements js/inspector/glsl.js adds to main', START, null],
  ['the statement it ends main with', OUTPUT, null],
  ['a formula as an expression', 'pow(max(dot(n, h), 0.0), m)', 'the Blinn-Phong specular power of n·h'],
  [
    'a template with an interpolation',
    'varying vec3 vValue;\nvoid main() {\n  vec3 r = reflect(${view}, n);\n}',
    'reflect( of a view vector (the mirror direction)',
  ],
];

for (const [what, piece, leak] of PIECES) {
  test(`the parser cannot read GLSL in a module's string, the leak scanner can: ${what}`, () => {
    assert.throws(() => parseGlsl(parser, piece, { name: 'glsl-readers test' }), /^Error: glsl-readers test: line \d+: /);
    const found = findLeaks(
      new Map([['js/piece.js', `export const PIECE = \`${piece.replace(/[`\\]/g, '\\$&').replace(/\$\{/g, '\\${')}\`;\n`]]),
    );
    assert.deepEqual(
      found.map((f) => f.what),
      leak ? [leak] : [],
    );
  });
}

test('a formula in a GLSL comment is no statement of the tree, but the leak scanner sees it', () => {
  const shader = 'void main() {\n  // spec = pow(max(dot(n, h), 0.0), m);\n  gl_FragColor = vec4(1.0);\n}';
  const ast = parser.parse(shader, parseOptions('fragment'));
  assert.deepEqual(
    ast.program[0].body.statements.map((s) => s.type),
    ['expression_statement'],
  );
  const html = `<script type="x-shader/x-fragment" id="fragmentShader">\n${shader}\n</script>`;
  assert.deepEqual(
    findLeaks(new Map([['phong.html', html]])).map((f) => [f.line, f.what]),
    [[3, 'the Blinn-Phong specular power of n·h']],
  );
});

// A hand-in as students leave one: the kit's fragment shader with a statement left unfinished.
for (const page of PAGES) {
  test(`${page}: a hand-in that does not compile is refused by the parser and still compared`, () => {
    const fragment = shaderSources(kit[page]).fragmentShader;
    const broken = fragment.replace(/;(\s*)(\S)/, ' +$1$2'); // the first ';' lost, an operand missing
    assert.notEqual(broken, fragment);
    assert.throws(() => parseGlsl(parser, broken, { name: 'glsl-readers test' }), /^Error: glsl-readers test: line \d+/);
    const name = tokenize(broken).find((t) => t.kind === 'name').text;
    const renamed = broken.replace(new RegExp(`\\b${name}\\b`, 'g'), 'renamedByAStudent').replace(/\/\/[^\n]*/g, '');
    assert.notEqual(renamed, broken);
    assert.deepEqual(
      statements(renamed).map((s) => s.norm),
      statements(broken).map((s) => s.norm),
    );
    assert.ok(tokenize(broken).some((t) => t.kind === 'known' && t.text === 'gl_FragColor'));
  });
}
