// The research page's geometry pass in the browser: what the float64 reference is built on. On the
// bundled plane (flat, so every pixel's exact surface point is known, renderFlatPolygon)
// the pass's view-space positions, normals, uv and uv derivatives match the float64 geometry;
// the reference computed from the pass matches the reference from exact ray-plane hits; the
// page's state is left as it was; the texels and mip levels the reference builds in Node are the
// GPU's, bit for bit (except a JPEG decoded by another decoder: measured and bounded).
// The accuracy goals (goals.js) run first, on the same Chromium (shared-labs).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { REPO_ROOT } from '../../infra/browser.js';
import { sharedLab, closeSharedLabs } from '../harness/shared-labs.js';
import './goals.js';
import { RESEARCH_ENTRY } from '../../research/entry.js';
import { openPage, screenshot } from '../../infra/open-page.js';
import { decodePass, coverageMask, vec3At } from '../../research/reference/float-pass.js';
import { loadImage } from '../../research/reference/texture.js';
import { mipChain } from '../../research/reference/mipmap.js';
import { FACES } from '../../research/reference/cube-map.js';
import { renderReference } from '../../research/reference/page-reference.js';
import { renderFlatPolygon } from '../../research/reference/flat-polygon.js';
import { viewRay, worldToView, directionToView } from '../../research/reference/camera.js';
import { rayPlane, orderConvexPolygon } from '../../research/reference/intersect.js';
import { blinnPhong } from '../../research/reference/blinn-phong.js';
import { srgbEncode3, srgbDecode } from '../../research/reference/color.js';
import { readPageState, readPageTextures, sceneFromState } from '../../research/accuracy/page-state.js';
import { passQuantities, floatToImage } from '../../research/accuracy/measure.js';
import { decodePng } from '../harness/compare.js';

const W = 256;
const CAMERA = { position: [0, 0, 5], target: [0, 0, 0], fov: 70, aspect: 1 };
const PLANE = { mesh: 'plane', fixLights: 1, texture: 'none', axes: 0, ui: 0, size: `${W}x${W}` };
// A pixel's width on the plane at the default camera's distance (fov 70).
const PIXEL = (2 * 5 * Math.tan((35 * Math.PI) / 180)) / W;

let lab;
before(async () => {
  lab = await sharedLab({ imports: RESEARCH_ENTRY });
});
after(closeSharedLabs);

async function pass(page, quantities) {
  return decodePass(await page.evaluate((q) => window.lab.geometryPass({ quantities: q }), quantities));
}

test("geometry-pass.js: on the plane, positions, normals, uv and dFdx(uv) are the float64 geometry within the rasteriser's subpixel grid", async (t) => {
  const opened = await openPage(lab, 'phong.html', PLANE);
  try {
    const p = await pass(opened.page, ['position', 'normal', 'uv', 'uv.dx', 'uv.dy']);
    const corners = await opened.page.evaluate(() => Array.from(window.lab.mesh.geometry.attributes.position.array));
    const world = Array.from({ length: corners.length / 3 }, (_, i) => corners.slice(3 * i, 3 * i + 3));
    const xs = world.map((v) => v[0]),
      ys = world.map((v) => v[1]);
    const [x0, x1, y0, y1] = [Math.min(...xs), Math.max(...xs), Math.min(...ys), Math.max(...ys)];
    const plane = { point: worldToView(CAMERA, world[0]), normal: directionToView(CAMERA, [0, 0, 1]) };
    const uvAt = (px, py) => {
      const hit = rayPlane(viewRay(CAMERA, W, W, px, py), plane).point;
      return [(hit[0] - x0) / (x1 - x0), (hit[1] - y0) / (y1 - y0)];
    };
    const coverage = coverageMask(p);
    const worst = { position: 0, normal: 0, uv: 0, duv: 0 };
    let covered = 0;
    for (let i = 0; i < W * W; i++) {
      const px = i % W,
        py = Math.floor(i / W);
      const hit = rayPlane(viewRay(CAMERA, W, W, px, py), plane).point;
      const inside = hit[0] > x0 && hit[0] < x1 && hit[1] > y0 && hit[1] < y1;
      const margin = Math.min(hit[0] - x0, x1 - hit[0], hit[1] - y0, y1 - hit[1]);
      // Pixels whose centre is clearly inside are covered, clearly outside are not.
      if (Math.abs(margin) > 0.01) assert.equal(coverage[i], inside ? 1 : 0, `coverage at (${px}, ${py})`);
      if (!coverage[i]) continue;
      covered++;
      const err = (a, b) => Math.max(...a.map((x, k) => Math.abs(x - b[k])));
      worst.position = Math.max(worst.position, err(vec3At(p.buffers.position, i), hit));
      worst.normal = Math.max(worst.normal, err(vec3At(p.buffers.normal, i), [0, 0, 1]));
      worst.uv = Math.max(worst.uv, err(vec3At(p.buffers.uv, i).slice(0, 2), uvAt(px, py)));
      // dFdx: the next pixel to the right of the quad's left column minus it (coarse, per quad).
      const qx = px & ~1;
      const dx = uvAt(qx + 1, py).map((v, k) => v - uvAt(qx, py)[k]);
      worst.duv = Math.max(worst.duv, err(vec3At(p.buffers['uv.dx'], i).slice(0, 2), dx) / Math.hypot(...dx));
    }
    t.diagnostic(
      `${covered} pixels; worst |error|: position ${worst.position.toExponential(2)} (${(worst.position / PIXEL).toFixed(3)} px), normal ${worst.normal.toExponential(2)}, uv ${worst.uv.toExponential(2)}, dFdx(uv) ${(100 * worst.duv).toFixed(3)}% of its length`,
    );
    assert.ok(covered > 2500);
    // The rasteriser snaps vertices to its subpixel grid (SwiftShader: 1/16 pixel), so the
    // triangle it interpolates over is off by up to 1/32 pixel; the page's fragments see the
    // same snapped triangle, which is why the reference reads the pass instead of re-deriving it.
    assert.ok(worst.position < PIXEL / 16, 'view-space positions within the subpixel grid');
    assert.ok(worst.normal < 1e-6, 'normals');
    assert.ok(worst.uv < PIXEL / 16 / Math.SQRT2, 'uv, as the positions (the plane is sqrt(2) wide)');
    assert.ok(worst.duv < 1e-2, 'uv derivatives');
  } finally {
    await opened.close();
  }
});

test('page-reference.js: phong from the pass equals phong at the exact ray-plane hits within 0.1 of an 8-bit step', async (t) => {
  const opened = await openPage(lab, 'phong.html', { ...PLANE, camera: '-0.8,-0.8,1.5' });
  try {
    const { page } = opened;
    const p = await pass(page, passQuantities('phong', { color: false }));
    const state = await readPageState(page);
    const scene = sceneFromState(state, { root: REPO_ROOT, texels: await readPageTextures(page) });
    const fromPass = renderReference({ lesson: 'phong', pass: p, scene });
    const camera = { position: [-0.8, -0.8, 1.5], target: [0, 0, 0], fov: 70, aspect: 1 };
    const world = await page.evaluate(() => Array.from(window.lab.mesh.geometry.attributes.position.array));
    const points = Array.from({ length: world.length / 3 }, (_, i) => world.slice(3 * i, 3 * i + 3)).filter(
      (v, i, all) => all.findIndex((q) => q.join() === v.join()) === i,
    );
    const n = directionToView(camera, [0, 0, 1]);
    const exact = renderFlatPolygon({
      camera,
      width: W,
      height: W,
      corners: orderConvexPolygon(
        points.map((v) => worldToView(camera, v)),
        n,
      ),
      shade: (hit) =>
        srgbEncode3(
          blinnPhong({
            p: hit,
            n,
            cDiff: Array(3).fill(srgbDecode(204 / 255)),
            lights: scene.lights,
            roughness: scene.roughness,
            exposure: scene.exposure,
          }),
        ),
    });
    let worst = 0,
      count = 0;
    for (let i = 0; i < W * W; i++) {
      if (!exact.mask[i]) continue;
      count++;
      for (let c = 0; c < 3; c++) worst = Math.max(worst, Math.abs(fromPass.values[3 * i + c] - exact.values[3 * i + c]));
    }
    t.diagnostic(`${count} pixels, worst difference ${worst.toExponential(2)} (0..255 scale)`);
    assert.ok(count > 5000);
    // What is left is the subpixel snapping of the first test (the highlight is steep here).
    assert.ok(worst < 0.1);
  } finally {
    await opened.close();
  }
});

test('geometry-pass.js: the float colour target is the canvas wherever no edge is multisampled, and the page is left as it was', async () => {
  const opened = await openPage(lab, 'phong.html', { ...PLANE, camera: '0,0,2' });
  try {
    const { page } = opened;
    const before = await screenshot(page);
    const p = await pass(page, ['position', 'color']);
    const after = await screenshot(page);
    assert.ok(before.equals(after), 'the canvas draws the same frame after the pass');
    const state = await page.evaluate(() => {
      const { renderer, mesh, material, THREE } = window.lab;
      return {
        target: renderer.getRenderTarget(),
        clear: renderer.getClearColor(new THREE.Color()).getHex(THREE.LinearSRGBColorSpace),
        alpha: renderer.getClearAlpha(),
        material: mesh.material === material,
        children: mesh.children.map((c) => c.visible),
      };
    });
    assert.deepEqual(state, { target: null, clear: 0x707080, alpha: 1, material: true, children: [true] });
    // The plane is two triangles: away from their shared diagonal and the border, one fragment per pixel.
    const canvas = decodePng(after),
      color = floatToImage(p, p.buffers.color);
    const coverage = coverageMask(p);
    let differ = 0,
      compared = 0;
    for (let y = 2; y < W - 2; y++) {
      for (let x = 2; x < W - 2; x++) {
        const i = y * W + x;
        if (Math.abs(x - y) < 3 || Math.abs(x + y - W) < 3) continue; // either diagonal
        let inside = true;
        for (let dy = -1; dy <= 1; dy++) for (let dx = -1; dx <= 1; dx++) inside &&= coverage[i + dy * W + dx] === 1;
        if (!inside) continue;
        compared++;
        for (let c = 0; c < 3; c++) if (canvas.data[4 * i + c] !== color.data[4 * i + c]) differ++;
      }
    }
    assert.ok(compared > 5000);
    assert.equal(differ, 0, 'the 8-bit canvas stores round(255 x) of the shader output');
  } finally {
    await opened.close();
  }
});

test('geometry-pass.js: unknown quantities and missing attributes are refused by name; `covered` decodes to the same bits as the whole pass', async () => {
  const opened = await openPage(lab, 'phong.html', PLANE);
  try {
    const quantities = ['position', 'normal', 'uv', 'uv.dx', 'uv.dy', 'color'];
    const [whole, covered] = await opened.page.evaluate(
      (q) => Promise.all([false, true].map((c) => window.lab.geometryPass({ quantities: q, covered: c }))),
      quantities,
    );
    assert.deepEqual(covered.packed, quantities.slice(0, -1), 'every geometry quantity packed, the colour whole');
    const sent = (r) => Object.values(r.data).reduce((n, b) => n + b.length, 0);
    assert.ok(sent(covered) < 0.6 * sent(whole), `covered sends ${sent(covered)} base64 characters, the whole pass ${sent(whole)}`);
    const [a, b] = [decodePass(whole), decodePass(covered)];
    for (const q of quantities)
      assert.ok(Buffer.from(a.buffers[q].buffer).equals(Buffer.from(b.buffers[q].buffer)), `${q}: covered decodes to other bits`);

    const ask = (q) =>
      opened.page.evaluate(
        (quantities) =>
          window.lab.geometryPass({ quantities }).then(
            () => 'ok',
            (e) => e.message,
          ),
        q,
      );
    assert.match(await ask(['depth']), /^geometry-pass: unknown quantity 'depth'/);
    assert.match(await ask(['tangent']), /^geometry-pass: the mesh has no 'tangent' attribute/);
    const all = await opened.page.evaluate(() => window.lab.geometryPass().then((r) => r.quantities));
    assert.deepEqual(all, ['position', 'normal', 'uv'], 'by default every geometry quantity the mesh has');
  } finally {
    await opened.close();
  }
});

const bytes = (t) => ({ width: t.width, height: t.height, data: new Uint8Array(Buffer.from(t.data, 'base64')) });
const differing = (a, b) => {
  let n = 0,
    max = 0;
  for (let i = 0; i < a.length; i++) {
    if (i % 4 === 3) continue;
    const d = Math.abs(a[i] - b[i]);
    if (d) n++;
    max = Math.max(max, d);
  }
  return { n, max };
};

test("textureTexels: the GPU holds pngjs's decode of a PNG exactly, a JPEG within 3 of jpeg-js's, and the mip levels the reference builds", async (t) => {
  const opened = await openPage(lab, 'normalMapping.html', { size: '64x64', ui: 0 });
  try {
    const read = (uniform, level) =>
      opened.page.evaluate(
        async ([u, l]) => (await import('/research/page/texture-texels.js')).textureTexels(window.lab, u, { level: l }),
        [uniform, level],
      );
    const normalMap = bytes(await read('normalMap', 0));
    const png = loadImage(path.join(REPO_ROOT, 'data/textures/earthNormalMap_1k.png'));
    assert.deepEqual(differing(normalMap.data, png.data), { n: 0, max: 0 }, 'PNG: lossless, one decode');
    const earth = bytes(await read('diffuseTexture', 0));
    const jpeg = differing(earth.data, loadImage(path.join(REPO_ROOT, 'data/textures/earthmap1k.jpg')).data);
    t.diagnostic(
      `earthmap1k.jpg: Chromium and jpeg-js differ on ${jpeg.n} of ${(earth.data.length * 3) / 4} channels, by at most ${jpeg.max}`,
    );
    assert.ok(jpeg.max <= 3, 'JPEG decoders agree within the IDCT tolerance');
    for (const [uniform, level0] of [
      ['normalMap', normalMap],
      ['diffuseTexture', earth],
    ]) {
      const chain = mipChain(level0);
      for (const level of [1, 2, 5]) {
        assert.deepEqual(
          differing(bytes(await read(uniform, level)).data, chain[level].data),
          { n: 0, max: 0 },
          `${uniform} level ${level}`,
        );
      }
    }
  } finally {
    await opened.close();
  }
});

test("textureTexels: the cube map's mip levels are the reference's too, face by face", async () => {
  const opened = await openPage(lab, 'envMapping.html', { size: '64x64', ui: 0 });
  try {
    const read = (level) =>
      opened.page.evaluate(
        async (l) => (await import('/research/page/texture-texels.js')).textureTexels(window.lab, 'environmentMap', { level: l }),
        level,
      );
    const level0 = (await read(0)).faces.map(bytes);
    const level3 = (await read(3)).faces.map(bytes);
    FACES.forEach((face, k) => assert.deepEqual(differing(level3[k].data, mipChain(level0[k])[3].data), { n: 0, max: 0 }, face));
  } finally {
    await opened.close();
  }
});
