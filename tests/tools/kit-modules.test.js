// The kit builder's pure parts: stripping solution blocks, and the import
// closure that decides which node_modules files the kit ships. No browser.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { stripSolutions, MarkerError } from '../../course/kit/markers.js';
import { importSpecifiers, importClosure, browserResolver, nodeResolver, importMapOf, inlineModules } from '../../course/kit/closure.js';
import { reachedFiles, kitFiles, buildKit } from '../../course/kit/build.js';
import { readKitPages, onlyShadersDiffer } from '../../course/kit/pages.js';
import { PAGES, LESSONS } from '../../lesson/pages.js';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');

const STRIP_CASES = [
  { name: 'no markers', input: 'a\nb', output: 'a\nb', blocks: 0 },
  {
    name: 'one block',
    input: 'a\n  // TODO x\n  // BEGIN SOLUTION\n  s1\n  s2\n  // END SOLUTION\nb',
    output: 'a\n  // TODO x\nb',
    blocks: 1,
  },
  {
    name: 'two blocks',
    input: '// BEGIN SOLUTION\nx\n// END SOLUTION\nkeep\n// BEGIN SOLUTION\ny\n// END SOLUTION',
    output: 'keep',
    blocks: 2,
  },
  { name: 'marker with a trailing note', input: 'a\n// BEGIN SOLUTION (section 3)\nx\n// END SOLUTION\nb', output: 'a\nb', blocks: 1 },
];

for (const { name, input, output, blocks } of STRIP_CASES) {
  test(`stripSolutions: ${name}`, () => {
    assert.deepEqual(stripSolutions(input, 'p.html'), { text: output, blocks });
  });
}

const BAD_MARKERS = [
  { name: 'END without BEGIN', input: 'a\n// END SOLUTION', line: 2, message: /END SOLUTION without a BEGIN/ },
  {
    name: 'nested BEGIN',
    input: '// BEGIN SOLUTION\n// BEGIN SOLUTION\n// END SOLUTION',
    line: 2,
    message: /cannot nest.*line 1|opened at line 1/,
  },
  { name: 'never closed', input: 'a\nb\n// BEGIN SOLUTION\nx', line: 3, message: /never closed/ },
  { name: 'malformed marker', input: 'a\n/* BEGIN SOLUTION */\nx', line: 2, message: /malformed marker/ },
];

for (const { name, input, line, message } of BAD_MARKERS) {
  test(`stripSolutions refuses ${name}, naming file and line`, () => {
    assert.throws(
      () => stripSolutions(input, 'phong.html'),
      (err) => {
        assert.ok(err instanceof MarkerError);
        assert.equal(err.line, line);
        assert.match(err.message, new RegExp(`^markers: phong\\.html:${line}: `));
        assert.match(err.message, message);
        return true;
      },
    );
  });
}

test('the repository pages strip cleanly and keep their TODO and placeholder', () => {
  const { kit, blocks } = readKitPages(ROOT);
  for (const page of LESSONS) {
    assert.ok(blocks[page] >= 2, `${page} should have a vertex and a fragment solution block`);
    assert.doesNotMatch(kit[page], /SOLUTION/);
    assert.match(kit[page], /TODO/);
    assert.match(kit[page], /vec3\(1\.0, 0\.0, 1\.0\)/, `${page} kit should paint the magenta placeholder`);
  }
  assert.equal(blocks['simpleTexture.html'], 0, 'simpleTexture.html ships complete');
});

// Where the grader swaps hand-ins' shaders (onlyShadersDiffer decides): into the solution page when
// it is the kit page but for the shader text, else into the kit page.
const TAG = (stage, id, text) => `<script type="x-shader/x-${stage}" id="${id}">${text}</script>`;
const SWAP_CASES = [
  {
    name: 'solution blocks inside the shaders only',
    solution: `<p>a</p>\n${TAG('vertex', 'vertexShader', 'v;\n// BEGIN SOLUTION\nx;\n// END SOLUTION\n')}\n${TAG('fragment', 'fragmentShader', 'f;')}\n<script>go()</script>`,
    expect: true,
  },
  {
    name: 'a solution block in the page script',
    solution: `${TAG('vertex', 'vertexShader', 'v;')}\n${TAG('fragment', 'fragmentShader', 'f;')}\n<script>go();\n// BEGIN SOLUTION\nanswer();\n// END SOLUTION\n</script>`,
    expect: false,
  },
  {
    name: 'a solution block around a whole shader tag',
    solution: `${TAG('vertex', 'vertexShader', 'v;')}\n// BEGIN SOLUTION\n${TAG('fragment', 'fragmentShader', 'f;')}\n// END SOLUTION\n<script>go()</script>`,
    expect: false,
  },
];
for (const { name, solution, expect } of SWAP_CASES) {
  test(`onlyShadersDiffer: ${name} -> ${expect}`, () => {
    assert.equal(onlyShadersDiffer(stripSolutions(solution, 'p.html').text, solution), expect);
  });
}

test('onlyShadersDiffer holds for every repository page, so the grader draws hand-ins on the reference pages', () => {
  const { kit, solution } = readKitPages(ROOT);
  for (const page of Object.keys(kit)) assert.ok(onlyShadersDiffer(kit[page], solution[page]), page);
});

const SPECIFIERS = [
  { name: 'named import', source: "import { a } from './a.js';", expect: ['./a.js'] },
  { name: 'multi-line import', source: "import {\n  a,\n  b,\n} from 'three';", expect: ['three'] },
  { name: 'side-effect import', source: "import './side.js';", expect: ['./side.js'] },
  { name: 're-export', source: 'export * from \'./x.js\';\nexport { y } from "./y.js";', expect: ['./x.js', './y.js'] },
  { name: 'dynamic import of a literal', source: "const m = await import('./lazy.js');", expect: ['./lazy.js'] },
  { name: 'commented-out imports are ignored', source: "// import x from './no.js';\n/* import y from './no2.js'; */", expect: [] },
  { name: 'a plain export is not an import', source: 'export { a, b };\nexport default 3;', expect: [] },
];

for (const { name, source, expect } of SPECIFIERS) {
  test(`importSpecifiers: ${name}`, () => {
    assert.deepEqual(importSpecifiers(source), expect);
  });
}

test('browserResolver maps bare names and prefixes through the import map, and refuses unmapped ones', () => {
  const resolve = browserResolver({ imports: { three: './nm/three.js', 'three/addons/': './nm/jsm/' } }, '/kit');
  assert.equal(resolve('three', '/kit/js/a.js'), '/kit/nm/three.js');
  assert.equal(resolve('three/addons/controls/O.js', '/kit/js/a.js'), '/kit/nm/jsm/controls/O.js');
  assert.equal(resolve('./b.js', '/kit/js/a.js'), '/kit/js/b.js');
  assert.throws(() => resolve('lodash', '/kit/js/a.js'), /closure: .*'lodash'.*import map/);
});

test('the closure of the lesson pages reaches three.core.js and the addons js/ imports, nothing unrelated', () => {
  const { kit } = readKitPages(ROOT);
  const files = reachedFiles(ROOT, kit);
  for (const expected of [
    'node_modules/three/build/three.module.js',
    'node_modules/three/build/three.core.js',
    'node_modules/three/examples/jsm/controls/OrbitControls.js',
    'node_modules/three/examples/jsm/loaders/OBJLoader.js',
    'node_modules/three/examples/jsm/helpers/VertexNormalsHelper.js',
    'node_modules/three/examples/jsm/utils/BufferGeometryUtils.js',
    'node_modules/lil-gui/dist/lil-gui.esm.js',
    'node_modules/fflate/esm/browser.js',
    'node_modules/fflate/esm/index.mjs',
    'node_modules/three/LICENSE',
    // A scoped package's licence is named only in its package manifest (ISC).
    'node_modules/@shaderfrog/glsl-parser/package.json',
  ]) {
    assert.ok(files.includes(expected), `the kit should ship ${expected}`);
  }
  assert.ok(!files.includes('node_modules/three/build/three.webgpu.js'), 'the kit should not ship three.webgpu.js');
  assert.deepEqual(
    files.filter((f) => !f.startsWith('node_modules/')),
    [],
    'only node_modules files are computed: the project files are the shipped tree',
  );
});

test('importClosure follows inline modules and reports a missing file by name', () => {
  const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'shader-lab-closure-'));
  try {
    fs.writeFileSync(path.join(tmp, 'a.js'), "import './b.js';\n");
    fs.writeFileSync(path.join(tmp, 'b.js'), "export * from './c.js';\n");
    fs.writeFileSync(path.join(tmp, 'c.js'), 'export const c = 1;\n');
    const page = path.join(tmp, 'p.html');
    const html = '<script type="module">import "./a.js";</script>';
    const files = importClosure(
      inlineModules(html).map((source) => ({ file: page, source })),
      browserResolver(importMapOf(html), tmp),
    );
    assert.deepEqual(
      files.map((f) => path.basename(f)),
      ['a.js', 'b.js', 'c.js'],
    );
    fs.rmSync(path.join(tmp, 'c.js'));
    assert.throws(
      () => importClosure([{ file: path.join(tmp, 'a.js') }], browserResolver({}, tmp)),
      /c\.js is imported but does not exist/,
    );
  } finally {
    fs.rmSync(tmp, { recursive: true, force: true });
  }
});

test('nodeResolver finds fflate through its package exports and skips built-ins', () => {
  const resolve = nodeResolver(ROOT);
  assert.equal(resolve('fflate', path.join(ROOT, 'handin/bundle.js')), path.join(ROOT, 'node_modules/fflate/esm/index.mjs'));
  assert.equal(resolve('node:fs', 'x'), null);
  assert.equal(resolve('module', 'x'), null);
});

test('kitFiles: no file of the kit holds a solution marker, and the pages are the stripped ones', () => {
  const files = kitFiles(ROOT);
  for (const [name, content] of files) {
    if (/\.(html|js|json|md|css)$/.test(name)) assert.doesNotMatch(String(content), /BEGIN SOLUTION/, name);
  }
  assert.ok(files.has('handin/kit-manifest.json'));
  assert.ok(files.has('README.md') && /python3 -m http\.server 8000/.test(files.get('README.md')));
  const manifest = JSON.parse(files.get('handin/kit-manifest.json'));
  assert.deepEqual(Object.keys(manifest.pages), ['phong.html', 'envMapping.html', 'normalMapping.html']);
  assert.doesNotMatch(manifest.pages['phong.html'].blanked, /gl_FragColor/, 'the manifest stores pages with their shaders blanked');
});

test('buildKit with a bad marker fails naming the file and line, and leaves the old kit untouched', async () => {
  const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'shader-lab-kit-bad-'));
  try {
    const root = path.join(tmp, 'root');
    const out = path.join(tmp, 'dist');
    fs.mkdirSync(root);
    for (const page of PAGES) {
      fs.writeFileSync(path.join(root, page), fs.readFileSync(path.join(ROOT, page), 'utf8'));
    }
    const phong = fs.readFileSync(path.join(root, 'phong.html'), 'utf8').split('\n');
    const end = phong.findIndex((l) => /END SOLUTION/.test(l));
    phong.splice(end, 1); // the first block now runs into the second one's BEGIN
    fs.writeFileSync(path.join(root, 'phong.html'), phong.join('\n'));
    const begins = phong.map((l, i) => (/BEGIN SOLUTION/.test(l) ? i + 1 : 0)).filter(Boolean);
    fs.mkdirSync(path.join(out, 'practica03-kit'), { recursive: true });
    fs.writeFileSync(path.join(out, 'practica03-kit', 'old.txt'), 'previous kit');
    await assert.rejects(
      buildKit({ root, out }),
      new RegExp(`phong\\.html:${begins[1]}: BEGIN SOLUTION inside the block opened at line ${begins[0]}`),
    );
    assert.deepEqual(fs.readdirSync(out), ['practica03-kit'], 'no temporary folder or zip left behind');
    assert.equal(fs.readFileSync(path.join(out, 'practica03-kit', 'old.txt'), 'utf8'), 'previous kit');
  } finally {
    fs.rmSync(tmp, { recursive: true, force: true });
  }
});
