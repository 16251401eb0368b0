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
    /**
     * PNG data URL of a frame drawn now: read in the same task, so no preserveDrawingBuffer.
     * `opaque`: the colour the shaders wrote with every alpha read as 1 (opaqueSnapshot).
     */
    snapshot({ opaque = false } = {}) {
      draw();
      return opaque ? opaqueSnapshot(renderer) : renderer.domElement.toDataURL('image/png');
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

// The drawing buffer as the shaders wrote it, every alpha set to 1. The canvas is composited with
// premultiplied alpha (the WebGL spec's default), so a fragment written with alpha 0 shows nothing
// and reads back as (0, 0, 0, 0) through toDataURL, whatever colour it holds; readPixels returns the
// colour itself (the buffer is read before the task ends, as snapshot() reads it). Where the page
// writes alpha 1 this is the ordinary snapshot, pixel for pixel: the opaque scene is drawn without
// blending, so a shader's alpha reaches no other channel.
function opaqueSnapshot(renderer) {
  const gl = renderer.getContext();
  const [width, height] = [gl.drawingBufferWidth, gl.drawingBufferHeight];
  const pixels = new Uint8ClampedArray(width * height * 4);
  gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
  const image = new ImageData(width, height);
  // readPixels starts at the bottom row; an image at the top.
  for (let y = 0; y < height; y++) image.data.set(pixels.subarray((height - 1 - y) * width * 4, (height - y) * width * 4), y * width * 4);
  for (let i = 3; i < image.data.length; i += 4) image.data[i] = 255;
  const canvas = document.createElement('canvas');
  [canvas.width, canvas.height] = [width, height];
  canvas.getContext('2d').putImageData(image, 0, 0);
  return canvas.toDataURL('image/png');
}
