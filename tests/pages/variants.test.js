// The accuracy / speed variants: each loads without errors and
// differs from (or matches) the lesson as it should; the error view is black for the lesson and
// lights up for Gouraud; the stats readout shows with stats=1. No timing assertions: the bench
// (npm run bench) measures, these tests only check behaviour.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import { setTimeout as sleep } from 'node:timers/promises';
import { startLab } from '../../infra/browser.js';
import { RESEARCH_ENTRY } from '../../research/entry.js';
import { openPage, screenshot } from '../../infra/open-page.js';
import { decodePng } from '../harness/compare.js';
import { innerText } from '../harness/page-ui.js';
import { emulateFp16, roundHalf } from '../../research/page/fp16-emulation.js';
import { withGamma22 } from '../../research/page/variant-shaders.js';
import { createSchema } from '../../js/params.js';
import { KEYS } from '../../js/keys.js';
import { RESEARCH_KEYS } from '../../research/page/keys.js';

// 256x256, a quarter of the opener's default pixels: every check below still tells the variant
// from the lesson there with room to spare (its margins: bench RESULTS, "Test suite").
const SIZE = '256x256';

let lab;
before(async () => {
  lab = await startLab({ imports: RESEARCH_ENTRY });
});
after(async () => lab?.close());

/** Per-pixel max |a - b| over r, g, b: { max, differing (pixels), pixels }. */
function difference(a, b) {
  const A = decodePng(a),
    B = decodePng(b);
  let max = 0,
    differing = 0;
  for (let i = 0; i < A.width * A.height; i++) {
    let d = 0;
    for (let c = 0; c < 3; c++) d = Math.max(d, Math.abs(A.data[4 * i + c] - B.data[4 * i + c]));
    if (d) differing++;
    max = Math.max(max, d);
  }
  return { max, differing, pixels: A.width * A.height };
}

const shots = new Map();
/** The snapshot of a page state (cached), with the checks every variant page must pass. */
async function shot(page, params = {}) {
  const key = `${page}?${new URLSearchParams(params)}`;
  if (!shots.has(key)) {
    const opened = await openPage(lab, page, { size: SIZE, ...params });
    try {
      const lesson = await opened.page.evaluate(() => ({
        untouched: window.lab.material.fragmentShader === document.getElementById('fragmentShader').textContent,
        shown: window.lab.mesh.material === window.lab.material,
        triangles: window.lab.meshInfo.triangles,
      }));
      assert.ok(lesson.untouched, `${key}: the lesson's shader text was changed`);
      shots.set(key, { png: await screenshot(opened.page), ...lesson });
    } finally {
      await opened.close();
    }
  }
  return shots.get(key);
}

const CASES = [
  // [page, params, check(difference from the lesson, the shot)]
  [
    'phong.html',
    { shading: 'gouraud' },
    (d, s) => {
      assert.equal(s.shown, false, 'Gouraud is its own material');
      assert.ok(d.max >= 10, `Gouraud should miss the highlight by many LSB, max ${d.max}`);
    },
  ],
  [
    'phong.html',
    { srgb: 'gamma22' },
    (d) => assert.ok(d.max >= 1 && d.max <= 6 && d.differing > 1000, `gamma22: a few LSB over the sphere, got ${JSON.stringify(d)}`),
  ],
  [
    'phong.html',
    { precision: 'mediump' },
    (d) => assert.ok(d.max >= 1 && d.max <= 40, `emulated fp16: small differences, got max ${d.max}`),
  ],
  [
    'phong.html',
    { sphereSegments: 64 },
    (d, s) => {
      assert.equal(s.triangles, 3968);
      assert.equal(d.max, 0, 'the generated 64×32 sphere is the bundled sphere.obj');
    },
  ],
  [
    'phong.html',
    { sphereSegments: 16 },
    (d, s) => {
      assert.equal(s.triangles, 224);
      assert.ok(d.max > 50, 'the 16×8 sphere shows its facets at the silhouette');
    },
  ],
  ['normalMapping.html', { mipmaps: 0 }, (d) => assert.ok(d.max > 10, `no mipmaps: aliasing, max ${d.max}`)],
  ['normalMapping.html', { precision: 'mediump' }, (d) => assert.ok(d.max >= 1, 'emulated fp16 differs')],
  ['envMapping.html', { mipmaps: 0 }, (d) => assert.ok(d.max > 10, `no mipmaps: aliasing, max ${d.max}`)],
];

for (const [page, params, check] of CASES) {
  test(`${page} ${new URLSearchParams(params)}: loads without errors and differs from the lesson as expected`, async () => {
    const lesson = await shot(page);
    const variant = await shot(page, params);
    check(difference(lesson.png, variant.png), variant);
  });
}

test('switching a variant off shows the lesson again, bit for bit', async () => {
  const lesson = await shot('phong.html');
  const opened = await openPage(lab, 'phong.html', { size: SIZE, shading: 'gouraud', srgb: 'gamma22' });
  try {
    await opened.page.evaluate(() => window.lab.set({ shading: 'fragment', srgb: 'exact' }));
    assert.equal(await opened.page.evaluate(() => window.lab.mesh.material === window.lab.material), true);
    assert.equal(difference(lesson.png, await screenshot(opened.page)).max, 0);
  } finally {
    await opened.close();
  }
});

test('error view: black for the lesson, a heatmap with a legend for Gouraud', async () => {
  const black = decodePng((await shot('phong.html', { errorView: 1 })).png);
  const lit = (img) => {
    let n = 0;
    for (let i = 0; i < img.width * img.height; i++) if (img.data[4 * i] + img.data[4 * i + 1] + img.data[4 * i + 2] > 0) n++;
    return n;
  };
  assert.equal(lit(black), 0, 'the lesson against itself must be all black');
  const opened = await openPage(lab, 'phong.html', { size: SIZE, errorView: 1, shading: 'gouraud', lang: 'en' });
  try {
    const heat = decodePng(await screenshot(opened.page));
    assert.ok(lit(heat) > 500, `Gouraud's error should show, ${lit(heat)} pixels lit`);
    assert.match(await innerText(opened.page, '.lab-error-legend'), /per-fragment highp.*LSB/s);
  } finally {
    await opened.close();
  }
});

test('stats=1 shows the frame-time readout; variants still render on demand', async () => {
  const opened = await openPage(lab, 'phong.html', { size: SIZE, stats: 1, shading: 'gouraud', errorView: 1, lang: 'en' });
  const { page } = opened;
  try {
    await page.evaluate(() => window.lab.render());
    assert.match(await innerText(page, '.lab-stats'), /^gouraud: frame \d+\.\d ms/);
    const frames = await page.evaluate(() => window.lab.frames);
    await sleep(1000);
    assert.equal(await page.evaluate(() => window.lab.frames), frames, 'frames were drawn while idle');
  } finally {
    await opened.close();
  }
});

test('fp16 emulation: half rounding, every lesson shader rewritten; gamma22 needs the helpers; URL keys round-trip', () => {
  assert.equal(roundHalf(1 + 2 ** -11), 1); // a tie goes to even
  assert.equal(roundHalf(1 + 3 * 2 ** -11), 1 + 2 ** -9);
  assert.equal(roundHalf(1e-12), 0);
  assert.equal(roundHalf(65519), 65504);
  assert.equal(roundHalf(65520), Infinity);
  assert.equal(roundHalf(3e-8), 2 ** -24); // subnormals are kept
  for (const page of ['simpleTexture', 'phong', 'envMapping', 'normalMapping']) {
    const html = fs.readFileSync(new URL(`../../${page}.html`, import.meta.url), 'utf8');
    const fragment = /<script[^>]*id="fragmentShader"[^>]*>([\s\S]*?)<\/script>/.exec(html)[1];
    const out = emulateFp16(fragment);
    assert.match(out, /fp16_round\(/, page);
  }
  assert.throws(() => emulateFp16('void main() { gl_FragColor = vec4(1.0 +; }'), /fp16-emulation: line 1/);
  assert.throws(() => withGamma22('void main() {}'), /variant-shaders: srgb=gamma22 needs/);
  const research = createSchema({ ...KEYS, ...RESEARCH_KEYS });
  const { state, problems, unknown } = research.parse(
    '?shading=gouraud&precision=mediump&srgb=gamma22&sphereSegments=16&mipmaps=0&errorView=1&stats=1&sphereSegments=17',
  );
  assert.deepEqual(unknown, []);
  assert.deepEqual(problems, ["params: sphereSegments must be one of 0, 16, 64, 256, got '17'; '17' ignored"]);
  assert.equal(research.format(state), 'shading=gouraud&precision=mediump&srgb=gamma22&sphereSegments=16&mipmaps=0&errorView=1&stats=1');
});
