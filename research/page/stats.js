// Live frame time (stats=1; the bench README): a small readout of how long the page's frames
// take with the current variant. Frames are still drawn only on demand; the readout times the
// ones that are drawn (orbiting gives a stream of them) and, when clicked, a burst of 30.
//
// A frame is timed from the page's per-frame hooks to the end of a 1-pixel gl.readPixels after
// the render: WebGL only queues commands, and a read is what waits for them to finish (in
// Chromium gl.finish() does not wait for the GPU process). The bench (research/bench/) times frames
// the same way.

const KEEP = 30; // frames in the running median
const BURST = 30;

/**
 * page: { viewer, t } (the research plugin's); label(): the variant now shown ('lesson', 'gouraud', ...).
 * Returns frameStarts(), to call from the page's before-render hook, and setEnabled(on).
 */
export function createStats(page, { label }) {
  const { viewer, t } = page;
  const { renderer, scene } = viewer;
  const gl = renderer.getContext();
  const pixel = new Uint8Array(4);
  const times = [];
  const original = renderer.render;
  let enabled = false;
  let started = null;

  const box = document.createElement('div');
  box.className = 'lab-stats';
  box.style.cssText =
    'position:fixed;left:50%;top:8px;transform:translateX(-50%);padding:4px 10px;border-radius:4px;' +
    'background:rgba(20,20,30,.85);color:#cfe;font:12px/1.4 ui-monospace,monospace;z-index:6;cursor:pointer';
  box.title = t('tip_statsReadout');
  box.hidden = true;
  document.body.appendChild(box);

  function show() {
    const sorted = [...times].sort((a, b) => a - b);
    const median = sorted.length ? sorted[Math.floor(sorted.length / 2)] : NaN;
    const { width, height } = gl.canvas;
    box.textContent = t('statsReadout', {
      ms: times.length ? times[times.length - 1].toFixed(1) : '–',
      median: Number.isFinite(median) ? median.toFixed(1) : '–',
      n: times.length,
      variant: label(),
      width,
      height,
    });
  }

  // The canvas render of the page's scene ends the frame: read one pixel, stop the clock.
  function timedRender(target, camera) {
    original.call(renderer, target, camera);
    if (started === null || target !== scene || renderer.getRenderTarget() !== null) return;
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
    times.push(performance.now() - started);
    if (times.length > KEEP) times.shift();
    started = null;
    show();
  }

  box.addEventListener('click', () => {
    times.length = 0;
    for (let i = 0; i < BURST; i++) viewer.renderNow();
  });

  return {
    frameStarts() {
      if (enabled) started = performance.now();
    },
    setEnabled(on) {
      enabled = on;
      box.hidden = !on;
      // Only while shown does a frame pay for the read.
      renderer.render = on ? timedRender : original;
      times.length = 0;
      show();
      viewer.requestRender();
    },
  };
}
