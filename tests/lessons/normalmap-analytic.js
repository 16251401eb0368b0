// normalMapping.html against the handout's normal-mapping rules (handout §5) and the §3
// formula, in float64 in Node.
//
// The plane again (see the phong analytic test), now with a generated normal map holding ONE
// tilted normal everywhere: then the view-space normal is the same at every pixel and the
// reference is exact. The map follows the DirectX convention of the course's earth map (§5:
// green points down), so the page must negate y; bumpiness (2^slider) scales x and y (§5).
// Mutation tests serve the page with the flip or the bumpiness removed and check that these
// comparisons then fail, so they cannot pass by accident.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import pngjs from 'pngjs';
import { REPO_ROOT } from '../../infra/browser.js';
import { openPage, screenshot } from '../../infra/open-page.js';
import { openMutatedPage } from '../harness/mutate.js';
import { sharedLab } from '../harness/shared-labs.js';
import { RESEARCH_ENTRY } from '../../research/entry.js';
import { engines } from '../../infra/engines.js';
import { decodePng, encodePng } from '../harness/compare.js';
import { uniformValue } from '../../js/params.js';
import { blinnPhong } from '../../research/reference/blinn-phong.js';
import { srgbEncode3, srgbDecode } from '../../research/reference/color.js';
import { worldToView, directionToView, viewMatrixElements } from '../../research/reference/camera.js';
import { orderConvexPolygon } from '../../research/reference/intersect.js';
import { renderFlatPolygon } from '../../research/reference/flat-polygon.js';
import { encodeNormalDirectX, decodeNormalDirectX, tangentToView } from '../../research/reference/normal-map.js';
import { compareOnMask, describeDiff, referenceImage, diffImage, rangeOnMask } from '../../research/reference/image-diff.js';

const PAGE = 'normalMapping.html';
// Generated files go under tests/output/ (gitignored) so the lab's static server, rooted at
// the repo, can serve them to the page.
const OUTPUT_REL = 'tests/output/lessons/normalmap';
const OUTPUT = path.join(REPO_ROOT, OUTPUT_REL);
const SIZE = [512, 512];
const CAMERA = { position: [0, 0, 5], target: [0, 0, 0], fov: 70, aspect: SIZE[0] / SIZE[1] };
const LIGHTS = [
  { position: [50, 50, 100], color: [0.8, 0.8, 0.8] },
  { position: [-50, -50, -50], color: [0.5, 0.5, 0.6] },
];
const NO_TEXTURE_BYTE = 204; // texture=none: #cccccc (§2)
const EXPOSURE = 14; // slider defaults (js/params.js)
const ROUGHNESS = -8;
const MIN_COMPARED = 10_000; // 100 x 100 at the default camera, see phong-analytic.js
const MAX_LSB = 1;

// The plane's tangent frame in world space (§5: T along increasing u, B perpendicular to T and
// N; here along increasing v). The bundled plane has u along +x and v along +y.
const WORLD_FRAME = { T: [1, 0, 0], B: [0, 1, 0], N: [0, 0, 1] };

// Tangent-space normals, stored as 8-bit DirectX texels. x and y differ in size and sign so a
// dropped flip, a swapped axis or an ignored bumpiness all move the result.
const MAPS = {
  tilted: encodeNormalDirectX([0.25, 0.45, 0.857]),
  up: encodeNormalDirectX([0, 0.5, 0.866]), // +v, towards the upper light: green < 128
  down: encodeNormalDirectX([0, -0.5, 0.866]), // -v: green > 128
};
const mapPath = (name) => `${OUTPUT_REL}/maps/${name}.png`;
const BASE = { mesh: 'plane', fixLights: 1, texture: 'none', axes: 0, size: SIZE.join('x'), normalMap: mapPath('tilted') };
const BUMPINESS = [-4, 0, 2];

const ENGINES = engines();
let lab;
const others = {}; // engine -> session, for the engines after Chromium
const sessionOf = (engine) => (engine === 'chromium' ? lab : others[engine]);
const prefix = (engine) => (engine === 'chromium' ? '' : `${engine}: `);
before(async () => {
  fs.mkdirSync(path.join(OUTPUT, 'maps'), { recursive: true });
  for (const [name, rgb] of Object.entries(MAPS)) {
    const png = new pngjs.PNG({ width: 8, height: 8 });
    for (let i = 0; i < 64; i++) png.data.set([...rgb, 255], 4 * i);
    fs.writeFileSync(path.join(REPO_ROOT, mapPath(name)), pngjs.PNG.sync.write(png));
  }
  lab = await sharedLab({ imports: RESEARCH_ENTRY });
  for (const engine of ENGINES.filter((e) => e !== 'chromium')) others[engine] = await sharedLab({ engine, imports: RESEARCH_ENTRY });
});
// One page per engine at BASE for the checks below: each one sets the map and the bumpiness it
// draws (render()), the only keys they change.
const pages = {};
const pageOf = async (engine) => (pages[engine] ??= await openPage(sessionOf(engine), PAGE, BASE));
after(async () => {
  for (const opened of Object.values(pages)) await opened.close();
});

const triples = (flat) => Array.from({ length: flat.length / 3 }, (_, i) => flat.slice(3 * i, 3 * i + 3));
/** The plane's distinct corners in view space, in boundary order (the page's fitted data). */
const planeCorners = (positions) =>
  orderConvexPolygon(
    triples(positions)
      .filter((p, i, all) => all.findIndex((q) => q.join() === p.join()) === i)
      .map((p) => worldToView(CAMERA, p)),
    directionToView(CAMERA, WORLD_FRAME.N),
  );
const closeTo = (actual, expected, eps, what) =>
  assert.ok(
    actual.every((x, i) => Math.abs(x - expected[i]) <= eps),
    `${what}: page has [${actual}], the model expects [${expected}]`,
  );

/** Shows `map` at bumpiness `b` and returns the snapshot with what the page set up. */
async function render(page, map, b) {
  await page.evaluate((p) => window.lab.set(p), { normalMap: mapPath(map), bumpiness: String(b) });
  const scene = await page.evaluate(() => {
    const { mesh, camera, uniforms } = window.lab;
    const a = mesh.geometry.attributes;
    return {
      positions: Array.from(a.position.array),
      frame: { T: Array.from(a.tangent.array), B: Array.from(a.bitangent.array), N: Array.from(a.normal.array) },
      matrixWorld: mesh.matrixWorld.elements.slice(),
      view: camera.matrixWorldInverse.elements.slice(),
      uniforms: { exposure: uniforms.exposure.value, roughness: uniforms.roughness.value, bumpiness: uniforms.bumpiness.value },
      normalMap: uniforms.normalMap.value?.name,
    };
  });
  const png = await screenshot(page);
  return { scene, png, image: decodePng(png) };
}

/** Compares the page (map `map`, bumpiness `b`) with the float64 reference; asserts only the setup. */
async function compareAnalytic(page, map, b) {
  const { scene, png, image } = await render(page, map, b);
  closeTo(scene.matrixWorld, [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1], 0, 'mesh transform');
  closeTo(scene.view, viewMatrixElements(CAMERA), 1e-12, 'view matrix');
  assert.equal(scene.normalMap, `${map}.png`, 'the generated normal map is loaded');
  const bumpiness = uniformValue('bumpiness', b);
  assert.deepEqual(scene.uniforms, {
    exposure: uniformValue('exposure', EXPOSURE),
    roughness: uniformValue('roughness', ROUGHNESS),
    bumpiness,
  });
  for (const key of ['T', 'B', 'N']) {
    for (const v of triples(scene.frame[key])) closeTo(v, WORLD_FRAME[key], 1e-6, `plane ${key} attribute`);
  }

  const frame = Object.fromEntries(Object.entries(WORLD_FRAME).map(([k, v]) => [k, directionToView(CAMERA, v)]));
  const n = tangentToView(frame, decodeNormalDirectX(MAPS[map], bumpiness));
  const corners = planeCorners(scene.positions);
  const cDiff = Array(3).fill(srgbDecode(NO_TEXTURE_BYTE / 255));
  const reference = renderFlatPolygon({
    camera: CAMERA,
    width: SIZE[0],
    height: SIZE[1],
    corners,
    shade: (p) =>
      srgbEncode3(
        blinnPhong({
          p,
          n,
          cDiff,
          lights: LIGHTS,
          roughness: uniformValue('roughness', ROUGHNESS),
          exposure: uniformValue('exposure', EXPOSURE),
        }),
      ),
  });
  const diff = compareOnMask(image, reference.values, reference.mask);
  return { diff, reference, png, image, n };
}

/** Per-pixel comparison of the up- and down-tilted maps on the plane's interior. */
async function compareUpDown(page) {
  const up = await render(page, 'up', 0);
  const down = await render(page, 'down', 0);
  const { mask } = renderFlatPolygon({
    camera: CAMERA,
    width: SIZE[0],
    height: SIZE[1],
    corners: planeCorners(up.scene.positions),
    shade: () => [0, 0, 0],
  });
  let count = 0,
    brighter = 0,
    sumUp = 0,
    sumDown = 0;
  for (let i = 0; i < mask.length; i++) {
    if (!mask[i]) continue;
    const lu = up.image.data[4 * i] + up.image.data[4 * i + 1] + up.image.data[4 * i + 2];
    const ld = down.image.data[4 * i] + down.image.data[4 * i + 1] + down.image.data[4 * i + 2];
    count++;
    if (lu > ld) brighter++;
    sumUp += lu / 3;
    sumDown += ld / 3;
  }
  return { count, brighter, meanUp: sumUp / count, meanDown: sumDown / count, up, down };
}

function save(name, { png, image, reference }) {
  fs.writeFileSync(path.join(OUTPUT, `${name}.page.png`), png);
  fs.writeFileSync(path.join(OUTPUT, `${name}.reference.png`), encodePng(referenceImage(reference.values, reference.mask, ...SIZE)));
  fs.writeFileSync(path.join(OUTPUT, `${name}.diff.png`), encodePng(diffImage(image, reference.values, reference.mask)));
}

for (const engine of ENGINES)
  for (const b of BUMPINESS) {
    test(`${prefix(engine)}§5 normal mapping: one tilted DirectX normal, bumpiness ${b}: every covered pixel within ${MAX_LSB} LSB of the float64 reference`, async (t) => {
      const opened = await pageOf(engine);
      const result = await compareAnalytic(opened.page, 'tilted', b);
      const { diff } = result;
      save(`tilted-b${b}${engine === 'chromium' ? '' : `-${engine}`}`, result);
      const range = rangeOnMask(result.reference.values, result.reference.mask);
      t.diagnostic(`view-space normal [${result.n.map((x) => x.toFixed(4))}]; ${describeDiff(diff)}`);
      t.diagnostic(`reference spans ${range.min.toFixed(1)}..${range.max.toFixed(1)}, ${(100 * range.saturated).toFixed(1)}% saturated`);
      assert.ok(diff.count >= MIN_COMPARED, `only ${diff.count} pixels compared (need >= ${MIN_COMPARED})`);
      assert.ok(
        diff.maxLsb <= MAX_LSB,
        `${PAGE} differs from the §5 reference by up to ${diff.maxLsb} LSB: ${describeDiff(diff)} (images in ${OUTPUT_REL}/tilted-b${b}.*.png)`,
      );
    });
  }

for (const engine of ENGINES)
  test(`${prefix(engine)}§5 normal mapping: a map tilted up (DirectX green < 128) is brighter under the upper light than one tilted down, on every pixel`, async (t) => {
    // The map stores -y (§5), so "up" (+v, +y on the plane) has green below 128. The course's
    // first light sits up and to the right of the camera (fixLights: view space (50, 50, 100)).
    assert.ok(MAPS.up[1] < 128 && MAPS.down[1] > 128, `up ${MAPS.up}, down ${MAPS.down}`);
    const opened = await pageOf(engine);
    const r = await compareUpDown(opened.page);
    fs.writeFileSync(path.join(OUTPUT, `up${engine === 'chromium' ? '' : `-${engine}`}.page.png`), r.up.png);
    fs.writeFileSync(path.join(OUTPUT, `down${engine === 'chromium' ? '' : `-${engine}`}.page.png`), r.down.png);
    t.diagnostic(`${r.count} pixels: up brighter on ${r.brighter}; mean up ${r.meanUp.toFixed(1)}, down ${r.meanDown.toFixed(1)}`);
    assert.ok(r.count >= MIN_COMPARED, `only ${r.count} pixels compared`);
    assert.equal(r.brighter, r.count, 'the up-tilted normal must face the upper light more on every pixel');
  });

// Each mutation removes one §5 rule from the lesson's solution; the checks above must notice.
const MUTATIONS = [
  { name: 'forgets the DirectX green flip', line: 'nTangent.y = -nTangent.y;', failsAt: [-4, 0, 2], failsDirection: true },
  { name: 'ignores bumpiness', line: 'nTangent.xy *= bumpiness;', failsAt: [-4, 2], failsDirection: false },
];

for (const mutation of MUTATIONS) {
  test(`§5 mutation check: a page that ${mutation.name} fails the comparisons`, async (t) => {
    const opened = await openMutatedPage(lab, PAGE, BASE, {
      line: mutation.line,
      replacement: `/* mutated: ${mutation.line} */`,
      marker: '/* mutated:',
    });
    try {
      const { page } = opened;

      for (const b of BUMPINESS) {
        const { diff } = await compareAnalytic(page, 'tilted', b);
        t.diagnostic(`bumpiness ${b}: ${describeDiff(diff)}`);
        if (mutation.failsAt.includes(b))
          assert.ok(diff.maxLsb > MAX_LSB, `bumpiness ${b}: the mutation went unnoticed (max ${diff.maxLsb} LSB)`);
        else assert.ok(diff.maxLsb <= MAX_LSB, `bumpiness ${b}: the mutation should not matter here (max ${diff.maxLsb} LSB)`);
      }
      const r = await compareUpDown(page);
      t.diagnostic(`up brighter on ${r.brighter} of ${r.count} pixels`);
      assert.equal(r.brighter === r.count, !mutation.failsDirection, 'the up/down check should catch exactly the flip');
    } finally {
      await opened.close();
    }
  });
}
