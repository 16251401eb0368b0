// The sweep's detectors (checkState) fire on pages that are broken on purpose, so a clean sweep
// (the extremes sweep test) means the pages are clean, not that the checks are blind.
//
// Strict math first: SwiftShader returns |x|^y for pow(x < 0, y) and its
// clamp drops a NaN operand, so phong.html with an unclamped pow(dot(n, h), m) shows nothing
// wrong on screen. With strictMath=1 (the research page's strict math) that pow is NaN (GLSL ES 3.00 section
// 8.2 leaves it undefined), the NaN survives to_sRGB's clamp, and the float colour target holds
// it. Without strict math the same page must stay finite: the difference is the mode, not the page.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { startLab, REPO_ROOT } from '../../infra/browser.js';
import { RESEARCH_ENTRY } from '../../research/entry.js';
import { openMutatedPage } from '../harness/mutate.js';
import { readPageTextures } from '../../research/accuracy/page-state.js';
import { checkState } from '../../research/accuracy/sweep.js';

const PARAMS = { size: '256x256', ui: 0, axes: 0 };
const MUTATIONS = {
  unclampedPow: {
    line: 'float nDotH = max(dot(n, h), 0.0);',
    replacement: 'float nDotH = dot(n, h); /* mutated: unclamped */',
    marker: '/* mutated: unclamped */',
  },
  // The left half of the view (x < 0 in view space) unlit: the reference is not black there.
  halfBlack: {
    line: 'float nDotL = max(dot(n, l), 0.0);',
    replacement: 'float nDotL = max(dot(n, l), 0.0) * step(0.0, vPosition.x); /* mutated: half black */',
    marker: '/* mutated: half black */',
  },
};

let lab;
before(async () => {
  lab = await startLab({ imports: RESEARCH_ENTRY });
});
after(async () => lab?.close());

async function check(mutation, params = {}) {
  const opened = await openMutatedPage(lab, 'phong.html', { ...PARAMS, ...params }, MUTATIONS[mutation]);
  try {
    return await checkState(opened.page, { root: REPO_ROOT, texels: await readPageTextures(opened.page) });
  } finally {
    await opened.close();
  }
}

test('strict math: an unclamped pow(dot(n, h), m) in phong.html is NaN in the float colour target with strictMath=1, finite without', async (t) => {
  const r = await check('unclampedPow');
  t.diagnostic(
    `${r.covered} front pixels; NaN pixels: ${r.color.pixels} in normal math, ${r.strictColor.pixels} in strict math (first ${JSON.stringify(r.strictColor.first[0])})`,
  );
  assert.equal(r.color.nan + r.color.inf, 0, 'without strict math SwiftShader hides the undefined pow: no NaN');
  // Where a light is behind the surface as seen from the camera side, n.h < 0 (and n.l = 0).
  assert.ok(r.strictColor.pixels > 100, `strict math should expose the undefined pow as NaN (${r.strictColor.pixels} pixels)`);
  assert.ok(r.strictColor.pixels < r.covered, 'only some of the sphere has n.h < 0');
  assert.deepEqual(r.errors, []);
});

test('strict math: the mutation itself is the cause (the same scene on the solution has no NaN in either mode)', async () => {
  // Same mutation helper with a no-op change, so the page is served the same way.
  const opened = await openMutatedPage(lab, 'phong.html', PARAMS, {
    line: 'const vec3 cSpec = vec3(1.0);',
    replacement: 'const vec3 cSpec = vec3(1.0); /* unchanged */',
    marker: '/* unchanged */',
  });
  try {
    const r = await checkState(opened.page, { root: REPO_ROOT, texels: await readPageTextures(opened.page) });
    assert.equal(r.color.nan + r.strictColor.nan + r.color.inf + r.strictColor.inf, 0);
  } finally {
    await opened.close();
  }
});

test('black check: a phong.html that leaves the left half unlit is caught where the float64 reference is lit', async (t) => {
  const r = await check('halfBlack');
  t.diagnostic(
    `${r.covered} front pixels, ${r.black.dark} black, ${r.black.count} of them lit in the reference; first ${JSON.stringify(r.black.first[0])}`,
  );
  assert.ok(r.black.count > r.covered / 10, `the black detector missed the unlit half (${r.black.count} pixels flagged)`);
  assert.ok(
    r.black.first.every(({ x }) => x < 128),
    'only the left half is flagged',
  );
});
