// The hand-in's pure modules, shared by the hand-in page, its CLI and the
// grader: shader tags, line diffs, the readme, the zip. No browser.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { unzipSync, strFromU8 } from 'fflate';
import { findShaderTags, blankShaders, replaceShaders, outsideShaders, unsafeShaderText } from '../../lesson/shader-tags.js';
import { lineChanges, outsideChanges, lineRanges, describeChanges } from '../../lesson/line-diff.js';
import { readmeProblems, formatReadme, parseReadme, parseHours } from '../../lesson/readme.js';
import { buildHandin } from '../../handin/bundle.js';
import { handinFileName, parseGroup } from '../../lesson/naming.js';

const PAGE = [
  '<html><body>', // 1
  '<script type="x-shader/x-vertex" id="vertexShader">', // 2
  'void main() {', // 3
  '}', // 4
  '</script>', // 5
  '<script type="x-shader/x-fragment" id="fragmentShader">void main() { gl_FragColor = vec4(1.0); }</script>', // 6
  '<script type="module">startLab({});</script>', // 7
  '</body></html>', // 8
].join('\n');

test('findShaderTags: ids, stages, text and the HTML line where the text starts', () => {
  const tags = findShaderTags(PAGE);
  assert.deepEqual(
    tags.map((t) => [t.id, t.stage, t.line]),
    [
      ['vertexShader', 'vertex', 2],
      ['fragmentShader', 'fragment', 6],
    ],
  );
  assert.equal(tags[0].text, '\nvoid main() {\n}\n');
  assert.equal(PAGE.slice(tags[1].start, tags[1].end), tags[1].text);
});

test('blankShaders and replaceShaders touch only the shader tags', () => {
  const blank = blankShaders(PAGE);
  assert.doesNotMatch(blank, /void main/);
  assert.match(blank, /startLab/);
  const composed = replaceShaders(blank, { vertexShader: 'V', fragmentShader: 'F' });
  assert.equal(composed, PAGE.replace('\nvoid main() {\n}\n', 'V').replace('void main() { gl_FragColor = vec4(1.0); }', 'F'));
  assert.throws(() => replaceShaders(PAGE, { vertexShader: 'V' }), /no text for the shader tag id="fragmentShader"/);
});

test('outsideShaders: n tags give n + 1 parts, each with the line it starts on', () => {
  assert.deepEqual(
    outsideShaders(PAGE).map((p) => p.line),
    [1, 5, 6],
  );
});

const UNSAFE = [
  { text: 'void main() {}', why: null },
  { text: 'void main() {} </script><script>alert(1)</script>', why: /script/ },
  { text: '// <!-- <script>', why: /script|<!--/ },
  { text: '// a comment <!-- nothing', why: /<!--/ },
];
for (const { text, why } of UNSAFE) {
  test(`unsafeShaderText(${JSON.stringify(text.slice(0, 30))})`, () => {
    const result = unsafeShaderText(text);
    if (why === null) assert.equal(result, null);
    else assert.match(result, why);
  });
}

const DIFFS = [
  { name: 'same', a: 'x\ny', b: 'x\ny', expect: [] },
  {
    name: 'one line changed',
    a: 'x\ny\nz',
    b: 'x\nY\nz',
    expect: [
      ['added', 2],
      ['removed', 2],
    ],
  },
  { name: 'line added', a: 'x\nz', b: 'x\ny\nz', expect: [['added', 2]] },
  { name: 'line removed', a: 'x\ny\nz', b: 'x\nz', expect: [['removed', 2]] },
];
for (const { name, a, b, expect } of DIFFS) {
  test(`lineChanges: ${name}`, () => {
    assert.deepEqual(
      lineChanges(a, b)
        .map((c) => [c.kind, c.line])
        .sort(),
      expect.sort(),
    );
  });
}

test('outsideChanges ignores longer shaders and reports edits at the hand-in page line', () => {
  const student = PAGE.replace('void main() {\n}', 'void main() {\n  // more\n  // lines\n}').replace(
    'startLab({});',
    'startLab({ hacked: 1 });',
  );
  const changes = outsideChanges(blankShaders(PAGE), student);
  assert.deepEqual(
    changes.map((c) => [c.kind, c.line]),
    [
      ['added', 9],
      ['removed', 7],
    ],
  );
  assert.match(describeChanges(changes), /line 9 added or changed; line 7 of the kit removed or changed/);
  assert.deepEqual(outsideChanges(PAGE, PAGE.replace('gl_FragColor = vec4(1.0);', 'gl_FragColor = vec4(0.5);')), []);
});

test('lineRanges joins runs', () => {
  assert.equal(lineRanges([7, 3, 4, 5, 10]), 'lines 3-5, 7, 10');
  assert.equal(lineRanges([2]), 'line 2');
});

const GOOD = {
  group: '7',
  authors: [
    { name: 'Ana García', hours: '10,5' },
    { name: 'Luis', hours: '8' },
  ],
  decisions: 'Ninguna.',
  sources: 'Solo el guion.',
};
const README_CASES = [
  { name: 'complete', fields: GOOD, problems: [] },
  { name: 'no group', fields: { ...GOOD, group: '' }, problems: [/group number/] },
  { name: 'group not a number', fields: { ...GOOD, group: 'siete' }, problems: [/group number/] },
  { name: 'no authors', fields: { ...GOOD, authors: [{ name: '', hours: '' }] }, problems: [/At least one author/] },
  { name: 'author without hours', fields: { ...GOOD, authors: [{ name: 'Ana', hours: '' }] }, problems: [/Ana: hours/] },
  {
    name: 'hours not a number',
    fields: { ...GOOD, authors: [{ name: 'Ana', hours: 'mucho' }] },
    problems: [/hours spent must be a number/],
  },
  { name: 'hours without a name', fields: { ...GOOD, authors: [{ name: '', hours: '3' }] }, problems: [/Author 1: the name/] },
  { name: 'no decisions', fields: { ...GOOD, decisions: '  ' }, problems: [/Design decisions/] },
  { name: 'no sources', fields: { ...GOOD, sources: '' }, problems: [/Sources consulted/] },
];
for (const { name, fields, problems } of README_CASES) {
  test(`readmeProblems: ${name}`, () => {
    const found = readmeProblems(fields);
    assert.equal(found.length, problems.length, JSON.stringify(found));
    problems.forEach((re, i) => {
      assert.match(found[i].en, re);
      assert.ok(found[i].es.length > 0, 'every problem is also said in Spanish');
    });
  });
}

test('formatReadme and parseReadme round-trip the fields', () => {
  const text = formatReadme(GOOD);
  assert.match(text, /^# VID práctica 03 — Grupo 07/);
  assert.deepEqual(parseReadme(text), {
    group: 7,
    authors: [
      { name: 'Ana García', hours: 10.5 },
      { name: 'Luis', hours: 8 },
    ],
    decisions: 'Ninguna.',
    sources: 'Solo el guion.',
  });
  assert.equal(parseHours('12.5 h'), 12.5);
  assert.ok(Number.isNaN(parseHours('doce')));
});

test('hand-in names and groups', () => {
  assert.equal(handinFileName(7), 'VID_practica03_Grupo07.zip');
  assert.equal(handinFileName('123'), 'VID_practica03_Grupo123.zip');
  assert.equal(parseGroup(' 07 '), 7);
  assert.equal(parseGroup('0'), null);
  assert.throws(() => handinFileName('x'), /group must be a number/);
});

const lessonPages = () => Object.fromEntries(['phong.html', 'envMapping.html', 'normalMapping.html'].map((p) => [p, PAGE]));

test('buildHandin: exactly the three lesson pages and README.md, named for the group', () => {
  const { fileName, bytes, problems } = buildHandin({
    group: '7',
    pages: { ...lessonPages(), 'simpleTexture.html': PAGE },
    readme: formatReadme(GOOD),
    manifest: null,
  });
  assert.deepEqual(problems, []);
  assert.equal(fileName, 'VID_practica03_Grupo07.zip');
  const entries = unzipSync(bytes);
  assert.deepEqual(Object.keys(entries).sort(), ['README.md', 'envMapping.html', 'normalMapping.html', 'phong.html']);
  assert.equal(strFromU8(entries['phong.html']), PAGE);
});

const REFUSALS = [
  { name: 'a missing page', pages: () => ({ ...lessonPages(), 'phong.html': undefined }), expect: /phong\.html was not found/ },
  {
    name: 'a page without shader tags',
    pages: () => ({ ...lessonPages(), 'phong.html': '<html></html>' }),
    expect: /phong\.html: the shader tags/,
  },
  { name: 'an empty readme', pages: lessonPages, readme: '', expect: /At least one author/ },
  { name: 'a readme for another group', pages: lessonPages, readme: formatReadme({ ...GOOD, group: '8' }), expect: /readme says group 8/ },
];
for (const { name, pages, readme = formatReadme(GOOD), expect } of REFUSALS) {
  test(`buildHandin refuses ${name}`, () => {
    const result = buildHandin({ group: '7', pages: pages(), readme });
    assert.equal(result.bytes, null);
    assert.ok(
      result.problems.some((p) => expect.test(p.en)),
      JSON.stringify(result.problems),
    );
  });
}

test('buildHandin warns about changes outside the shaders, against the kit manifest', () => {
  const manifest = { pages: Object.fromEntries(Object.keys(lessonPages()).map((p) => [p, { blanked: blankShaders(PAGE) }])) };
  const pages = { ...lessonPages(), 'envMapping.html': PAGE.replace('startLab({});', 'startLab({ x: 1 });') };
  const { bytes, warnings } = buildHandin({ group: '7', pages, readme: formatReadme(GOOD), manifest });
  assert.ok(bytes, 'a change outside the shaders does not stop the hand-in');
  assert.equal(warnings.length, 1);
  assert.match(warnings[0].en, /envMapping\.html: there are changes outside the shaders \(line 7/);
});
