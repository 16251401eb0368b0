// The lesson's scene: the student's material on the mesh, the back-face pass, the lights put
// in view space each frame, the environment background, and which material the mesh wears
// (a debug view, the warning colour after a compile error, the inspector's capture, or the lesson's).

import * as THREE from 'three';
import { createLessonMaterial, createBackFaces, updateLights, LIGHTS } from './material.js';
import { createEnvironmentBackground } from './environment.js';
import { createDebugViews, availableViews } from './debug-views.js';
import { createLegend } from './page-tools.js';

// Drawn instead of the lesson while its shaders do not compile.
const WARNING_COLOR = 0xff5a1e;

/**
 * Builds the scene of one page in `viewer` (the page's viewer). `sources`: { vertex, fragment };
 * `rows`: the page's schema (the uniforms its keys feed); `state`: the page state (read each
 * frame); `tangents`: whether the page asks for tangent attributes. Whether there is an
 * environment background and a light debug view follows the uniforms the page's shaders
 * declare when it opens.
 */
export function createLessonScene({ viewer, sources, rows, state, tangents, t }) {
  const lesson = createLessonMaterial({ sources, rows });
  const { material } = lesson;
  const mesh = new THREE.Mesh(new THREE.BufferGeometry(), material);
  viewer.scene.add(mesh);
  const syncBackFaces = createBackFaces(mesh);
  viewer.onBeforeRender(() => syncBackFaces(viewer.camera));
  viewer.onBeforeRender(() => updateLights(material.uniforms, viewer.camera, state.fixLights, state.lights ?? LIGHTS));

  const environment = material.uniforms.environmentMap ? createEnvironmentBackground(viewer.camera) : null;
  if (environment) viewer.scene.add(environment.object);
  const debugViews = createDebugViews({ lightPositions: lesson.declared.lightPositions ?? { value: [] } });
  const showLegend = createLegend(document.body, t);
  const warning = new THREE.MeshBasicMaterial({
    color: new THREE.Color().setHex(WARNING_COLOR, THREE.LinearSRGBColorSpace), // these bytes on screen
    side: THREE.DoubleSide,
  });
  let failed = false;
  let override = () => null;

  const scene = {
    material,
    mesh,
    environment,
    meshInfo: null,
    debugViews: availableViews({ tangents, lights: Boolean(material.uniforms.lightPositions) }),
    /** The uniforms of new sources, before they compile: the keys to apply (the material's declare). */
    declare: lesson.declare,
    /** name -> uniform, every one the shaders have declared: what the rows set. */
    declared: lesson.declared,
    /** One entry per light of `lights` (the course's two when null) in the array uniforms of `key`. */
    resize: (key, lights) => lesson.resize(key, (lights ?? LIGHTS).length),
    /**
     * The material on the mesh, chosen again after anything that affects the choice; always
     * called through this object, so an entry that draws the lesson another way can wrap it.
     */
    updateMaterial() {
      mesh.material = debugViews(state.debugView) ?? (failed ? warning : (override() ?? material));
      mesh.material.wireframe = state.wireframe;
      material.wireframe = state.wireframe;
      showLegend(state.debugView);
    },
    /** While `on`, the mesh wears the warning colour (the shaders do not compile). */
    setFailed(on) {
      failed = on;
      scene.updateMaterial();
    },
    get failed() {
      return failed;
    },
    /** A stand-in for the lesson material (the inspector's capture): () => material | null. */
    setOverride(fn) {
      override = fn;
      scene.updateMaterial();
    },
  };
  return scene;
}
