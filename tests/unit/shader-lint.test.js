import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import { lintShaders, stripComments, givenNames } from '../../js/shader-lint.js';
import { parseInfoLog, scriptTagLine, mapToPage } from '../../js/shader-errors.js';
import { PAGES, lessonKey } from '../../lesson/pages.js';

const VS = 'varying vec3 vNormal;\nvarying vec2 vUv;\nvoid main() {\n  vUv = uv;\n  gl_Position = vec4(position, 1.0);\n}';

const CASES = [
  [
    'a complete pair has no warning',
    { vertex: VS, fragment: 'varying vec2 vUv;\nvoid main() { gl_FragColor = vec4(vUv, 0.0, 1.0); }' },
    [],
  ],
  [
    'a varying read but never written',
    {
      vertex: VS,
      fragment: 'varying vec3 vNormal;\nvarying vec2 vUv;\nvoid main() { gl_FragColor = vec4(vNormal + vec3(vUv, 0.0), 1.0); }',
    },
    [{ stage: 'fragment', line: 1, code: 'varyingNeverWritten', name: 'vNormal' }],
  ],
  [
    'a varying written but never read',
    { vertex: VS, fragment: 'varying vec2 vUv;\nvoid main() { gl_FragColor = vec4(1.0); }' },
    [{ stage: 'vertex', line: 2, code: 'varyingNeverRead', name: 'vUv' }],
  ],
  [
    'an unused uniform, and a use inside a comment does not count',
    {
      vertex: VS,
      fragment: 'uniform float exposure;\nvarying vec2 vUv;\nvoid main() { // exposure\n  gl_FragColor = vec4(vUv, 0.0, 1.0); }',
    },
    [{ stage: 'fragment', line: 1, code: 'uniformUnused', name: 'exposure' }],
  ],
  [
    'array uniforms and compound assignment count',
    {
      vertex: 'varying vec3 vSum;\nvoid main() { vSum += vec3(1.0); gl_Position = vec4(0.0); }',
      fragment:
        'uniform vec3 lightPositions[NUM_LIGHTS];\nvarying vec3 vSum;\nvoid main() { gl_FragColor = vec4(vSum + lightPositions[0], 1.0); }',
    },
    [],
  ],
  [
    'each name of a declaration of several is linted at its own line',
    {
      vertex: VS,
      fragment: 'uniform float exposure,\n  roughness;\nvarying vec2 vUv;\nvoid main() { gl_FragColor = vec4(vUv * exposure, 0.0, 1.0); }',
    },
    [{ stage: 'fragment', line: 2, code: 'uniformUnused', name: 'roughness' }],
  ],
];

for (const [name, sources, expected] of CASES) {
  test(`lintShaders: ${name}`, () => assert.deepEqual(lintShaders(sources), expected));
}

test('stripComments keeps line breaks, so positions still map to lines', () => {
  const source = 'a // x\n/* b\nc */ d';
  assert.equal(stripComments(source).split('\n').length, 3);
  assert.doesNotMatch(stripComments(source), /[xbc]/);
});

test('the four lesson pages have no lint warning', () => {
  for (const page of PAGES.map(lessonKey)) {
    const html = fs.readFileSync(new URL(`../../${page}.html`, import.meta.url), 'utf8');
    const tag = (id) => new RegExp(`<script[^>]*id="${id}"[^>]*>([\\s\\S]*?)</script>`).exec(html)[1];
    assert.deepEqual(lintShaders({ vertex: tag('vertexShader'), fragment: tag('fragmentShader') }), [], page);
  }
});

test("a driver log maps to the HTML line past three.js's prefix", () => {
  const html = 'a\nb\n<script type="x-shader/x-fragment" id="fs">\nvoid main() {\n  oops;\n}\n</script>';
  const studentSource = '\nvoid main() {\n  oops;\n}\n';
  const entries = parseInfoLog("ERROR: 0:57: 'oops' : undeclared identifier\n");
  const [mapped] = mapToPage(entries, { prefixLines: 54, tagLine: scriptTagLine(html, 'fs'), studentSource });
  assert.equal(mapped.htmlLine, 5);
  assert.equal(html.split('\n')[mapped.htmlLine - 1], '  oops;');
  assert.match(mapped.quote, /^> 5 \| {3}oops;$/m);
});

test("the names a page's shader tag gives (data-given) are not linted: a fresh kit page is not the student's yet", () => {
  const html =
    '<script type="x-shader/x-vertex" id="vertexShader" data-given="vUv">\n<script type="x-shader/x-fragment" id="fragmentShader" data-given="exposure vUv">';
  const given = givenNames(html, { vertex: 'vertexShader', fragment: 'fragmentShader' });
  assert.deepEqual([[...given.vertex], [...given.fragment]], [['vUv'], ['exposure', 'vUv']]);
  const sources = {
    vertex: VS,
    fragment: 'uniform float exposure;\nuniform float roughness;\nvarying vec2 vUv;\nvoid main() { gl_FragColor = vec4(1.0); }',
  };
  assert.deepEqual(lintShaders(sources, { given }), [{ stage: 'fragment', line: 2, code: 'uniformUnused', name: 'roughness' }]);
  assert.equal(lintShaders(sources).length, 3);
});
