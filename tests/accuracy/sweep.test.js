// The extremes swept: every page, every slider at its minimum, default and
// maximum, under every geometric condition class below, each state checked in normal and in
// strict math (the research page's strictMath) by checkState: no NaN or Inf in the float
// geometry pass or the float colour target, no object pixel black where the float64 reference
// is not, no shader or page error.
//
// Covering design instead of the full cross product: for condition c (its index in CONDITIONS)
// the three rows give slider k the level (row + c + k) mod 3 of [min, default, max]. So in every
// condition each slider takes each of its three values once, and the combinations of sliders
// rotate from one condition to the next. Lit conditions only apply to the pages with lights.
// 128x128 keeps the whole sweep (132 states, two math modes each) within the suite's time: each
// state moves eight float targets of the whole canvas to Node, so the cost grows with the pixels
// (bench RESULTS, "The extremes sweep").
import { test, describe, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { startLab, REPO_ROOT } from '../../infra/browser.js';
import { RESEARCH_ENTRY } from '../../research/entry.js';
import { openPage } from '../../infra/open-page.js';
import { KEYS } from '../../js/keys.js';
import { writeFixtures } from '../../research/accuracy/fixtures.js';
import { readPageTextures } from '../../research/accuracy/page-state.js';
import { checkState } from '../../research/accuracy/sweep.js';

const SIZE = '128x128';
// The pages' sliders (their startLab `controls` with a numeric range, as js/keys.js describes them).
const SLIDERS = {
  simpleTexture: ['exposure', 'normalLength'],
  phong: ['exposure', 'roughness', 'normalLength'],
  envMapping: ['exposure', 'normalLength'],
  normalMapping: ['exposure', 'roughness', 'bumpiness', 'normalLength'],
};
const LIT_PAGES = ['phong', 'normalMapping'];
const LEVELS = ['min', 'default', 'max'];
// Every row starts from this (so a condition's keys do not leak into the next); normals on so
// that normalLength has something to change (its lines are hidden while the colour is read).
const BASE = { camera: [0, 0, 5], fixLights: false, lights: null };
const BACK_FACE = [170 / 255, 160 / 255, 0]; // js/material.js's #aaa000, linear bytes as shown

// The geometric condition classes. `lights` is computed from the mesh: on the surface means on
// a vertex and at a triangle's centroid of the front of the sphere, exactly (to float32).
const CONDITIONS = [
  { id: 'default', about: 'sphere, default camera: the baseline' },
  {
    id: 'light on the surface',
    lit: true,
    lights: 'surface',
    about: 'fixLights, one light on the nearest vertex, one at a front triangle centroid (r = 0 at those pixels)',
  },
  {
    id: 'light inside the mesh',
    lit: true,
    lights: 'inside',
    about: 'fixLights, lights at and near the sphere centre: every front pixel has n.l <= 0',
  },
  { id: 'camera very close', params: { camera: [0, 0, 1.015] }, about: '0.015 from the surface, 1.5x the near plane' },
  { id: 'camera very far', params: { camera: [0, 0, 45] }, about: 'near the far plane (50): the sphere a few pixels wide' },
  { id: 'mesh scaled 1e-4', mesh: 'sphere-1e-4', about: 'sphere.obj times 1e-4 before fitting' },
  { id: 'mesh scaled 1e4', mesh: 'teapot-1e4', about: 'teapot.obj times 1e4 before fitting (generated normals and UVs too)' },
  { id: 'collapsed UVs', mesh: 'sphere-collapsed-uvs', about: 'every vt the same point: all UV triangles degenerate, zero uv derivatives' },
  {
    id: "sphere's pole",
    params: { camera: [0, 2.2, 0.001] },
    about: 'looking down at the pole, where the UV triangles collapse to a point',
  },
  { id: 'mesh without normals', mesh: 'bunny', about: 'bunny.obj has no vn (nor vt): generated smooth normals' },
  { id: 'mesh without UVs', mesh: 'teapot', about: 'teapot.obj has no vt (nor vn): spherical UVs' },
  {
    id: 'back faces',
    params: { camera: [0, 0, 0.5] },
    backOnly: true,
    about: 'camera inside the sphere: only back faces (#aaa000) in view',
  },
];

const value = (key, level) => (level === 'min' ? KEYS[key].min : level === 'max' ? KEYS[key].max : KEYS[key].default);
/** The three slider rows of condition c on a page. */
function sliderRows(page, c) {
  return [0, 1, 2].map((row) => Object.fromEntries(SLIDERS[page].map((key, k) => [key, value(key, LEVELS[(row + c + k) % 3])])));
}

test('the sweep design: under every condition each slider of each page takes its minimum, default and maximum', (t) => {
  for (const page of Object.keys(SLIDERS)) {
    CONDITIONS.forEach((condition, c) => {
      if (condition.lit && !LIT_PAGES.includes(page)) return;
      const rows = sliderRows(page, c);
      t.diagnostic(`${page} / ${condition.id}: ${rows.map((r) => JSON.stringify(r)).join(' ')}`);
      for (const key of SLIDERS[page]) {
        assert.deepEqual(
          rows.map((r) => r[key]).sort((a, b) => a - b),
          LEVELS.map((l) => value(key, l)),
          `${page}, ${condition.id}, ${key}`,
        );
      }
    });
  }
});

let lab, fixtures;
before(async () => {
  fixtures = writeFixtures(REPO_ROOT);
  lab = await startLab({ imports: RESEARCH_ENTRY });
});
after(async () => lab?.close());

/** View-space light positions for a lit condition, from the sphere the page shows. */
function lightsFor(page, kind) {
  if (kind === 'inside')
    return [
      { position: [0, 0, -5], color: [1, 1, 1] },
      { position: [0.3, 0.2, -5.1], color: [0.5, 0.5, 0.6] },
    ];
  return page.evaluate(() => {
    const { position, normal } = window.lab.mesh.geometry.attributes;
    const index = window.lab.mesh.geometry.index.array;
    // fixLights takes world positions as view-space ones; the default camera sits at z = 5.
    const at = (v) => [position.getX(v), position.getY(v), position.getZ(v) - 5];
    let front = 0;
    for (let v = 1; v < position.count; v++) if (position.getZ(v) > position.getZ(front)) front = v;
    let tri = 0;
    for (let t = 0; t < index.length; t += 3)
      if (normal.getZ(index[t]) > 0.7 && index[t] !== front) {
        tri = t;
        break;
      }
    const corners = [0, 1, 2].map((k) => at(index[tri + k]));
    const centroid = [0, 1, 2].map((c) => (corners[0][c] + corners[1][c] + corners[2][c]) / 3);
    return [
      { position: at(front), color: [1, 1, 1] },
      { position: centroid, color: [0.5, 0.5, 0.6] },
    ];
  });
}

function problems(result) {
  const found = [];
  for (const [q, r] of Object.entries(result.pass))
    if (r.nan || r.inf) found.push(`${q}: ${r.nan} NaN, ${r.inf} Inf, first ${JSON.stringify(r.first)}`);
  for (const mode of ['color', 'strictColor']) {
    const r = result[mode];
    if (r.nan || r.inf) found.push(`${mode}: ${r.nan} NaN, ${r.inf} Inf components, first ${JSON.stringify(r.first)}`);
  }
  for (const mode of ['black', 'strictBlack']) {
    const r = result[mode];
    if (r.count) found.push(`${mode}: ${r.count} object pixels black where the reference is not, first ${JSON.stringify(r.first)}`);
  }
  if (result.errors.length) found.push(`lab.errors: ${result.errors.join(' | ')}`);
  return found;
}

for (const page of Object.keys(SLIDERS)) {
  describe(`${page}.html extremes`, () => {
    let opened,
      texels,
      mesh = 'sphere';
    before(async () => {
      opened = await openPage(lab, `${page}.html`, { size: SIZE, ui: 0, axes: 0, normals: 1 });
      texels = await readPageTextures(opened.page);
    });
    after(async () => opened?.close());

    CONDITIONS.forEach((condition, c) => {
      if (condition.lit && !LIT_PAGES.includes(page)) return;
      test(`${condition.id} (${condition.about}) x ${SLIDERS[page].join(', ')} at min/default/max`, async (t) => {
        const wanted = condition.mesh ? (fixtures[condition.mesh] ?? condition.mesh) : 'sphere';
        if (wanted !== mesh) {
          await opened.page.evaluate((m) => window.lab.set({ mesh: m }), wanted);
          mesh = wanted;
        }
        await opened.page.evaluate((p) => window.lab.set(p), { ...BASE, ...condition.params });
        const lights = condition.lights ? await lightsFor(opened.page, condition.lights) : null;
        for (const sliders of sliderRows(page, c)) {
          const state = { ...BASE, ...condition.params, ...(lights ? { fixLights: true, lights } : {}), ...sliders };
          await opened.page.evaluate((p) => window.lab.set(p), state);
          const result = await checkState(opened.page, { root: REPO_ROOT, texels });
          const where = `state ${JSON.stringify({ mesh, ...state })}`;
          t.diagnostic(
            `${JSON.stringify(sliders)}: ${result.covered} front pixels, ${result.black.dark} black ones (strict ${result.strictBlack.dark})`,
          );
          assert.deepEqual(problems(result), [], where);
          assert.deepEqual(opened.errors(), [], `page errors, ${where}`);
          if (condition.backOnly) {
            assert.equal(result.covered, 0, `no front face should be in view, ${where}`);
          } else {
            assert.ok(result.covered > 0, `the mesh should be in view, ${where}`);
          }
        }
        if (condition.backOnly) {
          const back = await opened.page.evaluate(async (rgb) => {
            const { data } = await window.lab.geometryPass({ quantities: ['color'] });
            const f = new Float32Array(Uint8Array.from(atob(data.color), (ch) => ch.charCodeAt(0)).buffer);
            let n = 0;
            for (let i = 0; i < f.length; i += 4) if (rgb.every((v, c) => Math.abs(f[i + c] - v) < 1e-3)) n++;
            return n;
          }, BACK_FACE);
          assert.ok(back > 1000, `the back faces should be drawn #aaa000 (${back} pixels are)`);
        }
      });
    });
  });
}
