// The inspector's draws beside the lesson's: its copy of the student's shader (one
// ShaderMaterial, worn by the mesh while a variable is shown), drawn also into float render
// targets (WebGL 2 with EXT_color_buffer_float, which three.js enables) and read back: the whole
// view for the range and the NaN and infinity counts, one pixel for the probe. The targets get a
// stand-in mesh of their own, sharing the lesson mesh's geometry and transform, so nothing else of
// the scene (axes, back faces, environment) is drawn into them.

import * as THREE from 'three';
import { MODES, CLASSES } from './glsl.js';
import { createInputs } from './inputs.js';

/** The passes of one page: viewer (the page's), mesh (the lesson's). */
export function createPasses({ viewer, mesh }) {
  const { renderer, camera } = viewer;
  const stage = new THREE.Scene();
  const proxy = new THREE.Mesh(mesh.geometry);
  proxy.matrixAutoUpdate = false;
  stage.add(proxy);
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

  /** `material`'s output at one pixel, with the uniform `mode` set to each of `modes` in turn. */
  function readPixel(material, eye, set, modes) {
    return modes.map((mode) => {
      set(mode);
      draw(pixel, material, eye);
      renderer.readRenderTargetPixels(pixel, 0, 0, 1, 1, one);
      return [...one];
    });
  }

  const inputs = createInputs({ viewer, mesh, size, readPixel });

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
      const px = Math.floor(x * ratio);
      const py = Math.floor(y * ratio);
      const eye = pixelCamera(px, py);
      const seen = inputs.read(eye, px, py);
      const found = { covered: seen.covered, reached: false, value: null, inputs: seen.inputs };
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
