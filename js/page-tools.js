// The small things around the canvas: a screenshot download, framing the mesh, keyboard
// shortcuts, the one-line legend of a debug view, and the file picker and drops wired to the page.
import { createFilePicker, acceptDrops } from './files.js';

/** File name for a screenshot: page name and local time, e.g. phong-2026-12-14-20-31-05.png. */
export function screenshotName(page, date = new Date()) {
  const pad = (n) => String(n).padStart(2, '0');
  const stamp = [date.getFullYear(), date.getMonth() + 1, date.getDate(), date.getHours(), date.getMinutes(), date.getSeconds()]
    .map(pad)
    .join('-');
  return `${page}-${stamp}.png`;
}

/** Downloads the canvas as drawn now (viewer.snapshot draws and reads in one task). */
export function downloadScreenshot(viewer, page) {
  const link = document.createElement('a');
  link.href = viewer.snapshot();
  link.download = screenshotName(page);
  document.body.appendChild(link);
  link.click();
  link.remove();
}

/**
 * Camera position that frames a bounding sphere (centre at the origin, as the loader leaves
 * every mesh) from the current direction: the sphere fills the vertical field of view with a
 * 20% margin.
 */
export function framingPosition(camera, radius) {
  const halfFov = (camera.fov * Math.PI) / 360;
  const distance = (1.2 * radius) / Math.sin(Math.min(halfFov, halfFov * camera.aspect));
  const direction = camera.position.clone().normalize();
  if (direction.lengthSq() === 0) direction.set(0, 0, 1);
  return direction.multiplyScalar(distance).toArray();
}

/** R reloads the shaders, F frames the mesh; ignored while typing in a field. */
export function bindKeys(actions) {
  window.addEventListener('keydown', (event) => {
    if (event.ctrlKey || event.metaKey || event.altKey) return;
    if (event.target.closest?.('input, textarea, select')) return;
    const key = event.key.toLowerCase();
    if (key === 'r') actions.reloadShaders();
    else if (key === 'f') actions.frameMesh();
  });
}

/** A line over the canvas saying what a debug view shows; hidden for the lesson's shader. */
export function createLegend(container, t) {
  const legend = document.createElement('div');
  legend.className = 'lab-legend';
  legend.hidden = true;
  container.appendChild(legend);
  return (view) => {
    legend.hidden = view === 'none';
    legend.textContent = view === 'none' ? '' : t(`legend_${view}`);
  };
}

/**
 * The page's tools: the actions of the Tools folder and their keys (R, F), the file picker and
 * drag and drop. `reload()` reloads the shaders; `setCamera(position)` moves the camera
 * through the state; `loadFile(slot, file)` loads a student's file into the page state.
 */
export function createPageTools({ viewer, scene, pageName, messages, t, reload, setCamera, loadFile }) {
  const onFile = (slot, file) => (slot ? loadFile(slot, file) : messages.show(t('badDrop', { file: file.name }), { kind: 'error' }));
  const actions = {
    reloadShaders: reload,
    screenshot: () => downloadScreenshot(viewer, pageName),
    // The hand-in page checks the pages and builds the zip.
    handin: () => window.open('handin/index.html', '_blank'),
    frameMesh: () => setCamera(framingPosition(viewer.camera, scene.mesh.geometry.boundingSphere?.radius ?? 1)),
  };
  bindKeys(actions);
  return {
    actions,
    /** A file into a slot, as a drop does (no slot: the page says it cannot take the file). */
    loadFile: onFile,
    pickFile: createFilePicker(onFile),
    /** Drops onto the page go to the slots among `controls` (mesh, texture, normalMap). */
    acceptDrops: (controls) =>
      acceptDrops(
        document.body,
        controls.filter((k) => ['mesh', 'texture', 'normalMap'].includes(k)),
        onFile,
      ),
  };
}
