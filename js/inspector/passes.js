// The inspector's draws beside the lesson's: its copy of the student's shader (one
// ShaderMaterial, worn by the mesh while a variable is shown), drawn also into float render
// targets (WebGL 2 with EXT_color_buffer_float, which three.js enables) and read back: the whole
// view for the range and the NaN and infinity counts, one pixel for the probe. The targets get a
// stand-in mesh of their own, sharing the lesson mesh's geometry and transform, so nothing else of
// the scene (axes, back faces, environment) is drawn into them.

import * as THREE from 'three';
import { MODES, CLASSES } from './glsl.js';

// The layer's inputs at a pixel: in view space as the lessons' vertex shaders compute them
// (tangent and bitangent as normalMapping's, by the upper 3x3 of the model-view matrix), and the
// attributes themselves, interpolated, in the mesh's own space: with the model-view matrix they
// give a float64 reference for whatever a vertex shader computes from them.
const PARTS = ['position', 'normal', 'uv', 'tangent', 'bitangent', 'objectPosition', 'objectNormal', 'objectTangent', 'objectBitangent'];
const INPUTS_VERTEX = `
attribute vec3 tangent;
attribute vec3 bitangent;
varying vec3 vLab[${PARTS.length}];
void main() {
  vec4 viewPosition = modelViewMatrix * vec4(position, 1.0);
  gl_Position = projectionMatrix * viewPosition;
  vLab[0] = viewPosition.xyz;
  vLab[1] = normalMatrix * normal;
  vLab[2] = vec3(uv, 0.0);
  vLab[3] = mat3(modelViewMatrix) * tangent;
  vLab[4] = mat3(modelViewMatrix) * bitangent;
  vLab[5] = position;
  vLab[6] = normal;
  vLab[7] = tangent;
  vLab[8] = bitangent;
}`;
const INPUTS_FRAGMENT = `
uniform int labInputsPart;
varying vec3 vLab[${PARTS.length}];
void main() {
  vec3 value = vLab[0];
${PARTS.slice(1)
  .map((_, k) => `  if (labInputsPart == ${k + 1}) value = vLab[${k + 1}];`)
  .join('\n')}
  gl_FragColor = vec4(value, 1.0);
}`;

/** The passes of one page: viewer (the page's), mesh (the lesson's). */
export function createPasses({ viewer, mesh }) {
  const { renderer, camera } = viewer;
  const stage = new THREE.Scene();
  const proxy = new THREE.Mesh(mesh.geometry);
  proxy.matrixAutoUpdate = false;
  stage.add(proxy);
  const inputs = new THREE.ShaderMaterial({
    vertexShader: INPUTS_VERTEX,
    fragmentShader: INPUTS_FRAGMENT,
    uniforms: { labInputsPart: { value: 0 } },
  });
  const options = { type: THREE.FloatType, format: THREE.RGBAFormat, depthBuffer: true };
  const pixel = new THREE.WebGLRenderTarget(1, 1, options);
  const whole = new THREE.WebGLRenderTarget(1, 1, options);
  const one = new Float32Array(4);
  let all = new Float32Array(4);
  const clear = new THREE.Color();

  /** Draws the stand-in wearing `material` into `target` seen by `eye`, cleared to 0 (no coverage). */
  function draw(target, material, eye) {
    mesh.updateMatrixWorld();
    proxy.geometry = mesh.geometry;
    proxy.matrix.copy(mesh.matrixWorld);
    proxy.matrixWorld.copy(mesh.matrixWorld);
    proxy.material = material;
    renderer.getClearColor(clear);
    const alpha = renderer.getClearAlpha();
    const previous = renderer.getRenderTarget();
    renderer.setRenderTarget(target);
    renderer.setClearColor(0x000000, 0);
    renderer.clear();
    renderer.render(stage, eye);
    renderer.setRenderTarget(previous);
    renderer.setClearColor(clear, alpha);
  }

  const size = () => renderer.getDrawingBufferSize(new THREE.Vector2());

  /** A camera that sees only drawing-buffer pixel (x, y) (top-left origin) of the view. */
  function pixelCamera(x, y) {
    const { x: width, y: height } = size();
    const eye = camera.clone();
    eye.setViewOffset(width, height, x, y, 1, 1);
    return eye;
  }

  // What the inputs pass draws at a pixel follows from the stand-in's geometry and transform, the
  // camera, the drawing buffer and the wireframe, none of which a variable's choice changes: the
  // inspector's rows read many variables at the same pixels, so the inputs read in one such state
  // are kept until it changes.
  let kept = { state: null, pixels: new Map() };
  function inputsState() {
    mesh.updateMatrixWorld();
    const { geometry } = mesh;
    const versions = Object.entries(geometry.attributes).map(([name, a]) => `${name}:${a.version}`);
    const { x: width, y: height } = size();
    return JSON.stringify([
      geometry.id,
      versions,
      geometry.index?.version ?? null,
      [geometry.drawRange.start, geometry.drawRange.count],
      mesh.matrixWorld.elements,
      camera.position.toArray(),
      camera.quaternion.toArray(),
      [camera.fov, camera.aspect, camera.near, camera.far, camera.zoom, camera.view],
      [width, height],
      inputs.wireframe,
    ]);
  }

  /** `material`'s output at one pixel, with the uniform `mode` set to each of `modes` in turn. */
  function readPixel(material, eye, set, modes) {
    return modes.map((mode) => {
      set(mode);
      draw(pixel, material, eye);
      renderer.readRenderTargetPixels(pixel, 0, 0, 1, 1, one);
      return [...one];
    });
  }

  return {
    /**
     * Compiles `material` now by drawing it once into the one-pixel target, so its errors are
     * known before the mesh wears it.
     */
    trial(material) {
      draw(pixel, material, camera);
    },
    /**
     * The shown scalar over the whole view (mode `shown`): covered and reached pixels, the
     * finite values' minimum and maximum, and how many pixels hold each class (NaN, ±Inf).
     */
    survey(material) {
      // In CSS pixels: a high-density screen would read back four times the floats for the same counts.
      const { x: width, y: height } = renderer.getSize(new THREE.Vector2());
      if (whole.width !== width || whole.height !== height) whole.setSize(width, height);
      if (all.length !== width * height * 4) all = new Float32Array(width * height * 4);
      material.uniforms.labInspectMode.value = MODES.shown;
      draw(whole, material, camera);
      material.uniforms.labInspectMode.value = MODES.colour;
      renderer.readRenderTargetPixels(whole, 0, 0, width, height, all);
      const counts = Object.fromEntries(CLASSES.map((c) => [c, 0]));
      let covered = 0;
      let reached = 0;
      let min = Infinity;
      let max = -Infinity;
      for (let i = 0; i < all.length; i += 4) {
        if (all[i + 3] === 0) continue;
        covered += 1;
        if (all[i + 3] !== 1) continue;
        reached += 1;
        const kind = CLASSES[all[i + 1]] ?? 'finite';
        counts[kind] += 1;
        if (kind === 'finite') {
          min = Math.min(min, all[i]);
          max = Math.max(max, all[i]);
        }
      }
      return { covered, reached, counts, min: covered && min <= max ? min : null, max: covered && min <= max ? max : null };
    },
    /**
     * At CSS pixel (x, y) of the canvas: { covered, reached, value (4 floats), columns (of a
     * matrix with `columns` columns: 4 floats each), inputs: { position, normal, uv, and on a
     * mesh with tangents tangent and bitangent (view space); object: the attributes in the
     * mesh's space; modelView: the matrix (column-major, float32) } } read from float targets;
     * `material` may be null (inputs only).
     */
    probe(material, x, y, columns = 0) {
      const ratio = renderer.getPixelRatio();
      const eye = pixelCamera(Math.floor(x * ratio), Math.floor(y * ratio));
      const part = (p) => {
        inputs.uniforms.labInputsPart.value = p;
      };
      inputs.wireframe = mesh.material.wireframe;
      const tangents = Boolean(mesh.geometry.attributes.tangent && mesh.geometry.attributes.bitangent);
      const parts = PARTS.map((name, k) => k).filter((k) => tangents || !/tangent/i.test(PARTS[k]));
      const state = inputsState();
      if (kept.state !== state) kept = { state, pixels: new Map() };
      const at = `${Math.floor(x * ratio)},${Math.floor(y * ratio)},${parts.length}`;
      if (!kept.pixels.has(at)) kept.pixels.set(at, readPixel(inputs, eye, part, parts));
      const read = kept.pixels.get(at);
      const values = Object.fromEntries(parts.map((k, i) => [PARTS[k], read[i].slice(0, PARTS[k] === 'uv' ? 2 : 3)]));
      const covered = read[0][3] === 1;
      const modelView = new THREE.Matrix4().multiplyMatrices(camera.matrixWorldInverse, mesh.matrixWorld);
      const found = {
        covered,
        reached: false,
        value: null,
        inputs: covered
          ? {
              position: values.position,
              normal: values.normal,
              uv: values.uv,
              ...(tangents ? { tangent: values.tangent, bitangent: values.bitangent } : {}),
              object: Object.fromEntries(
                Object.entries(values)
                  .filter(([name]) => name.startsWith('object'))
                  .map(([name, v]) => [name[6].toLowerCase() + name.slice(7), v]),
              ),
              modelView: Array.from(new Float32Array(modelView.elements)),
            }
          : null,
      };
      if (!material) return found;
      const { uniforms } = material;
      const mode = (m) => {
        uniforms.labInspectMode.value = m;
      };
      // A matrix: each column in turn, then the vector shown (the column chosen, or M·v).
      const chosen = uniforms.labInspectColumn.value;
      found.columns = [];
      for (let k = 0; k < columns; k++) {
        uniforms.labInspectColumn.value = k;
        const [xyz, w] = readPixel(material, eye, mode, [MODES.xyz, MODES.w]);
        found.columns.push([xyz[0], xyz[1], xyz[2], w[0]]);
      }
      uniforms.labInspectColumn.value = chosen;
      const [xyz, w] = readPixel(material, eye, mode, [MODES.xyz, MODES.w]);
      mode(MODES.colour);
      found.reached = xyz[3] === 1;
      found.value = [xyz[0], xyz[1], xyz[2], w[0]];
      return found;
    },
    dispose() {
      pixel.dispose();
      whole.dispose();
      inputs.dispose();
    },
  };
}
