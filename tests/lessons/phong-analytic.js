// phong.html against the handout's formula (handout §3), evaluated in float64 in Node.
//
// The scene is the bundled plane facing the camera, lit by the two course lights with "fix
// lights" on (their world positions taken as view-space ones) and no texture (c_diff is the
// #cccccc stand-in, from_sRGB(204/255)). The plane is flat, so every pixel's exact surface
// point is the intersection of its centre ray with the plane: no interpolation in the
// reference, which isolates what the lesson shader computes per fragment. In every engine here
// (engines()): the formula is the handout's whatever the browser, and Firefox's llvmpipe
// computes in fp32 as SwiftShader does.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { REPO_ROOT } from '../../infra/browser.js';
import { engines } from '../../infra/engines.js';
import { openPage } from '../../infra/open-page.js';
import { sharedLab } from '../harness/shared-labs.js';
import { RESEARCH_ENTRY } from '../../research/entry.js';
import { decodePng, encodePng } from '../harness/compare.js';
import { uniformValue } from '../../js/params.js';
import { KEYS } from '../../js/keys.js';
import { blinnPhong } from '../../research/reference/blinn-phong.js';
import { srgbEncode3, srgbDecode } from '../../research/reference/color.js';
import { worldToView, directionToView, viewMatrixElements } from '../../research/reference/camera.js';
import { orderConvexPolygon } from '../../research/reference/intersect.js';
import { renderFlatPolygon } from '../../research/reference/flat-polygon.js';
import { compareOnMask, describeDiff, referenceImage, diffImage, rangeOnMask } from '../../research/reference/image-diff.js';

const ENGINES = engines();
const outputOf = (engine) => path.join(REPO_ROOT, `tests/output/lessons/phong${engine === 'chromium' ? '' : `-${engine}`}`);
const SIZE = [512, 512];
// The pages' viewer's camera and the original course's lights (the lesson material's LIGHTS):
// written out here, not imported, so a change to either fails loudly instead of moving the target.
const FOV = 70;
const LIGHTS = [
  { position: [50, 50, 100], color: [0.8, 0.8, 0.8] },
  { position: [-50, -50, -50], color: [0.5, 0.5, 0.6] },
];
// §2/§3: with no texture the mesh is #cccccc, an sRGB value the shader decodes with from_sRGB.
const NO_TEXTURE_BYTE = 204;
const BASE = { mesh: 'plane', fixLights: 1, texture: 'none', axes: 0, size: SIZE.join('x') };
// At the default camera the plane's edges project to x, y = 256 +- 51.7 (half-side 1/sqrt(2)
// at distance 5, tan 35 deg): 100 x 100 pixels have a fully covered 3 x 3 neighbourhood.
// Fewer means the scene is not what this test thinks it is; closer cameras give more.
const MIN_COMPARED = 10_000;
const MAX_LSB = 1;

// id names the images written to tests/output/lessons/phong/ (page, reference, diff).
const SCENES = [
  { id: 'defaults', name: 'defaults (exposure 14, roughness -8)', params: {} },
  { id: 'roughness-16', name: 'roughness -16 (m = 65536: no specular left on the plane)', params: { roughness: -16 } },
  { id: 'roughness0', name: 'roughness 0 (m = 1: a specular lobe so broad it clips to white)', params: { roughness: 0 } },
  { id: 'exposure10', name: 'exposure 10 (dark)', params: { exposure: 10 } },
  { id: 'exposure18', name: 'exposure 18 (saturates)', params: { exposure: 18 } },
  { id: 'camera-oblique', name: 'camera 0.5,0.3,4 (oblique; lights stay fixed in view space)', params: { camera: '0.5,0.3,4' } },
  // Exposure 18 and roughness 0 clip the whole plane to white, and at m = 256 the plane is
  // almost flat grey (171-173): these two put a real gradient and a highlight on it.
  { id: 'roughness-4', name: 'roughness -4 (m = 16: a gradient of about 43 levels)', params: { roughness: -4 } },
  { id: 'camera-highlight', name: 'camera -0.8,-0.8,1.5 (the m = 256 highlight on the plane)', params: { camera: '-0.8,-0.8,1.5' } },
];

const sessions = {};
// One page per engine, opened at BASE; each scene is lab.reset to BASE and its own keys (size is
// kept, start-only), the state a page opened at that address starts in.
const pages = {};
before(async () => {
  for (const engine of ENGINES) {
    sessions[engine] = await sharedLab({ engine, imports: RESEARCH_ENTRY });
    fs.mkdirSync(outputOf(engine), { recursive: true });
  }
});
after(async () => {
  for (const opened of Object.values(pages)) await opened.close();
});

async function showScene(engine, params) {
  pages[engine] ??= await openPage(sessions[engine], 'phong.html', BASE);
  const { size, ...rest } = BASE;
  await pages[engine].reset({ ...rest, ...params });
  return pages[engine];
}

/** What the page actually set up: geometry, camera and uniforms, as plain JSON. */
function readScene(page) {
  return page.evaluate(() => {
    const { mesh, camera, uniforms } = window.lab;
    const { position, normal } = mesh.geometry.attributes;
    return {
      positions: Array.from(position.array),
      normals: Array.from(normal.array),
      matrixWorld: mesh.matrixWorld.elements.slice(),
      camera: {
        position: camera.position.toArray(),
        fov: camera.fov,
        aspect: camera.aspect,
        view: camera.matrixWorldInverse.elements.slice(),
      },
      exposure: uniforms.exposure.value,
      roughness: uniforms.roughness.value,
      lightPositions: uniforms.lightPositions.value.map((v) => v.toArray()),
      lightColors: uniforms.lightColors.value.map((v) => v.toArray()),
      diffuse: Array.from(uniforms.diffuseTexture.value.image.data ?? []),
    };
  });
}

const triples = (flat) => Array.from({ length: flat.length / 3 }, (_, i) => flat.slice(3 * i, 3 * i + 3));
const closeTo = (actual, expected, eps, what) =>
  assert.ok(
    actual.every((x, i) => Math.abs(x - expected[i]) <= eps),
    `${what}: page has [${actual}], the model expects [${expected}]`,
  );

for (const engine of ENGINES)
  for (const { id, name, params } of SCENES) {
    test(`${engine === 'chromium' ? '' : `${engine}: `}§3 phong: ${name}: every covered pixel within ${MAX_LSB} LSB of the float64 Blinn-Phong formula`, async (t) => {
      const OUTPUT = outputOf(engine);
      const state = {
        exposure: KEYS.exposure.default,
        roughness: KEYS.roughness.default,
        camera: KEYS.camera.default.join(','),
        ...params,
      };
      const opened = await showScene(engine, params);
      const scene = await readScene(opened.page);
      const png = await opened.snapshot();
      const actual = decodePng(png);

      // The model of the scene; each line checks that the page set up the same thing.
      const camera = { position: state.camera.split(',').map(Number), target: [0, 0, 0], fov: FOV, aspect: SIZE[0] / SIZE[1] };
      closeTo(scene.matrixWorld, [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1], 0, 'mesh transform (the fit is in the vertex data)');
      closeTo(scene.camera.view, viewMatrixElements(camera), 1e-12, 'view matrix');
      assert.equal(scene.camera.fov, FOV);
      assert.equal(scene.camera.aspect, camera.aspect);
      const exposure = uniformValue('exposure', state.exposure);
      const roughness = uniformValue('roughness', state.roughness);
      assert.equal(scene.exposure, exposure, 'exposure uniform = 2^slider (§2)');
      assert.equal(scene.roughness, roughness, 'roughness uniform = 2^slider = 1/m (§3, footnote 3)');
      // fixLights: the world positions are the view-space positions, whatever the camera.
      LIGHTS.forEach((light, i) => {
        closeTo(scene.lightPositions[i], light.position, 0, `light ${i} position`);
        closeTo(scene.lightColors[i], light.color, 1e-7, `light ${i} colour`);
      });
      assert.deepEqual(scene.diffuse, [NO_TEXTURE_BYTE, NO_TEXTURE_BYTE, NO_TEXTURE_BYTE, 255], 'texture=none is #cccccc');

      // The plane: its distinct corners (from the page's fitted geometry) and its normal, in view space.
      const world = triples(scene.positions).filter((p, i, all) => all.findIndex((q) => q.every((x, k) => x === p[k])) === i);
      const normals = triples(scene.normals);
      assert.ok(
        normals.every((n) => n.join() === normals[0].join()),
        'a flat plane has one normal',
      );
      const n = directionToView(camera, normals[0]);
      const corners = orderConvexPolygon(
        world.map((p) => worldToView(camera, p)),
        n,
      );
      const cDiff = Array(3).fill(srgbDecode(NO_TEXTURE_BYTE / 255));

      const reference = renderFlatPolygon({
        camera,
        width: SIZE[0],
        height: SIZE[1],
        corners,
        shade: (p) => srgbEncode3(blinnPhong({ p, n, cDiff, lights: LIGHTS, roughness, exposure })),
      });
      const diff = compareOnMask(actual, reference.values, reference.mask);

      fs.writeFileSync(path.join(OUTPUT, `${id}.page.png`), png);
      fs.writeFileSync(path.join(OUTPUT, `${id}.reference.png`), encodePng(referenceImage(reference.values, reference.mask, ...SIZE)));
      fs.writeFileSync(path.join(OUTPUT, `${id}.diff.png`), encodePng(diffImage(actual, reference.values, reference.mask)));
      const range = rangeOnMask(reference.values, reference.mask);
      t.diagnostic(describeDiff(diff));
      t.diagnostic(
        `reference spans ${range.min.toFixed(1)}..${range.max.toFixed(1)} (0..255), ${(100 * range.saturated).toFixed(1)}% of the pixels saturated`,
      );

      assert.ok(diff.count >= MIN_COMPARED, `only ${diff.count} pixels compared (need >= ${MIN_COMPARED}): is the plane in view?`);
      assert.ok(
        diff.maxLsb <= MAX_LSB,
        `phong.html differs from the §3 formula by up to ${diff.maxLsb} LSB: ${describeDiff(diff)} ` +
          `(images in ${path.relative(REPO_ROOT, OUTPUT)}/${id}.*.png)`,
      );
    });
  }
