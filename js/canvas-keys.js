// The canvas by keyboard: it takes the focus (Tab), says what it is and which keys it takes
// (WAI-ARIA: role application, for a widget that handles its own keys), and orbits the camera
// as a drag does: arrows turn it around the target, + and − move it closer and farther.
// Shift+arrows are left to the inspector's keyboard probe.

export const ORBIT_STEP = Math.PI / 36; // 5 degrees a press
export const ZOOM_STEP = 1.1;
const POLE = 1e-3; // the camera never reaches a pole, where "up" is lost (as OrbitControls)

const MOVES = {
  ArrowLeft: { theta: -ORBIT_STEP },
  ArrowRight: { theta: ORBIT_STEP },
  ArrowUp: { phi: -ORBIT_STEP },
  ArrowDown: { phi: ORBIT_STEP },
  '+': { zoom: 1 / ZOOM_STEP },
  '=': { zoom: 1 / ZOOM_STEP },
  '-': { zoom: ZOOM_STEP },
  '−': { zoom: ZOOM_STEP },
};

/**
 * Where the camera goes for one key: `offset` is camera − target as [x, y, z] (y up); returns the
 * new offset, or null for a key that does not move it. Limits: `minDistance`, `maxDistance`.
 */
export function orbitKey(key, offset, { minDistance = 0, maxDistance = Infinity } = {}) {
  const move = MOVES[key];
  if (!move) return null;
  const [x, y, z] = offset;
  const radius = Math.hypot(x, y, z);
  const theta = Math.atan2(x, z) - (move.theta ?? 0);
  const phi = Math.min(Math.PI - POLE, Math.max(POLE, Math.acos(Math.min(1, Math.max(-1, y / radius))) + (move.phi ?? 0)));
  const r = Math.min(maxDistance, Math.max(minDistance, radius * (move.zoom ?? 1)));
  return [r * Math.sin(phi) * Math.sin(theta), r * Math.cos(phi), r * Math.sin(phi) * Math.cos(theta)];
}

/** Makes the viewer's canvas focusable, labelled `label`, and orbit under the keys above. */
export function installCanvasKeys(viewer, { label }) {
  const { camera, controls } = viewer;
  const canvas = viewer.renderer.domElement;
  canvas.tabIndex = 0;
  canvas.setAttribute('role', 'application');
  canvas.setAttribute('aria-label', label);
  canvas.addEventListener('keydown', (event) => {
    if (event.altKey || event.ctrlKey || event.metaKey || event.shiftKey) return;
    const offset = orbitKey(event.key, camera.position.clone().sub(controls.target).toArray(), controls);
    if (!offset) return;
    event.preventDefault();
    camera.position.fromArray(offset).add(controls.target);
    camera.lookAt(controls.target);
    controls.dispatchEvent({ type: 'change' }); // as a drag: a frame, and the camera into the URL
  });
}
