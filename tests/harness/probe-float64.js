// The float64 side of the inspector's probe checks (README "Inspector"), shared by the
// inspector's page tests in Chromium and the Firefox engine tests: the lesson's
// quantities (handout §3: n, l, v, h, n·l, n·h, the Blinn-Phong sum I; the mirror direction r of
// envMapping; section 5: the vertex shader's view-space tangent and the fragment shader's
// tangent-to-view matrix of normalMapping) evaluated in Node from the inputs lab.probe reports at
// a pixel (view-space position, normal, uv; the mesh's own attributes and the model-view matrix)
// and the lights of lab.uniforms, and how far the probed value is from them.
import { add, sub, scale, dot, normalize } from '../../research/reference/vec3.js';
import { srgbDecode } from '../../research/reference/color.js';

// Pixels of the sphere at the default camera of a 512x512 page (its disc is about 74 px wide
// around the centre): a 7x7 grid, of which the first PIXELS covered ones are probed.
export const GRID = [];
for (let y = 196; y <= 316; y += 20) for (let x = 196; x <= 316; x += 20) GRID.push([x, y]);
export const PIXELS = 20;

// float32 precision, relative to the value's largest component: a few units in the last place
// (2^-23 ≈ 1.2e-7), as the GPU's inversesqrt and interpolation round; the Blinn-Phong sum raises
// n·h to m = 256, which multiplies its relative error by m.
export const TIGHT = 1e-6;
export const POW = 3e-5;

// Each takes q = { position, normal, uv, object: { position, normal, tangent, bitangent },
// modelView (16 numbers, column-major), roughness, lights: [{ position, color }] }.
export const light = (k) => (q) => normalize(sub(q.lights[k].position, q.position));
export const toCamera = (q) => normalize(scale(q.position, -1));
export const fromCamera = (q) => normalize(q.position);
export const phongN = (q) => normalize(q.normal);
export const halfway = (k) => (q) => normalize(add(light(k)(q), toCamera(q)));
export const nDotL = (k) => (q) => Math.max(dot(phongN(q), light(k)(q)), 0);
export const nDotH = (k) => (q) => Math.max(dot(phongN(q), halfway(k)(q)), 0);
export const uvOf = (q) => q.uv;

/** The handout's sum (section 3) with c_diff the texture "none" (#cccccc) decoded, c_spec = 1. */
export function sum(q) {
  const cDiff = srgbDecode(204 / 255);
  let I = [0, 0, 0];
  q.lights.forEach((l, k) => {
    const toLight = sub(l.position, q.position);
    const r2 = dot(toLight, toLight);
    const term = ((cDiff + nDotH(k)(q) ** (1 / q.roughness)) * nDotL(k)(q)) / r2;
    I = add(I, scale(l.color, term));
  });
  return I;
}

/** The model-view matrix times [x, y, z, w] (column-major, as GLSL's mat4 * vec4). */
const modelViewTimes = (m, [x, y, z, w]) => [0, 1, 2, 3].map((r) => m[r] * x + m[4 + r] * y + m[8 + r] * z + m[12 + r] * w);
/** The vertex shader's view-space position: modelViewMatrix * vec4(position, 1.0). */
export const viewPosition = (q) => modelViewTimes(q.modelView, [...q.object.position, 1]);
/** A direction along the surface in view space, as normalMapping's vertex shader: mat3(modelViewMatrix) * t. */
const along = (name) => (q) => modelViewTimes(q.modelView, [...q.object[name], 0]).slice(0, 3);
export const viewTangent = along('tangent');
export const viewBitangent = along('bitangent');
/** The tangent-to-view matrix by columns, normalize of each interpolated direction (section 5). */
export const tangentToView = (q) => [normalize(viewTangent(q)), normalize(viewBitangent(q)), normalize(q.normal)];
/** That matrix times (1, 2, 3): T + 2B + 3N, the product the inspector draws for a chosen vector. */
export const tangentToViewTimes123 = (q) => {
  const [T, B, N] = tangentToView(q);
  return add(add(T, scale(B, 2)), scale(N, 3));
};

/** GLSL's reflect(v, n) of the view direction about the normal (envMapping's r). */
export function mirror(q) {
  const v = normalize(q.position);
  const n = normalize(q.normal);
  return sub(v, scale(n, 2 * dot(n, v)));
}

// page -> its params and [variable, iteration, float64 value from the probe's inputs, tolerance,
// and optionally the rest of the choice (a matrix's column or vector), the probe's field compared
// ('value', or 'shown': the vector a matrix draws)]
export const PROBE_CASES = {
  'phong.html': {
    params: { texture: 'none' },
    probes: [
      ['main.n', -1, phongN, TIGHT],
      ['main.v', -1, toCamera, TIGHT],
      ['for.l', 0, light(0), TIGHT],
      ['for.l', 1, light(1), TIGHT],
      ['for.h', 0, halfway(0), TIGHT],
      ['for.h', 1, halfway(1), TIGHT],
      ['for.nDotL', 0, nDotL(0), TIGHT],
      ['for.nDotL', 1, nDotL(1), TIGHT],
      ['for.nDotH', 0, nDotH(0), TIGHT],
      ['main.I', -1, sum, POW],
    ],
  },
  'normalMapping.html': {
    // A camera off the axes: the model-view matrix is a real rotation.
    params: { texture: 'none', camera: '1.5,2,4' },
    probes: [
      ['main.N', -1, phongN, TIGHT],
      ['main.v', -1, toCamera, TIGHT],
      ['for.l', 0, light(0), TIGHT],
      ['for.h', 1, halfway(1), TIGHT],
      ['main.tangentToView', -1, tangentToView, TIGHT],
      ['main.tangentToView', -1, tangentToViewTimes123, TIGHT, { column: -1, vector: '1,2,3' }, 'shown'],
      ['vertex:vTangent', -1, viewTangent, TIGHT],
      ['vertex:vBitangent', -1, viewBitangent, TIGHT],
      ['vertex:main.viewPosition', -1, viewPosition, TIGHT],
    ],
  },
  'envMapping.html': {
    params: {},
    probes: [
      ['main.v', -1, fromCamera, TIGHT],
      ['main.n', -1, phongN, TIGHT],
      ['main.r', -1, mirror, TIGHT],
    ],
  },
  'simpleTexture.html': { params: {}, probes: [['vUv', -1, uvOf, TIGHT]] },
};

/**
 * In the page: lab.inspect(choice), then lab.probe at each of `pixels`; resolves
 * [{ probe, lights, roughness }] with the lights and roughness of lab.uniforms (none on a page
 * without them). Runs in either engine (page.evaluate of puppeteer-core over CDP or BiDi).
 */
export async function probeAll(page, choice, pixels) {
  // One copy of the lights in the answer: WebDriver BiDi serialises an object met twice as a
  // reference to the first (W3C WebDriver BiDi, "serialize as a remote value"), which
  // puppeteer-core gives back as undefined, so the rows are put together here, not in the page.
  const { probes, lights, roughness } = await page.evaluate(
    async (c, list) => {
      await window.lab.inspect(c);
      const u = window.lab.uniforms;
      const lights = u.lightPositions
        ? u.lightPositions.value.map((p, k) => ({ position: p.toArray(), color: u.lightColors.value[k].toArray() }))
        : [];
      const roughness = u.roughness?.value ?? null;
      const probes = [];
      for (const [x, y] of list) probes.push(await window.lab.probe(x, y));
      return { probes, lights, roughness };
    },
    choice,
    pixels,
  );
  return probes.map((probe) => ({ probe, lights, roughness }));
}

/** The first `count` pixels of GRID that lab.probe finds on the mesh, as [x, y]. */
export async function coveredPixels(page, count = PIXELS) {
  return (await probeAll(page, null, GRID))
    .filter((r) => r.probe.covered)
    .slice(0, count)
    .map((r) => [r.probe.x, r.probe.y]);
}

const f32 = (v) => (Array.isArray(v) ? v.map(Math.fround) : Math.fround(v));

/** How a test names a PROBE_CASES row: its variable, iteration and the rest of its choice. */
export const rowName = ([variable, iteration, , , rest]) =>
  `${variable}${iteration >= 0 ? ` at iteration ${iteration}` : ''}${rest ? ` ${JSON.stringify(rest)}` : ''}`;

/** The choice of a PROBE_CASES row, as lab.inspect takes it. */
export const choiceOf = ([variable, iteration, , , rest = {}]) => ({ variable, iteration, ...rest });

/**
 * The largest difference between the probed values of `results` (probeAll's; `field` of each
 * probe) and `formula` in float64 from each probe's own inputs, relative to the expected value's
 * largest component. The lights go in as the float32 uniforms the GPU holds. Throws, naming
 * `variable`, when a probe is for another variable, was not reached, or has another number of
 * components.
 */
export function worstDifference(results, variable, formula, field = 'value') {
  let worst = 0;
  for (const { probe, lights, roughness } of results) {
    if (probe.variable !== variable) throw new Error(`probe-float64: probed ${probe.variable}, expected ${variable}`);
    if (!probe.reached) throw new Error(`probe-float64: (${probe.x}, ${probe.y}): ${variable} not reached`);
    const { position, normal, uv, object, modelView } = probe.inputs;
    const q = {
      position,
      normal,
      uv,
      object,
      modelView,
      roughness,
      lights: lights.map((l) => ({ position: f32(l.position), color: f32(l.color) })),
    };
    const expected = [formula(q)].flat(2);
    const got = [probe[field]].flat(2);
    if (got.length !== expected.length)
      throw new Error(`probe-float64: ${variable}: ${got.length} components, expected ${expected.length}`);
    const size = Math.max(...expected.map(Math.abs)) || 1;
    for (let i = 0; i < got.length; i++) worst = Math.max(worst, Math.abs(got[i] - expected[i]) / size);
  }
  return worst;
}
