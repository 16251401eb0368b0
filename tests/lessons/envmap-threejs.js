// envMapping.html against three.js's own per-fragment cube-map reflection (handout §4).
//
// §4 asks for an ideal mirror: each point shows the environment along r = reflect(v, n), in
// view space, with the environment fixed to the camera. At the default camera the view
// rotation is the identity, so three's MeshPhongMaterial, which reflects in world space per
// fragment (its envmap_fragment chunk, ENV_WORLDPOS for PHONG), must show the same picture when
// nothing else contributes: black diffuse and specular, no emissive, no lights in the scene,
// combine = AddOperation with reflectivity 1 (outgoing light = the envMap texel), no tone
// mapping and a linear output colour space (as the pages' viewer sets it), the same cube texture:
// the layer's, a render target's (copyCubeMap), which three.js samples without the x flip it applies to an
// image CubeTexture (WebGLMaterials.js), so the handout's plain textureCube(environmentMap, r)
// is the picture to match. Both are rendered in the same page, so only the shaders differ: in
// every engine here (engines()).
import { test, before } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { REPO_ROOT } from '../../infra/browser.js';
import { engines } from '../../infra/engines.js';
import { openPage, pngBytes } from '../../infra/open-page.js';
import { openMutatedPage } from '../harness/mutate.js';
import { sharedLab } from '../harness/shared-labs.js';
import { RESEARCH_ENTRY } from '../../research/entry.js';
import { decodePng, encodePng } from '../harness/compare.js';
import { compareOnMask, describeDiff, rgbValues, erode, diffImage } from '../../research/reference/image-diff.js';

const PAGE = 'envMapping.html';
const OUTPUT = path.join(REPO_ROOT, 'tests/output/lessons/envmap');
const MAX_LSB = 1;
// Covered pixels at 512 x 512 from the default camera (distance 5, fov 70): the unit sphere's
// silhouette has a radius of about 74.6 pixels (tan(asin(1/5)) / tan(35 deg) * 256), ~17,000
// pixels inside; the teapot fills much less of its bounding sphere (~4,500 after the border).
const MESHES = [
  { mesh: 'sphere', minCompared: 15_000 },
  { mesh: 'teapot', minCompared: 4_000 },
];

const ENGINES = engines();
let lab;
const others = {}; // engine -> session, for the engines after Chromium
before(async () => {
  lab = await sharedLab({ imports: RESEARCH_ENTRY });
  for (const engine of ENGINES.filter((e) => e !== 'chromium')) others[engine] = await sharedLab({ engine, imports: RESEARCH_ENTRY });
  fs.mkdirSync(OUTPUT, { recursive: true });
});

/**
 * In the page: the lesson's snapshot, a coverage snapshot (white where the nearest surface is
 * a front face, red on back faces, which the lesson paints #aaa000 and a FrontSide material
 * culls) and three's snapshot, then the lesson's material back. Data URLs, plus the setup.
 */
function renderBoth(page) {
  return page.evaluate(async () => {
    const { mesh, THREE, renderer, scene, uniforms } = window.lab;
    const lesson = mesh.material;
    const shots = { lesson: await window.lab.snapshot() };
    mesh.material = new THREE.ShaderMaterial({
      side: THREE.DoubleSide,
      vertexShader: 'void main() { gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0); }',
      fragmentShader: 'void main() { gl_FragColor = gl_FrontFacing ? vec4(1.0) : vec4(1.0, 0.0, 0.0, 1.0); }',
    });
    shots.coverage = await window.lab.snapshot();
    mesh.material.dispose();
    mesh.material = new THREE.MeshPhongMaterial({
      color: 0x000000,
      specular: 0x000000,
      shininess: 0,
      envMap: uniforms.environmentMap.value,
      combine: THREE.AddOperation,
      reflectivity: 1,
    });
    shots.three = await window.lab.snapshot();
    const setup = {
      emissive: mesh.material.emissive.getHex(),
      envMapRotation: mesh.material.envMapRotation.toArray().slice(0, 3),
      toneMapping: renderer.toneMapping === THREE.NoToneMapping,
      linearOutput: renderer.outputColorSpace === THREE.LinearSRGBColorSpace,
      lights: (() => {
        let n = 0;
        scene.traverse((o) => {
          if (o.isLight && o.visible) n++;
        });
        return n;
      })(),
      cubeTexture: Boolean(uniforms.environmentMap.value?.isCubeTexture),
      renderTargetTexture: Boolean(uniforms.environmentMap.value?.isRenderTargetTexture),
      camera: window.lab.camera.position.toArray(),
    };
    mesh.material.dispose();
    mesh.material = lesson;
    await window.lab.render();
    return { shots, setup };
  });
}

/** Renders both materials and compares them on the eroded front-face coverage. */
async function compareWithThree(page, name) {
  const { shots, setup } = await renderBoth(page);
  const png = Object.fromEntries(Object.entries(shots).map(([k, v]) => [k, pngBytes(v)]));
  const image = Object.fromEntries(Object.entries(png).map(([k, v]) => [k, decodePng(v)]));
  const { width, height } = image.lesson;

  // Front faces only, minus a 1-pixel border: silhouettes and front/back boundaries are
  // multisampled blends that the two materials need not share.
  const front = new Uint8Array(width * height);
  const c = image.coverage.data;
  for (let i = 0; i < front.length; i++) front[i] = c[4 * i] === 255 && c[4 * i + 1] === 255 && c[4 * i + 2] === 255 ? 1 : 0;
  const mask = erode(front, width, height, 1);
  const reference = rgbValues(image.three);
  const diff = compareOnMask(image.lesson, reference, mask);

  for (const [k, v] of Object.entries(png)) fs.writeFileSync(path.join(OUTPUT, `${name}.${k}.png`), v);
  fs.writeFileSync(path.join(OUTPUT, `${name}.diff.png`), encodePng(diffImage(image.lesson, reference, mask)));
  return { setup, diff };
}

const EXPECTED_SETUP = {
  emissive: 0,
  envMapRotation: [0, 0, 0],
  toneMapping: true,
  linearOutput: true,
  lights: 0,
  cubeTexture: true,
  renderTargetTexture: true,
  camera: [0, 0, 5],
};

for (const engine of ENGINES)
  for (const { mesh, minCompared } of MESHES) {
    test(`${engine === 'chromium' ? '' : `${engine}: `}§4 environment mapping: ${mesh} at the default camera matches three.js's MeshPhongMaterial reflection within ${MAX_LSB} LSB`, async (t) => {
      const opened = await openPage(engine === 'chromium' ? lab : others[engine], PAGE, { mesh, axes: 0 });
      try {
        const { setup, diff } = await compareWithThree(opened.page, engine === 'chromium' ? mesh : `${mesh}-${engine}`);
        assert.deepEqual(
          setup,
          EXPECTED_SETUP,
          "nothing but the environment may reach three's output, and the view rotation must be the identity",
        );
        t.diagnostic(describeDiff(diff));

        assert.ok(diff.count >= minCompared, `only ${diff.count} pixels compared (need >= ${minCompared}): is the ${mesh} in view?`);
        assert.ok(
          diff.maxLsb <= MAX_LSB,
          `${PAGE} differs from three's reflection by up to ${diff.maxLsb} LSB: ${describeDiff(diff)} ` +
            `(images in tests/output/lessons/envmap/${mesh}.*.png)`,
        );
      } finally {
        await opened.close();
      }
    });
  }

// The x flip three.js applies to image cube maps, written into the shader by a student who
// knows that convention, mirrors the world left to right: on the layer's cube map it must fail
// this comparison (and without the layer's copy the plain lookup would be the one failing).
test('§4 mutation check: a page that flips x in the lookup fails the comparison', async (t) => {
  const opened = await openMutatedPage(
    lab,
    PAGE,
    { mesh: 'sphere', axes: 0 },
    {
      line: 'color = textureCube(environmentMap, r).rgb;',
      replacement: 'color = textureCube(environmentMap, vec3(-r.x, r.y, r.z)).rgb; /* mutated */',
      marker: '/* mutated */',
    },
  );
  try {
    const { page } = opened;
    const { diff } = await compareWithThree(page, 'sphere-mutated');
    t.diagnostic(describeDiff(diff));
    assert.ok(diff.maxLsb > MAX_LSB && diff.overOne > diff.count / 10, `the x-flipped lookup went unnoticed: ${describeDiff(diff)}`);
  } finally {
    await opened.close();
  }
});
