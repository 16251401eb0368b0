// The "something else differs" wording (remainderText, remainderWhere): in every kind, region and
// language it says where and of which kind without a word of a known mistake's name, so neither a
// reader nor a tool reading grades.csv's reason takes it for a mistake named.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { remainderText } from '../../course/grade/remainder.js';
import { MISTAKES } from '../../course/mistakes/catalogue.js';

// Words any sentence has; the rest of a name's words say which mistake it is.
const COMMON = new Set(
  'the a an to of in on by at as with and not no up too all from de la el en y del al un con por sin dos también'.split(' '),
);
const words = (text) =>
  text
    .toLowerCase()
    .split(/[^a-z0-9·áéíóúñ²]+/u)
    .filter((w) => w && !COMMON.has(w));
const NAME_WORDS = new Set(MISTAKES.flatMap((m) => [...words(m.name.en), ...words(m.name.es)]));

const KINDS = ['brighter', 'darker', 'colour', 'mirrored'];
const REGIONS = ['highlights', 'away', 'all'];
const cases = ['phong.html', 'envMapping.html', 'normalMapping.html'].flatMap((page) =>
  KINDS.flatMap((kind) => REGIONS.map((region) => ({ page, kind, region }))),
);

for (const lang of ['en', 'es'])
  test(`the remainder's words in ${lang} name no known mistake`, () => {
    for (const { kind, region } of cases) {
      const rest = { scenes: ['default', 'rough'], kind, region, variable: 'v' };
      const text = remainderText(rest, lang);
      // The variable is the shader's own identifier, said as the Inspect folder lists it.
      const named = words(text.replace(/\(.*\)/, '')).filter((w) => NAME_WORDS.has(w));
      assert.deepEqual(named, [], `${kind}, ${region}: "${text}"`);
    }
  });
