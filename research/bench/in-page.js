// The bench inside a lesson page: builds the rows (lesson, variants,
// baselines, probes, proposals) as materials and geometries on the page's own mesh, times them
// frame by frame in turn, and reads back each row's picture. The bench run imports it into the
// page with page.evaluate and a dynamic import() of this module's URL; state lives in this module.
//
// Timing: rows alternate frame by frame in one page (same mesh, lights, camera), rotating which
// row starts each round, so drift (other processes on a 2-core machine, the JIT warming up)
// falls on every row alike. A frame is renderer.render plus a 1-pixel gl.readPixels: WebGL only
// queues commands, and a read waits for them (in Chromium gl.finish() does not).

import * as THREE from 'three';
import { buildVariant, sphereMesh } from '../page/variants.js';
import { LIGHTS } from '../../js/material.js';
import { loadTexture } from '../../js/assets.js';
import { buildBaseline, addPointLights } from './baselines.js';
import { PROBES } from './probes.js';
import { PROPOSALS } from './proposals.js';

const rows = new Map();
let lab = null;
let base = null; // the page's own geometry
let pageBackFaces = true; // whether the page draws its back-face pass in this view (js/material.js)

function shaderRow(fragmentShader, defines = {}) {
  const lesson = lab.material;
  return {
    material: new THREE.ShaderMaterial({
      vertexShader: lesson.vertexShader,
      fragmentShader,
      uniforms: lesson.uniforms,
      defines: { ...lesson.defines, ...defines },
      side: lesson.side,
    }),
  };
}

async function buildRow(spec) {
  const lesson = lab.material;
  const sources = { vertex: lesson.vertexShader, fragment: lesson.fragmentShader };
  switch (spec.kind) {
    case 'lesson':
      return { material: lesson };
    case 'variant':
      return { material: buildVariant(lesson, spec.spec, { sources, renderer: lab.renderer }).material };
    case 'sphere':
      return { material: lesson, geometry: sphereMesh(spec.segments, { tangents: Boolean(lesson.uniforms.normalMap) }).geometry };
    case 'texture': {
      const { material } = buildVariant(lesson, {}, { sources });
      material.uniforms = { ...material.uniforms, [spec.uniform]: { value: await loadTexture(spec.url) } };
      return { material };
    }
    case 'baseline':
      return buildBaseline(THREE, spec.baseline, lesson.uniforms);
    case 'probe':
      return shaderRow(PROBES[spec.probe].fragment(lesson.fragmentShader), PROBES[spec.probe].defines);
    case 'proposal':
      return shaderRow(PROPOSALS[spec.proposal].fragment(lesson.fragmentShader));
    case 'no-back-faces':
      return { material: lesson, backFaces: false };
    case 'flat':
      return { material: new THREE.MeshBasicMaterial({ color: 0x888888 }) };
    case 'empty':
      return { material: lesson, visible: false };
    default:
      throw new Error(`bench/in-page: unknown row kind '${spec.kind}'`);
  }
}

function show(row) {
  const { mesh, renderer } = lab;
  const geometry = row.geometry ?? base;
  mesh.material = row.material;
  mesh.geometry = geometry;
  for (const child of mesh.children) {
    child.geometry = geometry;
    // A row may force the back-face pass on or off; otherwise it is as the page has it.
    child.visible = row.backFaces ?? pageBackFaces;
  }
  mesh.visible = row.visible !== false;
  renderer.outputColorSpace = row.outputColorSpace ?? THREE.LinearSRGBColorSpace;
}

/**
 * Builds the rows and compiles their programs. specs: [{ id, kind, ... }]. Rows that cannot be
 * built (a probe that does not apply) come back with their error instead. pageBackFaces: whether
 * the page itself draws its back-face pass in this view (it skips it for a closed mesh seen
 * from outside), which the rows that do not force it follow.
 * @returns {Promise<{ rows: { id: string, error?: string }[], pageBackFaces: boolean }>}
 */
export async function setup(pageLab, specs) {
  lab = pageLab;
  await lab.render(); // lights to view space, back-face pass in step
  base = lab.mesh.geometry;
  pageBackFaces = lab.mesh.children.every((child) => child.visible);
  if (lab.uniforms.lightPositions) addPointLights(THREE, lab.scene, LIGHTS, lab.uniforms.exposure.value);
  const out = [];
  for (const spec of specs) {
    try {
      const row = await buildRow(spec);
      if (spec.backFaces !== undefined) row.backFaces = spec.backFaces;
      rows.set(spec.id, row);
      frame(row); // compiles and uploads now, not in the timed rounds
      const error = glError();
      out.push(error ? { id: spec.id, error } : { id: spec.id });
    } catch (error) {
      out.push({ id: spec.id, error: error.message });
    }
  }
  show({ material: lab.material });
  return { rows: out, pageBackFaces };
}

function glError() {
  const gl = lab.renderer.getContext();
  const e = gl.getError();
  return e ? `WebGL error 0x${e.toString(16)}` : null;
}

const pixel = new Uint8Array(4);
function frame(row) {
  show(row);
  const { renderer, scene, camera } = lab;
  const gl = renderer.getContext();
  const t0 = performance.now();
  renderer.render(scene, camera);
  gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
  return performance.now() - t0;
}

/**
 * Times every built row: `warmup` untimed rounds, then `frames` rounds of one frame per row.
 * @returns {{ [id: string]: number[] }} milliseconds per frame, in round order
 */
export function time({ ids = [...rows.keys()], frames = 31, warmup = 3 } = {}) {
  const list = ids.map((id) => [id, rows.get(id)]);
  const times = Object.fromEntries(ids.map((id) => [id, []]));
  for (let round = -warmup; round < frames; round++) {
    for (let j = 0; j < list.length; j++) {
      const [id, row] = list[(j + Math.max(0, round)) % list.length];
      const ms = frame(row);
      if (round >= 0) times[id].push(ms);
    }
  }
  show({ material: lab.material });
  return times;
}

/** One row's picture: RGBA bytes, top row first (as a PNG), base64. */
export function capture(id) {
  frame(rows.get(id));
  const gl = lab.renderer.getContext();
  const { drawingBufferWidth: width, drawingBufferHeight: height } = gl;
  const raw = new Uint8Array(width * height * 4);
  gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, raw);
  const rowsTopDown = new Uint8Array(raw.length);
  const stride = width * 4;
  for (let y = 0; y < height; y++) rowsTopDown.set(raw.subarray((height - 1 - y) * stride, (height - y) * stride), y * stride);
  show({ material: lab.material });
  let text = '';
  for (let i = 0; i < rowsTopDown.length; i += 0x8000) text += String.fromCharCode.apply(null, rowsTopDown.subarray(i, i + 0x8000));
  return { width, height, data: btoa(text) };
}
