// Small static file server for the Shader lab pages (npm start and the browser tests).
// node:http only, so the site runs without any server dependency.
import http from 'node:http';
import fs from 'node:fs';
import path from 'node:path';
import { WATCH_PATH, WATCH_HEADER, streamChanges } from './watch-events.js';

// Text types carry a charset so shaders and pages with non-ASCII comments decode the same everywhere.
export const MIME_TYPES = {
  '.html': 'text/html; charset=utf-8',
  '.htm': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.json': 'application/json; charset=utf-8',
  '.map': 'application/json; charset=utf-8',
  '.txt': 'text/plain; charset=utf-8',
  '.glsl': 'text/plain; charset=utf-8',
  '.vert': 'text/plain; charset=utf-8',
  '.frag': 'text/plain; charset=utf-8',
  '.obj': 'text/plain; charset=utf-8',
  '.mtl': 'text/plain; charset=utf-8',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.jpg': 'image/jpeg',
  '.jpeg': 'image/jpeg',
  '.gif': 'image/gif',
  '.webp': 'image/webp',
  '.ico': 'image/x-icon',
  '.hdr': 'application/octet-stream',
  '.bin': 'application/octet-stream',
  '.wasm': 'application/wasm',
};

export function mimeType(filePath) {
  return MIME_TYPES[path.extname(filePath).toLowerCase()] ?? 'application/octet-stream';
}

function send(res, status, text, extraHeaders = {}) {
  res.writeHead(status, {
    'Content-Type': 'text/plain; charset=utf-8',
    'Cache-Control': 'no-store',
    ...extraHeaders,
  });
  res.end(`${text}\n`);
}

// Maps a raw request target to a file path inside root, or returns { status, text } to refuse.
// The raw target is used on purpose: the WHATWG URL parser would silently collapse `/../`
// and `%2e%2e`, turning a traversal attempt into a served file instead of a refusal.
export function resolveRequestPath(root, rawUrl) {
  const rawPath = rawUrl.split(/[?#]/, 1)[0];
  let decoded;
  try {
    decoded = decodeURIComponent(rawPath);
  } catch {
    return { status: 400, text: `400 Bad Request: malformed percent-encoding in ${rawPath}` };
  }
  if (!decoded.startsWith('/') || decoded.includes('\0')) {
    return { status: 400, text: `400 Bad Request: ${rawPath}` };
  }
  // Backslashes count as separators too, so `..\` cannot sneak past the check.
  if (decoded.split(/[\\/]/).includes('..')) {
    return { status: 403, text: `403 Forbidden: ".." is not allowed in paths (${rawPath})` };
  }
  const filePath = path.resolve(root, `.${decoded}`);
  const rel = path.relative(root, filePath);
  if (rel === '..' || rel.startsWith(`..${path.sep}`) || path.isAbsolute(rel)) {
    return { status: 403, text: `403 Forbidden: ${rawPath} is outside the served folder` };
  }
  return { filePath, decoded, rawPath };
}

/**
 * The HTML text with `imports` (specifier -> URL) added to its import map, on the line that opens
 * the map's "imports", so every other line keeps its number (shader errors cite them). A page
 * without an import map is returned unchanged.
 */
export function withImports(html, imports) {
  const entries = Object.entries(imports).map(([from, to]) => ` ${JSON.stringify(from)}: ${JSON.stringify(to)},`);
  return html.replace(/("imports"\s*:\s*\{)/, (opening) => `${opening}${entries.join('')}`);
}

async function handle(root, imports, req, res) {
  if (req.method !== 'GET' && req.method !== 'HEAD') {
    send(res, 405, `405 Method Not Allowed: ${req.method}`, { Allow: 'GET, HEAD' });
    return;
  }
  const target = resolveRequestPath(root, req.url ?? '/');
  if (target.status) {
    send(res, target.status, target.text);
    return;
  }
  let { filePath } = target;
  if (target.decoded === WATCH_PATH) {
    const watched = resolveRequestPath(root, new URL(req.url, 'http://host').searchParams.get('path') ?? '');
    const ok = !watched.status && (await fs.promises.stat(watched.filePath).catch(() => null))?.isFile();
    if (!ok) send(res, 404, `404 Not Found: nothing to watch at ${watched.decoded ?? req.url}`);
    else streamChanges(req, res, watched.filePath);
    return;
  }
  let stat = await fs.promises.stat(filePath).catch(() => null);
  if (stat?.isDirectory()) {
    // Redirect `/dir` to `/dir/` so relative links in the folder's index page resolve inside it.
    if (!target.rawPath.endsWith('/')) {
      const query = req.url.slice(target.rawPath.length);
      res.writeHead(301, { Location: `${target.rawPath}/${query}`, 'Cache-Control': 'no-store' });
      res.end();
      return;
    }
    filePath = path.join(filePath, 'index.html');
    stat = await fs.promises.stat(filePath).catch(() => null);
  }
  if (!stat?.isFile()) {
    send(res, 404, `404 Not Found: ${target.decoded}`);
    return;
  }
  // A page gets the server's import-map entries (a room's own entry in place of the page's).
  const html =
    imports && /\.html?$/i.test(filePath) ? Buffer.from(withImports(await fs.promises.readFile(filePath, 'utf8'), imports)) : null;
  res.writeHead(200, {
    'Content-Type': mimeType(filePath),
    'Content-Length': html?.length ?? stat.size,
    // no-store: students edit shaders and reload; a cached file would hide their change.
    'Cache-Control': 'no-store',
    // A page may have its file's changes pushed rather than poll for them.
    ...(mimeType(filePath).startsWith('text/html') ? { [WATCH_HEADER]: WATCH_PATH } : {}),
  });
  if (req.method === 'HEAD' || html) {
    res.end(req.method === 'HEAD' ? undefined : html);
    return;
  }
  const stream = fs.createReadStream(filePath);
  stream.on('error', () => res.destroy());
  stream.pipe(res);
}

/**
 * Serves `root` over HTTP. Resolves once listening; port 0 picks a free port. `imports`
 * (specifier -> URL, or null): entries added to the import map of every page served (withImports).
 * @returns {Promise<{ url: string, port: number, close(): Promise<void> }>}
 */
export function startServer({ root, port = 0, host = '127.0.0.1', imports = null } = {}) {
  if (!root) {
    return Promise.reject(new Error('static server: startServer needs { root }, the folder to serve'));
  }
  const absRoot = path.resolve(root);
  if (!fs.existsSync(absRoot) || !fs.statSync(absRoot).isDirectory()) {
    return Promise.reject(new Error(`static server: root ${absRoot} is not a folder; pass the folder to serve`));
  }
  const server = http.createServer((req, res) => {
    handle(absRoot, imports, req, res).catch((err) => {
      if (!res.headersSent) send(res, 500, `500 Internal Server Error: ${err.message}`);
      else res.destroy();
    });
  });
  return new Promise((resolve, reject) => {
    server.once('error', reject);
    server.listen(port, host, () => {
      server.off('error', reject);
      const actualPort = server.address().port;
      const urlHost = host.includes(':') ? `[${host}]` : host;
      let closing;
      resolve({
        url: `http://${urlHost}:${actualPort}`,
        port: actualPort,
        server,
        close() {
          // Browsers keep connections alive; without closing them, server.close() would wait for them.
          closing ??= new Promise((done) => {
            server.close(() => done());
            server.closeAllConnections();
          });
          return closing;
        },
      });
    });
  });
}
