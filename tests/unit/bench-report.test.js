// The bench writes its tables between two markers of RESULTS.md and of its README, so the
// sections people wrote around them (RESULTS' "Test suite", "Figures behind the code") survive
// `npm run bench`.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import { spliceResults } from '../../research/bench/report.js';

const BEGIN = '<!-- bench results: begin (written by npm run bench) -->';
const END = '<!-- bench results: end -->';

const CASES = [
  ['a new document is the marked results', null, `${BEGIN}\nnew\n${END}\n`],
  [
    'text before and after the markers stays',
    `# Head\n${BEGIN}\nold\n${END}\n\n## Mine\nkept\n`,
    `# Head\n${BEGIN}\nnew\n${END}\n\n## Mine\nkept\n`,
  ],
  ['an empty results section is filled', `${BEGIN}\n${END}\ntail\n`, `${BEGIN}\nnew\n${END}\ntail\n`],
];

for (const [name, doc, expected] of CASES) {
  test(`spliceResults: ${name}`, () => assert.equal(spliceResults(doc, 'new\n'), expected));
}

test('spliceResults: a document without the markers is refused, naming them', () => {
  assert.throws(() => spliceResults('# Results\n', 'new\n'), /bench\/report: .*add the two markers/);
  assert.throws(() => spliceResults(`${END}\n${BEGIN}\n`, 'new\n'), /no '<!-- bench results: begin/);
});

test('the repository RESULTS.md and bench README carry the markers, with hand-written sections outside them', () => {
  for (const file of ['research/bench/RESULTS.md', 'research/bench/README.md']) {
    const text = fs.readFileSync(new URL(`../../${file}`, import.meta.url), 'utf8');
    assert.equal(spliceResults(text, 'x\n').includes('x\n'), true, file);
  }
  const results = fs.readFileSync(new URL('../../research/bench/RESULTS.md', import.meta.url), 'utf8');
  assert.ok(results.indexOf('## Test suite') > results.indexOf(END), 'the Test suite section sits after the bench results');
});
