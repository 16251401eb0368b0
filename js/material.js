// The lesson's ShaderMaterial: the GLSL from the page's script tags, and the uniforms its
// program declares among those the state keys feed (a settings row's `uniform`), no others: a scene
// models only what its shaders use (no lights on envMapping, NUM_LIGHTS only where the lights
// are declared). three.js ignores a uniform the program does not declare, but a texture bound
// to it would still be loaded. ShaderMaterial (not RawShaderMaterial) so three.js declares its
// built-ins (position, normal, uv, modelViewMatrix, projectionMatrix, normalMatrix, viewMatrix,
// cameraPosition) and maps the handout's GLSL ES 1.0 words (attribute, varying, texture2D,
// textureCube, gl_FragColor) onto WebGL2 (three.js WebGLProgram's compatibility prefix).

import * as THREE from 'three';
import { isClosed } from './closed-mesh.js';
import { uniformsOf, toUniform, bindTexture, resizeArrays } from './apply.js';
import { declarations, stripComments } from './shader-lint.js';

// The original course's two point lights, in world space (handout, section 3).
export const LIGHTS = [
  { position: [50, 50, 100], color: [0.8, 0.8, 0.8] },
  { position: [-50, -50, -50], color: [0.5, 0.5, 0.6] },
];

/** The names the sources ({ vertex, fragment }) declare as uniforms, comments ignored. */
export function declaredUniforms({ vertex, fragment }) {
  const declared = [vertex, fragment].flatMap((source) => declarations(stripComments(source)));
  return new Set(declared.filter((d) => d.qualifier === 'uniform').map((d) => d.name));
}

// A uniform's value until its key is applied, by the kind of its row: a texture is bound when it
// has loaded, the lights are one vector each. Any other row starts at its default, as the shader
// receives it.
const FIRST_VALUE = new Map([
  [bindTexture, () => null],
  [resizeArrays, () => LIGHTS.map(() => new THREE.Vector3())],
]);
const firstValue = (row) => (FIRST_VALUE.has(row.apply) ? FIRST_VALUE.get(row.apply)() : toUniform(row, row.default));

/**
 * The lesson material over `rows` (the page's schema, read again at each declare(), so rows
 * added later count from the next change of the sources). Returns { material,
 * declare(sources), declared, resize(key, count) }; material.uniforms is changed in place
 * (lab.uniforms is it).
 */
export function createLessonMaterial({ sources, rows }) {
  const uniforms = {};
  // Every uniform a source has declared, kept when a later source drops it: its row keeps the
  // value current, so declaring it again brings back the texture or file it had.
  const made = {};
  const material = new THREE.ShaderMaterial({
    vertexShader: sources.vertex,
    fragmentShader: sources.fragment,
    uniforms,
    defines: {},
    // Front faces only: the back faces of a closed mesh are hidden, and running the lesson's
    // shader on them is a large share of the frame (bench RESULTS, "Back faces"). They are
    // drawn by the cheap flat pass below instead.
    side: THREE.FrontSide,
  });

  // A row's #define holds the length of its declared array uniforms, and exists only with them.
  function updateDefines() {
    for (const row of Object.values(rows)) {
      if (!row.define) continue;
      const used = uniformsOf(row).find((name) => name in uniforms);
      if (used) material.defines[row.define] = uniforms[used].value.length;
      else delete material.defines[row.define];
    }
  }

  /**
   * Takes the uniforms `next` ({ vertex, fragment }) declares, before it is compiled. Returns
   * the keys whose uniforms no source had declared before: they are to be applied, so their
   * uniforms get the state's values (a texture is loaded only then).
   */
  function declare(next) {
    const feeds = {}; // uniform name -> key of the row that feeds it
    for (const [key, row] of Object.entries(rows)) for (const name of uniformsOf(row)) feeds[name] = key;
    const wanted = [...declaredUniforms(next)].filter((name) => name in feeds);
    for (const name of Object.keys(uniforms)) if (!wanted.includes(name)) delete uniforms[name];
    const fresh = new Set();
    for (const name of wanted) {
      if (!made[name]) {
        made[name] = { value: firstValue(rows[feeds[name]]) };
        fresh.add(feeds[name]);
      }
      uniforms[name] = made[name];
    }
    updateDefines();
    return [...fresh];
  }
  declare(sources);

  return {
    material,
    declare,
    /** name -> uniform, every one a source has declared: what the rows' apply functions set. */
    declared: made,
    /**
     * Gives the array uniforms of row `key` (the lights) `count` entries. Their #define then
     * changes, which recompiles: lab.set({ lights }) does, the accuracy sweeps put lights on and
     * inside the surface.
     */
    resize(key, count) {
      const arrays = uniformsOf(rows[key]).filter((name) => made[name] && made[name].value.length !== count);
      if (arrays.length === 0) return;
      for (const name of arrays) made[name].value = Array.from({ length: count }, () => new THREE.Vector3());
      updateDefines();
      material.needsUpdate = true;
    },
  };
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
 * Puts the lights in view space for this frame: the world positions through the camera's view
 * matrix, or, with "Fix lights to camera", the world positions taken as view-space ones.
 */
export function updateLights(uniforms, camera, fixLights, lights = LIGHTS) {
  const { lightPositions, lightColors } = uniforms;
  if (lightPositions) camera.updateMatrixWorld();
  lights.forEach((light, i) => {
    const p = lightPositions?.value[i].fromArray(light.position);
    if (p && !fixLights) p.applyMatrix4(camera.matrixWorldInverse);
    lightColors?.value[i].fromArray(light.color);
  });
}
