// The error view for each variant that has one, as PNG files for the
// README: what a student sees with errorView=1 (heatmap of |variant - lesson| in LSB).

import fs from 'node:fs';
import path from 'node:path';
import { openPage, screenshot } from '../../infra/open-page.js';

export const SHOTS = [
  ['phong', { errorView: 1 }, 'lesson'],
  ['phong', { errorView: 1, shading: 'gouraud' }, 'gouraud'],
  ['phong', { errorView: 1, precision: 'mediump' }, 'mediump'],
  ['phong', { errorView: 1, srgb: 'gamma22' }, 'gamma22'],
  ['phong', { errorView: 1, sphereSegments: 16 }, 'sphere-16'],
  ['normalMapping', { errorView: 1, mipmaps: 0 }, 'no-mipmaps'],
  ['normalMapping', { errorView: 1, precision: 'mediump' }, 'mediump'],
  ['normalMapping', { errorView: 1, srgb: 'gamma22' }, 'gamma22'],
];

/** Writes <dir>/<page>-<name>.png (512², panel hidden, legend shown); returns the file names. */
export async function errorViewScreenshots(lab, dir) {
  fs.mkdirSync(dir, { recursive: true });
  const files = [];
  for (const [page, params, name] of SHOTS) {
    const opened = await openPage(lab, `${page}.html`, { size: '512x512', lang: 'en', ...params });
    try {
      const file = path.join(dir, `${page}-${name}.png`);
      fs.writeFileSync(file, await screenshot(opened.page));
      files.push(path.basename(file));
      if (name === 'gouraud') {
        // Once with the page around it, so the legend shows too.
        const full = path.join(dir, `${page}-${name}-page.png`);
        await opened.page.screenshot({ path: full, clip: { x: 0, y: 0, width: 1024, height: 768 } });
        files.push(path.basename(full));
      }
    } finally {
      await opened.close();
    }
  }
  return files;
}
