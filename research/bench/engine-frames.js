// Frame time of each lesson page's default scene in Firefox ESR (llvmpipe, headful on Xvfb) and
// in Chromium (SwiftShader), 256x256 as the engines test compares them. Each frame is drawn
// straight through three.js and finished by reading one pixel back, so the time is the GPU's
// work: lab.render() would wait for the next animation frame and measure the display's 60 Hz.
// The figure is the median of `frames` draws in one page, a row of the bench's table.
import { startLab } from '../../infra/browser.js';
import { openPage } from '../../infra/open-page.js';
import { engines } from '../../infra/engines.js';

const PAGES = ['simpleTexture', 'phong', 'envMapping', 'normalMapping'];
const SIZE = '256x256';

// In the page: the median of `frames` draws, each finished by a 1-pixel gl.readPixels.
function medianFrameMs(frames) {
  const { renderer, scene, camera } = window.lab;
  const gl = renderer.getContext();
  const pixel = new Uint8Array(4);
  const times = [];
  for (let i = 0; i < frames; i++) {
    const t0 = performance.now();
    renderer.render(scene, camera);
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
    times.push(performance.now() - t0);
  }
  return times.sort((a, b) => a - b)[Math.floor(frames / 2)];
}

async function frameMs(lab, page, frames) {
  const opened = await openPage(lab, `${page}.html`, { size: SIZE });
  try {
    return await opened.page.evaluate(medianFrameMs, frames);
  } finally {
    await opened.close();
  }
}

/**
 * { versions: { engine: version }, rows: [{ page, ms: { engine: median ms } }] } for the engines
 * here (infra/engines.js), or null when Firefox is not among them: the table compares engines.
 */
export async function measureEngineFrames({ frames = 15 } = {}) {
  const here = engines();
  if (!here.includes('firefox')) return null;
  const versions = {};
  const rows = PAGES.map((page) => ({ page, ms: {} }));
  for (const engine of here) {
    const lab = await startLab({ engine });
    try {
      versions[engine] = lab.version;
      for (const row of rows) row.ms[engine] = await frameMs(lab, row.page, frames);
    } finally {
      await lab.close();
    }
  }
  return { size: SIZE, frames, versions, rows };
}
