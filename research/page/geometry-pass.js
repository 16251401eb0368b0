// Float render of what a lesson's fragment shader receives, read back for the float64
// reference renderer in Node (the research room's reference and its accuracy README).
// Loaded on demand by lab.geometryPass(options) (the research plugin adds it), never by the
// lessons themselves.
//
// Each quantity is drawn in its own pass into an RGBA32F render target the size of the canvas
// (drawing-buffer pixels, so the pixel ratio is included), without MSAA and with the lesson's
// own camera, and read back with readRenderTargetPixels:
// - position, normal, uv, tangent, bitangent: the varyings the pages' solutions interpolate
//   (view space: modelViewMatrix * position, normalMatrix * normal, mat3(modelViewMatrix) *
//   tangent/bitangent, as phong.html and normalMapping.html write them), xyz, w = 1 where a front
//   face of the mesh is nearest, 0 (the clear value) elsewhere. The page draws back faces flat in
//   a separate child mesh (the lesson material's); it is hidden here, so w marks front faces only.
// - the same name + '.dx' or '.dy' (e.g. 'uv.dx'): dFdx/dFdy of that varying, the screen-space
//   differences the GPU's texture unit takes its level of detail from (per 2x2 quad, on the
//   triangle that covers the pixel), which the reference cannot rebuild from neighbouring
//   pixels where those belong to another triangle.
// - color: the page's own frame (lab.scene with the mesh's material as it is: the lesson's, or
//   the warning colour after a shader error; lights updated by lab.render()) drawn into the
//   float target instead of the 8-bit canvas, so a NaN or Inf the lesson writes survives to be
//   counted instead of being turned into a byte.
// Float targets need EXT_color_buffer_float (WebGL2; SwiftShader and desktop GPUs have it).
//
// The result is plain JSON: { width, height, data: { quantity: base64 of Float32Array bytes } }
// with rows top to bottom (the order of PNG snapshots; WebGL reads bottom to top), so
// page.evaluate hands a few MB to Node as strings instead of millions of numbers.

import { packCovered } from './covered-pixels.js';
import { toBase64 } from './base64.js';

const VARYINGS = {
  position: { value: 'viewPosition.xyz' },
  normal: { value: 'normalMatrix * normal', attribute: 'normal' },
  uv: { value: 'vec3(uv, 0.0)', attribute: 'uv' },
  tangent: { value: 'mat3(modelViewMatrix) * tangent', attribute: 'tangent', declare: 'attribute vec3 tangent;' },
  bitangent: { value: 'mat3(modelViewMatrix) * bitangent', attribute: 'bitangent', declare: 'attribute vec3 bitangent;' },
};
const DERIVATIVES = { '': (v) => v, '.dx': (v) => `dFdx(${v})`, '.dy': (v) => `dFdy(${v})` };
export const GEOMETRY_QUANTITIES = Object.keys(VARYINGS);
export const QUANTITIES = [...Object.keys(DERIVATIVES).flatMap((suffix) => GEOMETRY_QUANTITIES.map((q) => q + suffix)), 'color'];

/** 'uv.dx' -> { varying: 'uv', suffix: '.dx' }. */
function parse(quantity) {
  const [, varying, suffix = ''] = /^(\w+)(\.d[xy])?$/.exec(quantity) ?? [];
  return { varying, suffix };
}

// One material per quantity, kept for the page's lifetime: a sweep calls the pass hundreds of
// times, and compiling a program each time cost most of a call (bench RESULTS, "Float passes").
const materials = new Map();

function passMaterial(THREE, quantity) {
  if (!materials.has(quantity)) materials.set(quantity, makeMaterial(THREE, quantity));
  return materials.get(quantity);
}

function makeMaterial(THREE, quantity) {
  const { varying, suffix } = parse(quantity);
  const { value, declare = '' } = VARYINGS[varying];
  return new THREE.ShaderMaterial({
    // gl_Position is computed exactly as in the lessons' vertex shaders, so the same pixels are
    // covered and every varying is interpolated at the same sample points as on the page.
    vertexShader: `${declare}
varying vec3 vValue;
void main() {
  vec4 viewPosition = modelViewMatrix * vec4(position, 1.0);
  gl_Position = projectionMatrix * viewPosition;
  vValue = ${value};
}`,
    // w is written, not interpolated: a constant 1 through barycentric weights need not stay 1.
    fragmentShader: `varying vec3 vValue;\nvoid main() { gl_FragColor = vec4(${DERIVATIVES[suffix]('vValue')}, 1.0); }`,
    side: THREE.FrontSide,
  });
}

/** Reads an RGBA float target top row first, as a Float32Array. */
function readTarget(renderer, target, width, height) {
  const raw = new Float32Array(width * height * 4);
  renderer.readRenderTargetPixels(target, 0, 0, width, height, raw);
  const rows = new Float32Array(raw.length);
  const stride = width * 4;
  for (let y = 0; y < height; y++) rows.set(raw.subarray((height - 1 - y) * stride, (height - y) * stride), y * stride);
  return rows;
}

/**
 * lab: window.lab of a lesson page. quantities: any of QUANTITIES; by default every geometry
 * quantity the mesh has (tangent and bitangent only on pages that compute them). `covered`:
 * the geometry quantities only at the pixels the mesh covers (packCovered), which
 * the float64 reference's decodePass expands to the same full buffers.
 * @returns {Promise<{width: number, height: number, quantities: string[], data: Object<string, string>, coverage?: string, packed?: string[]}>}
 */
export async function geometryPass(lab, { quantities, covered = false } = {}) {
  const { THREE, renderer, scene, camera, mesh } = lab;
  const attributes = mesh.geometry.attributes;
  const attribute = (q) => VARYINGS[parse(q).varying]?.attribute;
  const has = (q) => q === 'color' || !attribute(q) || Boolean(attributes[attribute(q)]);
  const wanted = quantities ?? GEOMETRY_QUANTITIES.filter(has);
  for (const q of wanted) {
    if (!QUANTITIES.includes(q)) throw new Error(`geometry-pass: unknown quantity '${q}' (known: ${QUANTITIES.join(', ')})`);
    if (!has(q))
      throw new Error(
        `geometry-pass: the mesh has no '${attribute(q)}' attribute for '${q}' (only pages that ask for tangents compute them)`,
      );
  }
  if (!renderer.extensions.has('EXT_color_buffer_float')) {
    throw new Error('geometry-pass: this WebGL context cannot render to float targets (EXT_color_buffer_float missing)');
  }

  // Runs the page's per-frame hooks (lights to view space, back-face sync) and settles after a
  // frame, so what is drawn below is exactly the state the page shows.
  await lab.render();

  const size = renderer.getDrawingBufferSize(new THREE.Vector2());
  const { x: width, y: height } = size;
  const target = new THREE.WebGLRenderTarget(width, height, {
    type: THREE.FloatType,
    format: THREE.RGBAFormat,
    minFilter: THREE.NearestFilter,
    magFilter: THREE.NearestFilter,
    generateMipmaps: false,
    depthBuffer: true,
    samples: 0,
  });
  const saved = {
    target: renderer.getRenderTarget(),
    clearColor: renderer.getClearColor(new THREE.Color()),
    clearAlpha: renderer.getClearAlpha(),
    material: mesh.material,
    children: mesh.children.map((child) => child.visible),
  };
  const buffers = {};
  try {
    renderer.setRenderTarget(target);
    for (const q of wanted) {
      if (q === 'color') {
        // The page's frame as it is: background, back faces, helpers and all.
        renderer.setClearColor(saved.clearColor, saved.clearAlpha);
        renderer.render(scene, camera);
      } else {
        mesh.material = passMaterial(THREE, q);
        mesh.material.wireframe = saved.material.wireframe; // the same primitives as the page
        mesh.children.forEach((child) => {
          child.visible = false;
        });
        renderer.setClearColor(0x000000, 0);
        // The mesh alone as the root: no background, axes or helpers, its own world matrix.
        renderer.render(mesh, camera);
        mesh.material = saved.material;
        mesh.children.forEach((child, i) => {
          child.visible = saved.children[i];
        });
      }
      buffers[q] = readTarget(renderer, target, width, height);
    }
  } finally {
    mesh.material = saved.material;
    mesh.children.forEach((child, i) => {
      child.visible = saved.children[i];
    });
    renderer.setRenderTarget(saved.target);
    renderer.setClearColor(saved.clearColor, saved.clearAlpha);
    target.dispose();
  }
  const packing = covered ? packCovered(buffers, width * height) : { buffers, packed: [] };
  const data = Object.fromEntries(Object.entries(packing.buffers).map(([q, b]) => [q, toBase64(new Uint8Array(b.buffer))]));
  const result = { width, height, quantities: wanted, data };
  return packing.coverage ? { ...result, coverage: toBase64(packing.coverage), packed: packing.packed } : result;
}
