// The layer's inputs at one pixel of the view, for lab.probe: a pass of its own that draws the
// interpolated position, normal, uv and tangent frame into a float pixel, one part at a time, so a
// test compares the student's value at that pixel with a reference computed from these inputs.
// The inspector's passes draw it with their stand-in mesh and read it back.

import * as THREE from 'three';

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

/**
 * The inputs pass of one page: viewer (the page's), mesh (the lesson's), size() (the drawing
 * buffer's), readPixel(material, eye, set, modes) (the passes' read of one pixel).
 */
export function createInputs({ viewer, mesh, size, readPixel }) {
  const { camera } = viewer;
  const inputs = new THREE.ShaderMaterial({
    vertexShader: INPUTS_VERTEX,
    fragmentShader: INPUTS_FRAGMENT,
    uniforms: { labInputsPart: { value: 0 } },
  });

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

  return {
    /**
     * The inputs seen by `eye` at drawing-buffer pixel (px, py): { covered, inputs: { position,
     * normal, uv, and on a mesh with tangents tangent and bitangent (view space); object: the
     * attributes in the mesh's space; modelView: the matrix (column-major, float32) } or null }.
     */
    read(eye, px, py) {
      const part = (p) => {
        inputs.uniforms.labInputsPart.value = p;
      };
      inputs.wireframe = mesh.material.wireframe;
      const tangents = Boolean(mesh.geometry.attributes.tangent && mesh.geometry.attributes.bitangent);
      const parts = PARTS.map((name, k) => k).filter((k) => tangents || !/tangent/i.test(PARTS[k]));
      const state = inputsState();
      if (kept.state !== state) kept = { state, pixels: new Map() };
      const at = `${px},${py},${parts.length}`;
      if (!kept.pixels.has(at)) kept.pixels.set(at, readPixel(inputs, eye, part, parts));
      const read = kept.pixels.get(at);
      const values = Object.fromEntries(parts.map((k, i) => [PARTS[k], read[i].slice(0, PARTS[k] === 'uv' ? 2 : 3)]));
      const covered = read[0][3] === 1;
      const modelView = new THREE.Matrix4().multiplyMatrices(camera.matrixWorldInverse, mesh.matrixWorld);
      return {
        covered,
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
    },
    dispose() {
      inputs.dispose();
    },
  };
}
