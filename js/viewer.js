// Renderer, camera, orbit controls and the render-on-demand loop shared by every lesson.
// A frame is drawn only when something asks for one (a control, a load, a resize): the
// three.js manual's "rendering on demand" pattern, so an idle page costs nothing.

import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

export const CLEAR_COLOR = 0x707080;
export const CAMERA = { fov: 70, near: 0.01, far: 50, position: [0, 0, 5] };

/**
 * Creates the viewer inside `container`. With `size` ([w, h]) the canvas is fixed at that many
 * CSS pixels with device pixel ratio 1 (reproducible screenshots); otherwise it fills the window.
 * `antialias: false` asks for a canvas without multisampling.
 */
export function createViewer(container, { size = null, antialias = true } = {}) {
  const renderer = new THREE.WebGLRenderer({ antialias });
  // The lessons' shaders write display values themselves (to_sRGB in the fragment shader), so
  // the renderer must not convert again; the clear colour is then given as the bytes to show.
  renderer.outputColorSpace = THREE.LinearSRGBColorSpace;
  renderer.setClearColor(new THREE.Color().setHex(CLEAR_COLOR, THREE.LinearSRGBColorSpace));
  container.appendChild(renderer.domElement);

  const scene = new THREE.Scene();
  const camera = new THREE.PerspectiveCamera(CAMERA.fov, 1, CAMERA.near, CAMERA.far);
  camera.position.fromArray(CAMERA.position);
  const controls = new OrbitControls(camera, renderer.domElement);
  const axes = new THREE.AxesHelper(1.5);
  scene.add(axes);

  let frames = 0;
  let pending = false;
  let waiters = [];
  const beforeRender = [];

  function draw() {
    pending = false;
    for (const hook of beforeRender) hook();
    renderer.render(scene, camera);
    frames += 1;
    const done = waiters;
    waiters = [];
    for (const resolve of done) resolve();
  }

  /** Asks for a frame; the returned Promise settles once that frame is drawn. */
  function requestRender() {
    const drawn = new Promise((resolve) => waiters.push(resolve));
    if (!pending) {
      pending = true;
      // A frame drawn meanwhile (snapshot) already answered this request.
      requestAnimationFrame(() => pending && draw());
    }
    return drawn;
  }

  function resize() {
    const [width, height] = size ?? [window.innerWidth, window.innerHeight];
    renderer.setPixelRatio(size ? 1 : window.devicePixelRatio);
    renderer.setSize(width, height);
    camera.aspect = width / height;
    camera.updateProjectionMatrix();
    requestRender();
  }

  resize();
  if (!size) window.addEventListener('resize', resize);
  controls.addEventListener('change', () => requestRender());

  return {
    renderer,
    scene,
    camera,
    controls,
    axes,
    requestRender,
    /** Draws now, synchronously (tests and snapshots). */
    renderNow: draw,
    /** Registers work to do before every frame (e.g. lights to view space). */
    onBeforeRender: (hook) => beforeRender.push(hook),
    get frames() {
      return frames;
    },
    /** PNG data URL of a frame drawn now: read in the same task, so no preserveDrawingBuffer. */
    snapshot() {
      draw();
      return renderer.domElement.toDataURL('image/png');
    },
    setCamera(position) {
      // Not through controls.update(): OrbitControls goes through spherical coordinates and
      // rounds the last digit, and a URL must reproduce a screenshot bit for bit. The controls
      // read the camera afresh at the next drag.
      camera.position.fromArray(position);
      controls.target.set(0, 0, 0);
      camera.lookAt(controls.target);
      requestRender();
    },
  };
}
