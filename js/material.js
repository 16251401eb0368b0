// The lesson's ShaderMaterial: the GLSL from the page's script tags, and only the uniforms the
// page asks for. ShaderMaterial (not RawShaderMaterial) so three.js declares its built-ins
// (position, normal, uv, modelViewMatrix, projectionMatrix, normalMatrix, viewMatrix,
// cameraPosition) and maps the handout's GLSL ES 1.0 words (attribute, varying, texture2D,
// textureCube, gl_FragColor) onto WebGL2 (three.js WebGLProgram's compatibility prefix).

import * as THREE from 'three';
import { isClosed } from './closed-mesh.js';

// The original course's two point lights, in world space (handout, section 3).
export const LIGHTS = [
  { position: [50, 50, 100], color: [0.8, 0.8, 0.8] },
  { position: [-50, -50, -50], color: [0.5, 0.5, 0.6] },
];

/** Text of a shader script tag, or an error naming the missing id. */
export function shaderSource(id, root = document) {
  const tag = root.getElementById(id);
  if (!tag) throw new Error(`shaders: no <script id="${id}"> in the page: the lesson needs one`);
  return tag.textContent;
}

/**
 * Uniforms by name. Each page lists the ones its shaders use; the layer creates no others
 * (a scene models only what it needs).
 */
function makeUniform(name) {
  switch (name) {
    case 'lightPositions':
      return { value: LIGHTS.map(() => new THREE.Vector3()) };
    case 'lightColors':
      return { value: LIGHTS.map((l) => new THREE.Vector3(...l.color)) };
    case 'diffuseTexture':
    case 'normalMap':
    case 'environmentMap':
      return { value: null };
    case 'exposure':
    case 'roughness':
    case 'bumpiness':
      return { value: 1 };
    default:
      throw new Error(`material: unknown uniform '${name}' (known: lightPositions, lightColors, diffuseTexture, normalMap, environmentMap, exposure, roughness, bumpiness)`);
  }
}

export function createMaterial({ vertexShader, fragmentShader, uniforms: names }) {
  const uniforms = Object.fromEntries(names.map((name) => [name, makeUniform(name)]));
  const defines = names.includes('lightPositions') ? { NUM_LIGHTS: LIGHTS.length } : {};
  return new THREE.ShaderMaterial({
    vertexShader,
    fragmentShader,
    uniforms,
    defines,
    // Front faces only: the back faces of a closed mesh are hidden, and running the lesson's
    // shader on them cost about 40% of the frame (research/bench/RESULTS.md). They are drawn
    // by the cheap flat pass below instead.
    side: THREE.FrontSide,
  });
}

// #aaa000: a back face seen (from inside, or an inside-out mesh) is obvious.
export const BACK_FACE_COLOR = 0xaaa000;

/**
 * The back-face pass: a child of the mesh that draws its back faces flat, after it. Returns
 * sync(camera), to call before each frame (the mesh's geometry and wireframe change at run
 * time). A closed mesh seen from outside its bounding sphere shows no back face: the pass is
 * then skipped (in wireframe every edge shows, so it is kept).
 */
export function createBackFaces(mesh) {
  const back = new THREE.Mesh(
    mesh.geometry,
    new THREE.MeshBasicMaterial({
      color: new THREE.Color().setHex(BACK_FACE_COLOR, THREE.LinearSRGBColorSpace), // bytes as shown
      side: THREE.BackSide,
      // Pushed back in depth: where a back face meets the front surface at a silhouette the two
      // have nearly equal depths, and without the offset which one wins depends on the
      // rasteriser (the teapot's rim came out yellow in one browser and not another).
      polygonOffset: true,
      polygonOffsetFactor: 1,
      polygonOffsetUnits: 1,
    }),
  );
  back.renderOrder = 1; // after the front faces, so depth testing rejects most of its fragments
  mesh.add(back);
  const closed = new WeakMap();
  return (camera) => {
    const { geometry } = mesh;
    if (!closed.has(geometry)) closed.set(geometry, isClosed(geometry));
    geometry.boundingSphere ?? geometry.computeBoundingSphere();
    const { center, radius } = geometry.boundingSphere;
    // The near plane sits in front of the camera: keep a margin of it around the sphere.
    const outside = camera.position.distanceTo(center) > radius + camera.near;
    back.geometry = geometry;
    back.material.wireframe = mesh.material.wireframe;
    back.visible = mesh.material.wireframe || !(closed.get(geometry) && outside);
  };
}

/**
 * Makes room for `count` lights: NUM_LIGHTS is a #define, so a different count recompiles.
 * (lab.set({ lights }) changes it: the accuracy sweeps put lights on and inside the surface.)
 */
export function setLightCount(material, count) {
  const { lightPositions, lightColors } = material.uniforms;
  if (!lightPositions || lightPositions.value.length === count) return;
  lightPositions.value = Array.from({ length: count }, () => new THREE.Vector3());
  lightColors.value = Array.from({ length: count }, () => new THREE.Vector3());
  material.defines.NUM_LIGHTS = count;
  material.needsUpdate = true;
}

/**
 * Puts the lights in view space for this frame: the world positions through the camera's view
 * matrix, or, with "Fix lights to camera", the world positions taken as view-space ones.
 */
export function updateLights(uniforms, camera, fixLights, lights = LIGHTS) {
  if (!uniforms.lightPositions) return;
  camera.updateMatrixWorld();
  lights.forEach((light, i) => {
    const p = uniforms.lightPositions.value[i].fromArray(light.position);
    if (!fixLights) p.applyMatrix4(camera.matrixWorldInverse);
    uniforms.lightColors?.value[i].fromArray(light.color);
  });
}
