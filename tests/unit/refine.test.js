// The diagnosis's last steps on made-up renders (course/grade/refine.js): a member that changes
// nothing the student's page shows is not named, and a set the catalogue says may stand in for a
// part of the one found (SWAPS) is drawn and named beside it when it explains the page as well.
import test from 'node:test';
import assert from 'node:assert/strict';
import { compareImages } from '../../lesson/metric.js';
import { mistake, canCombine } from '../../course/mistakes/catalogue.js';
import { SWAPS, swapsOf } from '../../course/mistakes/lookalikes.js';
import { refine, thinMember, MAX_NEEDED, MAX_SWAPS, CONFIRM } from '../../course/grade/refine.js';
import { alternativesOf } from '../../course/grade/alternatives.js';

const SIZE = 32;
const SCENES = ['one', 'two'];

// A render: grey, with each change (a square of its own brightness and place, per scene) added.
function render(changes) {
  return Object.fromEntries(
    SCENES.map((scene, k) => {
      const data = new Uint8ClampedArray(SIZE * SIZE * 4).fill(100);
      for (let i = 3; i < data.length; i += 4) data[i] = 255;
      for (const c of changes) {
        const [x0, y0, add] = c[k];
        for (let y = y0; y < y0 + 8; y++)
          for (let x = x0; x < x0 + 8; x++) for (let ch = 0; ch < 3; ch++) data[(y * SIZE + x) * 4 + ch] += add;
      }
      return [scene, { width: SIZE, height: SIZE, data }];
    }),
  );
}

// Each entry's change on the two scenes; `same` draws what `as` draws.
const CHANGES = {
  'phong-no-exposure': [
    [0, 0, 60],
    [0, 0, 60],
  ],
  'phong-inverse-distance': [
    [16, 16, 50],
    [16, 0, 50],
  ],
  'phong-l-not-normalised': [
    [16, 16, 50],
    [16, 0, 50],
  ],
  'phong-h-not-normalised': [
    [0, 16, 0],
    [0, 16, 0],
  ],
  'phong-no-specular': [
    [8, 8, 40],
    [8, 8, 40],
  ],
};

function world(changes = CHANGES) {
  const reference = render([]);
  const imagesOf = (ids) => render(ids.map((id) => changes[id]));
  const pool = Object.keys(changes).map((id) => ({ entry: mistake(id), images: imagesOf([id]) }));
  const drawn = [];
  const draw = async (entries) => {
    drawn.push(entries.map((m) => m.id));
    return imagesOf(entries.map((m) => m.id));
  };
  return { reference, imagesOf, pool, draw, drawn };
}

// Explained when every scene passes against the student's, else nothing.
const judgeFor = (student) => (_, images) => (SCENES.every((n) => compareImages(images[n], student[n]).pass) ? 'explained' : 'none');
const ids = (options) => options.map((o) => o.set.map((m) => m.id).sort());

test('a member that changes nothing the page shows is not named', async () => {
  const w = world();
  const student = w.imagesOf(['phong-no-exposure']);
  const set = ['phong-no-exposure', 'phong-h-not-normalised'].map(mistake);
  const { options } = await refine({ set, images: w.imagesOf(set.map((m) => m.id)), student, ...w, judge: judgeFor(student) });
  assert.deepEqual(ids(options), [['phong-no-exposure']]);
});

test('a member the page shows is kept', async () => {
  const w = world();
  const student = w.imagesOf(['phong-no-exposure', 'phong-no-specular']);
  const set = ['phong-no-exposure', 'phong-no-specular'].map(mistake);
  const { options } = await refine({ set, images: student, student, ...w, judge: judgeFor(student) });
  assert.deepEqual(ids(options), [['phong-no-exposure', 'phong-no-specular']]);
});

test('a set that stands in for a part of the one found, and explains the page as well, is named beside it', async () => {
  const w = world();
  const student = w.imagesOf(['phong-l-not-normalised', 'phong-no-exposure']);
  const set = ['phong-inverse-distance', 'phong-no-exposure'].map(mistake);
  const { options } = await refine({ set, images: student, student, ...w, judge: judgeFor(student) });
  assert.deepEqual(ids(options), [
    ['phong-inverse-distance', 'phong-no-exposure'],
    ['phong-l-not-normalised', 'phong-no-exposure'],
  ]);
});

test('a stand-in the page tells apart is not named', async () => {
  const w = world({ ...CHANGES, 'phong-l-not-normalised': CHANGES['phong-no-specular'] });
  const student = w.imagesOf(['phong-inverse-distance', 'phong-no-exposure']);
  const set = ['phong-inverse-distance', 'phong-no-exposure'].map(mistake);
  const { options } = await refine({ set, images: student, student, ...w, judge: judgeFor(student) });
  assert.deepEqual(ids(options), [['phong-inverse-distance', 'phong-no-exposure']]);
});

test('a stand-in with a better verdict is named first, the set found not at all', async () => {
  const w = world();
  const student = w.imagesOf(['phong-l-not-normalised']);
  const set = [mistake('phong-inverse-distance')];
  // The judge prefers the stand-in (as when it explains and the set found is only a part).
  const judge = (members) => (members[0].id === 'phong-l-not-normalised' ? 'explained' : 'part');
  const { options } = await refine({ set, images: student, student, ...w, judge });
  assert.deepEqual(ids(options), [['phong-l-not-normalised']]);
});

// A drawing that stops at the first scene `keep` says no to decides what one drawing every scene
// decides, on fewer scenes: the sets without a member stop once the member shows needed, the
// stand-ins once they cannot be judged as the set found is.
const STOPPING = [
  { student: ['phong-no-exposure'], set: ['phong-no-exposure', 'phong-h-not-normalised'] },
  { student: ['phong-no-exposure', 'phong-no-specular'], set: ['phong-no-exposure', 'phong-no-specular'] },
  { student: ['phong-l-not-normalised', 'phong-no-exposure'], set: ['phong-inverse-distance', 'phong-no-exposure'] },
  { student: ['phong-no-specular', 'phong-no-exposure'], set: ['phong-no-specular', 'phong-no-exposure', 'phong-inverse-distance'] },
];
for (const { student: made, set: ids0 } of STOPPING) {
  test(`refine decides the same when drawings stop early: ${ids0.join(' + ')} for ${made.join(' + ')}`, async () => {
    const outcome = async (stopping) => {
      const w = world();
      const student = w.imagesOf(made);
      let scenes = 0;
      const draw = async (entries, { keep } = {}) => {
        const images = w.imagesOf(entries.map((m) => m.id));
        for (const n of SCENES) {
          scenes++;
          if (stopping && keep && !keep(n, images[n])) return null;
        }
        return images;
      };
      const reach = (verdict) => (verdict === 'explained' ? (n, image) => compareImages(image, student[n]).pass : null);
      const set = ids0.map(mistake);
      const { options } = await refine({ set, images: w.imagesOf(ids0), student, ...w, draw, judge: judgeFor(student), reach });
      return { options: ids(options), scenes };
    };
    const [whole, stopped] = [await outcome(false), await outcome(true)];
    assert.deepEqual(stopped.options, whole.options);
    assert.ok(stopped.scenes <= whole.scenes, `${stopped.scenes} scenes against ${whole.scenes}`);
    saved.push(whole.scenes - stopped.scenes);
  });
}
const saved = [];
test('drawings that stop early draw fewer scenes somewhere in the table', () => {
  assert.equal(saved.length, STOPPING.length);
  assert.ok(
    saved.some((n) => n > 0),
    `${saved}`,
  );
});

test('two members that stand in for two others only together: both swapped at once are drawn and named beside the set', async () => {
  // 1/r draws what l not normalised draws here, and exposure left out nearly what no specular term does.
  const w = world({ ...CHANGES, 'phong-no-specular': CHANGES['phong-no-exposure'].map(([x, y, add]) => [x, y, add - 4]) });
  const set = ['phong-inverse-distance', 'phong-no-exposure'].map(mistake);
  const both = ['phong-l-not-normalised', 'phong-no-specular'];
  assert.ok(canCombine(both.map(mistake)) && !canCombine(['phong-inverse-distance', 'phong-no-specular'].map(mistake)));
  // The page cannot tell the set found from both swapped; the one swap that can be made does not explain it.
  const key = (ms) =>
    ms
      .map((m) => m.id ?? m)
      .sort()
      .join('+');
  const judge = (members) => ([key(set), key(both)].includes(key(members)) ? 'explained' : 'none');
  const student = w.imagesOf(both);
  const { options } = await refine({ set, images: w.imagesOf(set.map((m) => m.id)), student, ...w, judge });
  assert.deepEqual(ids(options), [set.map((m) => m.id).sort(), [...both].sort()]);
  assert.equal(new Set(w.drawn.map(key)).size, w.drawn.length, `no stand-in drawn twice: ${JSON.stringify(w.drawn)}`);
});

test('refine draws at most MAX_NEEDED + MAX_SWAPS sets, none of one entry', async () => {
  const w = world();
  const set = ['phong-l-not-normalised', 'phong-inverse-distance', 'phong-no-exposure', 'phong-h-not-normalised'].map(mistake);
  const student = w.imagesOf(['phong-no-specular']);
  const { drawn } = await refine({ set, images: w.imagesOf(set.map((m) => m.id)), student, ...w, judge: judgeFor(student) });
  assert.ok(drawn <= MAX_NEEDED + MAX_SWAPS, `${drawn}`);
  assert.ok(w.drawn.every((d) => d.length > 1));
});

test('every SWAPS side is of catalogue entries of one page that can be made together, and swapsOf swaps one side', () => {
  for (const { sets, why } of SWAPS) {
    assert.ok(why.length > 20);
    const pages = new Set(sets.flat().map((id) => mistake(id).page));
    assert.equal(pages.size, 1, sets.join(' / '));
    for (const side of sets) assert.ok(canCombine(side.map(mistake)), side.join(' + '));
  }
  assert.deepEqual(swapsOf(['phong-l-not-normalised', 'phong-no-exposure']), [['phong-no-exposure', 'phong-inverse-distance']]);
  assert.deepEqual(swapsOf(['phong-no-specular']), [['phong-phong-lobe', 'phong-v-reversed']]);
  // A side is not swapped in where the set already holds one of its members.
  assert.ok(!swapsOf(['phong-l-not-normalised', 'phong-inverse-distance']).some((s) => s.length !== new Set(s).size));
});

test('members that look alike are no set naming one entry twice: the set found first, then each look-alike once', () => {
  const { pool } = world();
  const set = ['phong-inverse-distance', 'phong-l-not-normalised'].map(mistake);
  const got = alternativesOf([set], pool).map((a) => a.map((m) => m.id));
  assert.deepEqual(got[0], ['phong-inverse-distance', 'phong-l-not-normalised']);
  for (const a of got) assert.equal(new Set(a).size, a.length, JSON.stringify(got));
  assert.equal(got.filter((a) => a.length === 2).length, 1, JSON.stringify(got));
});

// no specular shows on scene `one` only: the set without it fails there and passes on `two`.
const ONE_SCENE = { ...CHANGES, 'phong-no-specular': [CHANGES['phong-no-specular'][0], [8, 8, 0]] };

test('thinMember: a member needed on fewer scenes than CONFIRM of those its own render fails', () => {
  assert.equal(CONFIRM, 2);
  const w = world(ONE_SCENE);
  const set = ['phong-no-exposure', 'phong-no-specular'].map(mistake);
  const student = w.imagesOf(set.map((m) => m.id));
  const found = { set, images: student };
  const without = new Map(set.map((m) => [m, w.imagesOf(set.filter((x) => x !== m).map((x) => x.id))]));
  const withFails = (fails) => w.pool.map((p) => ({ ...p, fails: new Set(p.entry.id === 'phong-no-specular' ? fails : SCENES) }));
  for (const [fails, thin] of [
    [['one', 'two'], true],
    [['one'], false],
  ])
    assert.equal(thinMember(found, without, student, withFails(fails)), thin, fails.join(','));
  // A member not drawn without is not judged.
  assert.equal(thinMember(found, new Map(), student, withFails(['one', 'two'])), false);
});

test('a set of three explained with a member that shows on one scene is not named, nor a stand-in drawn; a pair is', async () => {
  for (const [members, verdict] of [
    [['phong-no-exposure', 'phong-no-specular', 'phong-l-not-normalised'], 'none'],
    [['phong-no-exposure', 'phong-no-specular'], 'explained'],
  ]) {
    const w = world(ONE_SCENE);
    w.pool = w.pool.map((p) => ({ ...p, fails: new Set(SCENES) }));
    const set = members.map(mistake);
    const student = w.imagesOf(members);
    const { options } = await refine({ set, images: student, student, ...w, judge: judgeFor(student) });
    assert.equal(options[0].verdict, verdict, members.join(' + '));
    assert.deepEqual(options[0].set, set);
    // The three: only the sets without a member are drawn (the test), no stand-in.
    if (verdict === 'none')
      assert.ok(
        w.drawn.every((d) => d.length === 2),
        JSON.stringify(w.drawn),
      );
  }
});
