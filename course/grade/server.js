// The grader's web server: each hand-in's composed pages under /<id>/, next to the lab's own
// lesson/, js/, data/ and node_modules/ from the repository, so a page at /<id>/phong.html loads
// the layer under /<id>/js/ exactly as the kit's page loads it from js/. Nothing a student wrote is
// served except the composed pages (the kit page with the student's shader text).
import http from 'node:http';
import fs from 'node:fs';
import path from 'node:path';
import { resolveRequestPath, mimeType } from '../../infra/static-server.js';

// What a lesson page may load from the repository, besides its own page.
const SHARED = ['lesson/', 'js/', 'data/', 'node_modules/three/', 'node_modules/lil-gui/'];
const SHARED_ID = 'shared';

/**
 * startGradeServer({ root }) -> { url, mount(id, pages), close() }.
 * mount(id, { 'phong.html': absolutePath }) serves those files as /<id>/phong.html.
 */
export function startGradeServer({ root }) {
  const mounts = new Map();
  const server = http.createServer(async (req, res) => {
    const fail = (status, text) => {
      res.writeHead(status, { 'Content-Type': 'text/plain; charset=utf-8' });
      res.end(`${text}\n`);
    };
    const target = resolveRequestPath(root, req.url ?? '/');
    if (target.status) return fail(target.status, target.text);
    const [, id, ...rest] = target.decoded.split('/');
    const file = rest.join('/');
    let filePath = mounts.get(id)?.[file];
    if (!filePath) {
      if (!SHARED.some((prefix) => file.startsWith(prefix)) || !(id === SHARED_ID || mounts.has(id)))
        return fail(404, `404 Not Found: ${target.decoded}`);
      // The lab's own files are the same for every hand-in: send each page's /<id>/js/... to
      // one URL, /shared/js/..., that the browser caches, instead of loading three.js again
      // for every render. A composed page itself is never cached (its path is reused).
      if (id !== SHARED_ID) {
        res.writeHead(301, { Location: `/${SHARED_ID}/${rest.map(encodeURIComponent).join('/')}`, 'Cache-Control': 'max-age=3600' });
        return res.end();
      }
      filePath = path.join(root, file);
    }
    const cache = id === SHARED_ID ? 'max-age=3600' : 'no-store';
    const stat = await fs.promises.stat(filePath).catch(() => null);
    if (!stat?.isFile()) return fail(404, `404 Not Found: ${target.decoded}`);
    res.writeHead(200, { 'Content-Type': mimeType(filePath), 'Content-Length': stat.size, 'Cache-Control': cache });
    fs.createReadStream(filePath)
      .on('error', () => res.destroy())
      .pipe(res);
  });
  return new Promise((resolve, reject) => {
    server.once('error', reject);
    server.listen(0, '127.0.0.1', () => {
      const { port } = server.address();
      resolve({
        url: `http://127.0.0.1:${port}`,
        mount(id, pages) {
          if (!/^[\w-]+$/.test(id) || id === SHARED_ID)
            throw new Error(`server: mount id ${JSON.stringify(id)} must be letters, digits, _ or -`);
          mounts.set(id, pages);
        },
        unmount(id) {
          mounts.delete(id);
        },
        close: () =>
          new Promise((done) => {
            server.close(() => done());
            server.closeAllConnections();
          }),
      });
    });
  });
}
