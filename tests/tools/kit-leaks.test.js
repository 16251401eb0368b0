// The kit refuses to leak (findLeaks, refuseLeaks): the solution pages and the research room's
// Gouraud shader hold the formulas and are caught; the kit as built holds none; a formula
// slipped into a shipped file stops the build, naming file and line.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { findLeaks, refuseLeaks } from '../../course/kit/leaks.js';
import { kitFiles } from '../../course/kit/build.js';
import { readKitPages } from '../../course/kit/pages.js';
import { LESSONS } from '../../lesson/pages.js';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const read = (f) => fs.readFileSync(path.join(ROOT, f), 'utf8');
const whats = (file, text) => new Set(findLeaks(new Map([[file, text]])).map((l) => l.what));

const CAUGHT = [
  ['phong.html', ['the Blinn-Phong specular power of n·h', 'a solution marker']],
  ['envMapping.html', ['reflect( of a view vector (the mirror direction)', 'a solution marker']],
  ['normalMapping.html', ['the Blinn-Phong specular power of n·h', 'a tangent-space normal-map decode', 'a solution marker']],
  ['research/page/variant-shaders.js', ['the Blinn-Phong specular power of n·h']],
];
for (const [file, expected] of CAUGHT) {
  test(`the answers in ${file} are found`, () => {
    const found = whats(file, read(file));
    for (const what of expected) assert.ok(found.has(what), `${file}: ${what}`);
  });
}

const SPELLINGS = [
  ['pow(max(dot(n, h), 0.0), m)', 'the Blinn-Phong specular power of n·h'],
  ['float s = pow(nDotH, shininess);', 'the Blinn-Phong specular power of n·h'],
  ['spec = pow(clamp(dot(N, halfVector), 0.0, 1.0), 1.0 / roughness);', 'the Blinn-Phong specular power of n·h'],
  ['vec3 r = reflect(normalize(vPosition), n);', 'reflect( of a view vector (the mirror direction)'],
  ['vec3 t = texture2D(normalMap, vUv).rgb * 2.0 - 1.0;', 'a tangent-space normal-map decode'],
  ['vec3 t = 2.0 * texture(normalMap, vUv).xyz - vec3(1.0);', 'a tangent-space normal-map decode'],
  ['mat3 tbn = mat3(T, B, N);', 'a tangent-space normal-map decode'],
  ['pow(max(0.0, dot(n, h)), m)', 'the Blinn-Phong specular power of n·h'],
  ['pow(max(dot(vHalf, n),0.0),m)', 'the Blinn-Phong specular power of n·h'],
  ['pow(dot(normalize(n), h), m)', 'the Blinn-Phong specular power of n·h'],
  ['pow(max(dot(n, normalize(l+v)),0.0),m)', 'the Blinn-Phong specular power of n·h'],
  ['float s = pow(nh, m);', 'the Blinn-Phong specular power of n·h'],
  ['vec3 r = v - 2.0 * dot(n, v) * n;', 'reflect( of a view vector (the mirror direction)'],
  ['vec3 t = texture2D(normalMap, vUv).rgb - 0.5;', 'a tangent-space normal-map decode'],
  ['vec3 t = (texture(normalMap, vUv).xyz - 0.5) * 2.0;', 'a tangent-space normal-map decode'],
  ['mat3 tbn = mat3(normalize(T), normalize(B), N);', 'a tangent-space normal-map decode'],
  ['vec3 n = T * t.x + B * t.y + N * t.z;', 'a tangent-space normal-map decode'],
  ['vec3 t = texture(normalMap, vUv).rgb\n    * 2.0 - 1.0;', 'a tangent-space normal-map decode'],
  ['// spec = pow(max(dot(n, h), 0.0), m);', 'the Blinn-Phong specular power of n·h'],
];
for (const [line, what] of SPELLINGS) {
  test(`GLSL "${line}" in a shader tag or a module is caught`, () => {
    const glsl = line.replace(/\\n/g, '\n');
    assert.ok(whats('x.html', `<script type="x-shader/x-fragment" id="f">\n${glsl}\n</script>`).has(what));
    assert.ok(whats('js/x.js', `const s = \`\n${glsl}\n\`;`).has(what));
    assert.equal(whats('x.html', `<p>${line}</p>`).size, 0, 'prose outside the shader tags is the exercise, not an answer');
  });
}

const INNOCENT = [
  ['js/x.js', 'const m = mirror.reflect(x); // reflect() of v, in a JavaScript comment'],
  ['js/x.js', 'const s = `vec3 c = pow((c + 0.055) / 1.055, vec3(2.4));`;'],
  ['js/x.js', 'const s = `mat3 m = mat3(rotation, scale, offset);`;'],
  ['x.html', '<script type="x-shader/x-fragment" id="f">\nvec3 t = normalize(tangent - n * dot(n, tangent));\n</script>'],
];
for (const [file, text] of INNOCENT) {
  test(`innocent code is not flagged: ${text.slice(0, 60)}`, () => assert.deepEqual([...whats(file, text)], []));
}

test('the stripped lesson pages hold no answer', () => {
  const { kit } = readKitPages(ROOT);
  for (const page of LESSONS) assert.deepEqual(findLeaks(new Map([[page, kit[page]]])), [], page);
});

test('the kit as built ships no answer, and a formula slipped into js/ stops the build at its line', () => {
  const files = kitFiles(ROOT);
  assert.deepEqual(findLeaks(files), []);
  assert.ok(
    ![...files.keys()].some((f) => f.startsWith('research/') || f.startsWith('course/grade/') || f.startsWith('course/kit/')),
    'no research, grader or kit-builder code',
  );
  const tampered = new Map(files);
  tampered.set('js/debug-views.js', `${files.get('js/debug-views.js')}\nconst leak = \`vec3 r = reflect(v, n);\`;\n`);
  const line = String(tampered.get('js/debug-views.js')).split('\n').length - 1;
  assert.throws(() => refuseLeaks(tampered), new RegExp(`js/debug-views\\.js:${line}: reflect\\( of a view vector`));
});
