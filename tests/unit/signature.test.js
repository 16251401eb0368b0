// The self-check's naming from the kit's signatures (lookalikes), on made-up cells: a page is
// named the set of mistakes whose cells add up to its own, judged as its scenes were judged
// (the grader's figures, or the comparison across renderers'), and nothing else.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { cellDiffs, encodeCells, decodeCells, CELL } from '../../lesson/signature.js';
import { lookalikes, lookalikeLines, namedIds } from '../../lesson/lookalike-search.js';
import { ACROSS_RENDERERS } from '../../lesson/metric-across.js';
import { judgeNaming } from '../../course/grade/calibration-naming.js';

const N = 12; // cells a scene
// Cells that are `value` on the cells `at` and 0 elsewhere.
const cells = (at, value = 20) => Float32Array.from({ length: N }, (_, i) => (at.includes(i) ? value : 0));
const add = (...list) => list.reduce((a, b) => a.map((v, i) => v + b[i]));
const FAILS = { offShare: 0.05, meanDiff: 3, across: { offShare: 0.05, meanDiff: 3 } };
const PASSES = { offShare: 0, meanDiff: 0, across: { offShare: 0, meanDiff: 0 } };
// A grader's failure that the comparison across renderers does not see (fine detail).
const FINE = { offShare: 0.01, meanDiff: 0.6, across: { offShare: 0, meanDiff: 0.2 } };
const entry = (id, scenes) => ({ id, name: { es: id, en: id }, what: { es: `qué ${id}`, en: `what ${id}` }, scenes });
const ENTRIES = [
  entry('a', { one: { ...FAILS, cells: cells([0, 1, 2]) }, two: { ...FAILS, cells: cells([0, 1]) } }),
  entry('b', { one: { ...FAILS, cells: cells([6, 7]) }, two: { ...PASSES, cells: cells([]) } }),
  entry('b-same', { one: { ...FAILS, cells: cells([6, 7]) }, two: { ...PASSES, cells: cells([]) } }),
  entry('c', { one: { ...FAILS, cells: cells([9, 10], -30) }, two: { ...FINE, cells: cells([11], 2) } }),
  entry('d', { one: { ...FAILS, cells: cells([3, 4, 5], 15) }, two: { ...FAILS, cells: cells([3]) } }),
];
const page = (one, two) => [
  { name: 'one', pass: !one, cells: one },
  { name: 'two', pass: !two, cells: two },
];
const noise = (list, amount) => list.map((v, i) => v + amount * Math.sin(7 * i + 1));

const CASES = [
  ['one mistake is named as itself', page(cells([0, 1, 2]), cells([0, 1])), {}, [['a']]],
  ["one mistake under another renderer's noise", page(noise(cells([0, 1, 2]), 2), noise(cells([0, 1]), 2)), ACROSS_RENDERERS, [['a']]],
  [
    'two mistakes made together are named together',
    page(add(cells([0, 1, 2]), cells([3, 4, 5], 15)), add(cells([0, 1]), cells([3]))),
    {},
    [['a'], ['d']],
  ],
  // In the order the explaining-away takes them, the largest part first that takes the page closer
  // on both scenes it shows on: c's small part of scene two stands out once d's is explained.
  [
    'three together',
    page(add(cells([0, 1, 2]), cells([3, 4, 5], 15), cells([9, 10], -30)), add(cells([0, 1]), cells([3]), cells([11], 2))),
    ACROSS_RENDERERS,
    [['a'], ['d'], ['c']],
  ],
  ['two that draw the same are named as one or the other', page(cells([6, 7]), null), {}, [['b', 'b-same']]],
  // c fails scene two under the grader's rule only: across renderers the page passing it is no contradiction.
  [
    'a failure only the grader sees does not rule a mistake out across renderers',
    page(cells([9, 10], -30), null),
    ACROSS_RENDERERS,
    [['c']],
  ],
  ['...but does under the grader', page(cells([9, 10], -30), null), {}, []],
  ['a difference no mistake makes names nothing', page(cells([0, 5, 8, 11], -40), cells([2, 5], 25)), {}, []],
  ['a correct page is not compared', page(null, null), {}, null],
];

for (const [name, results, limits, expected] of CASES) {
  test(`lookalikes: ${name}`, () => {
    const found = lookalikes({ entries: ENTRIES, results, limits });
    assert.deepEqual(found && namedIds(found), expected);
  });
}

// An entry the catalogue declares draws what b and d draw beside c (its `equivalent`, as the kit ships it).
const EQUIVALENT = [
  ...ENTRIES,
  {
    ...entry('e', { one: { ...FAILS, cells: cells([8]) }, two: { ...PASSES, cells: cells([]) } }),
    equivalent: [{ set: ['b', 'd'], with: ['c'] }],
  },
];
const EQUIVALENT_CASES = [
  [
    'a declared equivalent set is named beside the entry, its `with` named too',
    page(add(cells([8]), cells([9, 10], -30)), null),
    [['c'], ['e', 'b+d']],
  ],
  ['...and not without it', page(cells([8]), null), [['e']]],
];
for (const [name, results, expected] of EQUIVALENT_CASES) {
  test(`lookalikes: ${name}`, () => {
    assert.deepEqual(namedIds(lookalikes({ entries: EQUIVALENT, results, limits: ACROSS_RENDERERS })), expected);
  });
}

// An entry that explains a page's larger scene and leaves its smaller one further off than the
// solution does: close in sum, yet no explanation of the scene it misses.
const LARGER = [
  ...ENTRIES,
  entry('big', { one: { ...FAILS, cells: cells([0, 1, 2, 3, 4, 5], 40) }, two: { ...FAILS, cells: cells([0], 10) } }),
];
const LARGER_CASES = [
  [
    'a set closer in sum but further off than the solution on one failing scene is not named',
    page(cells([0, 1, 2, 3, 4, 5], 40), cells([6], 10)),
    [],
  ],
  ['...and is where it comes closer on every one', page(cells([0, 1, 2, 3, 4, 5], 40), add(cells([0], 10), cells([6], 2))), [['big']]],
];
// A second entry that explains what the first leaves of one scene only (the rest the cells' sum
// cannot predict of mistakes that compound) and is further off on the other is not a member.
const ONE_SCENE = [...ENTRIES, entry('spot', { one: { ...FAILS, cells: cells([8], 15) }, two: { ...FAILS, cells: cells([4], -5) } })];
const ONE_SCENE_CASES = [
  [
    'an entry closer in sum but on one of the two failing scenes it shows on is not added',
    page(add(cells([0, 1, 2]), cells([8], 15)), cells([0, 1])),
    [['a']],
  ],
  ['...and is when closer on both', page(add(cells([0, 1, 2]), cells([8], 15)), add(cells([0, 1]), cells([4], -5))), [['a'], ['spot']]],
];
for (const [name, results, expected] of ONE_SCENE_CASES) {
  test(`lookalikes: ${name}`, () => assert.deepEqual(namedIds(lookalikes({ entries: ONE_SCENE, results })), expected));
}

for (const [name, results, expected] of LARGER_CASES) {
  test(`lookalikes: ${name}`, () => assert.deepEqual(namedIds(lookalikes({ entries: LARGER, results })), expected));
}

test('lookalikeLines: a declared equivalent set is said as another option, its members with "+", each with what to check', () => {
  const found = lookalikes({ entries: EQUIVALENT, results: page(add(cells([8]), cells([9, 10], -30)), null), limits: ACROSS_RENDERERS });
  const [line, ...what] = lookalikeLines(found);
  assert.equal(line.en, 'Looks like known mistakes: “c” and “e” or “b” + “d”.');
  assert.equal(line.es, 'Parecen errores conocidos: «c» y «e» o «b» + «d».');
  assert.deepEqual(
    what.map((w) => w.en),
    ['what c', 'what e', 'what b', 'what d'],
  );
});

// The calibration's judgement of a naming: a group is right when all its single names are one
// mistake made, or one of its declared sets is mistakes made.
const JUDGED = [
  ['the set made', [['a'], ['b']], ['a', 'b'], 'right'],
  ['a part of it', [['a']], ['a', 'b'], 'part'],
  ['a mistake not made', [['a'], ['c']], ['a', 'b'], 'wrong'],
  ['look-alikes of two mistakes', [['a', 'c']], ['a'], 'wrong'],
  ['a declared set, made', [['e', 'b+d'], ['c']], ['b', 'c', 'd'], 'right'],
  ['a declared set, the entry made', [['e', 'b+d'], ['c']], ['c', 'e'], 'right'],
  ['a declared set, half made', [['e', 'b+d'], ['c']], ['b', 'c'], 'wrong'],
  ['nothing named', [], ['a'], 'none'],
  ['a page that passes', null, ['a'], 'passes'],
];
for (const [name, named, truth, expected] of JUDGED) {
  test(`judgeNaming: ${name}`, () => assert.equal(judgeNaming(named, truth), expected));
}

test('lookalikeLines: a set is said with "and", look-alikes with "or", each with what to check', () => {
  const found = lookalikes({ entries: ENTRIES, results: page(add(cells([0, 1, 2]), cells([6, 7])), cells([0, 1])) });
  const [line, ...what] = lookalikeLines(found);
  assert.equal(line.en, 'Looks like known mistakes: “a” and “b” or “b-same”.');
  assert.equal(line.es, 'Parecen errores conocidos: «a» y «b» o «b-same».');
  assert.deepEqual(
    what.map((w) => w.en),
    ['what a', 'what b', 'what b-same'],
  );
});

test('cellDiffs leaves out the outline band, and the cells survive their encoding', () => {
  const size = 2 * CELL;
  const solid = (rgb) => ({
    width: size,
    height: size,
    data: Uint8Array.from({ length: size * size * 4 }, (_, i) => (i % 4 === 3 ? 255 : rgb[i % 4])),
  });
  const reference = solid([200, 100, 50]);
  const image = solid([210, 100, 50]);
  // The clear colour on the left column of the image only: its band is skipped in both.
  for (let y = 0; y < size; y++) image.data.set([0x70, 0x70, 0x80], y * size * 4);
  const diffs = cellDiffs(reference, image);
  assert.deepEqual([...diffs.filter((_, i) => i % 3 === 0)], [10, 10, 10, 10]);
  assert.deepEqual([...decodeCells(encodeCells(diffs))].map(Math.round), [...diffs]);
});
