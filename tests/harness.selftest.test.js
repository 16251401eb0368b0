// Self-test of the test harness itself (PNG helpers, the static server, the browser helpers),
// using only temporary folders and tiny pages so it does not depend on the lesson pages. The
// reference comparison has its own test file.
import { describe, test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import http from 'node:http';
import { expectMatchesReference, decodePng, encodePng } from './harness/compare.js';
import { startServer } from '../infra/static-server.js';
import { findChromium } from '../infra/chromium.js';
import { startLab } from '../infra/browser.js';
import { openPage, screenshot, pageUrl, labContext } from '../infra/open-page.js';
import { madeBy } from './harness/made-by.js';

const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'shader-lab-selftest-'));
after(() => fs.rmSync(tmp, { recursive: true, force: true }));

function image(width, height, rgba = [20, 40, 200, 255]) {
  const data = Buffer.alloc(width * height * 4);
  for (let i = 0; i < data.length; i += 4) data.set(rgba, i);
  return { width, height, data };
}

function paintBlock(img, x0, y0, size, rgba) {
  for (let y = y0; y < y0 + size; y++) {
    for (let x = x0; x < x0 + size; x++) img.data.set(rgba, (y * img.width + x) * 4);
  }
  return img;
}

test('PNG encode/decode round-trips', () => {
  const img = paintBlock(image(8, 6), 1, 1, 3, [255, 0, 0, 128]);
  const back = decodePng(encodePng(img));
  assert.equal(back.width, 8);
  assert.equal(back.height, 6);
  assert.deepEqual(Buffer.from(back.data), img.data);
});

// Raw requests: fetch() and the URL parser would normalise `..` away before it reached the server.
function rawGet(port, rawPath) {
  return new Promise((resolve, reject) => {
    http
      .get({ host: '127.0.0.1', port, path: rawPath }, (res) => {
        let body = '';
        res.setEncoding('utf8');
        res.on('data', (chunk) => (body += chunk));
        res.on('end', () => resolve({ status: res.statusCode, headers: res.headers, body }));
      })
      .on('error', reject);
  });
}

describe('static-server.js', () => {
  let server;
  const site = path.join(tmp, 'site');
  before(async () => {
    fs.mkdirSync(path.join(site, 'models'), { recursive: true });
    fs.writeFileSync(path.join(tmp, 'secret.txt'), 'secret outside root');
    fs.writeFileSync(path.join(site, 'index.html'), '<p>home</p>');
    fs.writeFileSync(path.join(site, 'main.js'), 'export const x = 1;');
    fs.writeFileSync(path.join(site, 'lib.mjs'), 'export const y = 2;');
    fs.writeFileSync(path.join(site, 'models', 'cube.obj'), 'v 0 0 0');
    fs.writeFileSync(path.join(site, 'models', 'index.html'), '<p>models</p>');
    server = await startServer({ root: site });
  });
  after(() => server?.close());

  test('serves files with the right MIME type and no caching', async () => {
    const js = await rawGet(server.port, '/main.js');
    assert.equal(js.status, 200);
    assert.equal(js.body, 'export const x = 1;');
    assert.match(js.headers['content-type'], /^text\/javascript/);
    assert.equal(js.headers['cache-control'], 'no-store');
    assert.match((await rawGet(server.port, '/lib.mjs')).headers['content-type'], /^text\/javascript/);
    assert.match((await rawGet(server.port, '/models/cube.obj')).headers['content-type'], /^text\/plain/);
    const html = await rawGet(server.port, '/index.html?size=512x512');
    assert.match(html.headers['content-type'], /^text\/html/);
    assert.match(server.url, /^http:\/\/127\.0\.0\.1:\d+$/);
  });

  test('serves index.html for directories', async () => {
    assert.equal((await rawGet(server.port, '/')).body, '<p>home</p>');
    assert.equal((await rawGet(server.port, '/models/')).body, '<p>models</p>');
    const redirect = await rawGet(server.port, '/models?x=1');
    assert.equal(redirect.status, 301);
    assert.equal(redirect.headers.location, '/models/?x=1');
  });

  test('returns 404 as text', async () => {
    const res = await rawGet(server.port, '/nope.png');
    assert.equal(res.status, 404);
    assert.match(res.headers['content-type'], /^text\/plain/);
    assert.match(res.body, /404 Not Found: \/nope\.png/);
  });

  test('refuses directory traversal, plain and percent-encoded', async () => {
    for (const raw of [
      '/../secret.txt',
      '/%2e%2e/secret.txt',
      '/%2E%2E%2Fsecret.txt',
      '/models/..%2f..%2fsecret.txt',
      '/..%5csecret.txt',
    ]) {
      const res = await rawGet(server.port, raw);
      assert.equal(res.status, 403, raw);
      assert.doesNotMatch(res.body, /secret outside root/, raw);
    }
    assert.equal((await rawGet(server.port, '/%zz')).status, 400);
  });

  test("with `imports`, a page's import map gains the entries on its own line; other files are as stored", async () => {
    const page = ['<script type="importmap">', '{ "imports": {', '  "three": "./three.js"', '} }', '</script>', 'line six'].join('\n');
    fs.writeFileSync(path.join(site, 'lesson.html'), page);
    const mapped = await startServer({ root: site, imports: { './js/index.js': '/room/index.js' } });
    try {
      const served = await rawGet(mapped.port, '/lesson.html');
      assert.equal(Number(served.headers['content-length']), Buffer.byteLength(served.body));
      const lines = served.body.split('\n');
      assert.equal(lines.length, 6, 'no line added');
      assert.equal(lines[1], '{ "imports": { "./js/index.js": "/room/index.js",');
      assert.deepEqual(JSON.parse(lines.slice(1, 4).join('\n')).imports, { './js/index.js': '/room/index.js', three: './three.js' });
      assert.equal((await rawGet(mapped.port, '/index.html')).body, '<p>home</p>', 'a page without an import map is unchanged');
      assert.equal((await rawGet(mapped.port, '/main.js')).body, 'export const x = 1;');
      assert.equal((await rawGet(server.port, '/lesson.html')).body, page, 'a server without imports serves the page as stored');
    } finally {
      await mapped.close();
    }
  });

  test('a busy port is reported as EADDRINUSE', async () => {
    await assert.rejects(startServer({ root: site, port: server.port }), { code: 'EADDRINUSE' });
  });
});

const chromiumPath = findChromium();
const noBrowser = chromiumPath ? false : 'Chromium not found (npm test installs it via tools/ensure-chromium.js; or set CHROMIUM_PATH)';

describe('browser harness', { skip: noBrowser }, () => {
  let lab;
  const root = path.join(tmp, 'pages');
  const labPage = (extra = '') => `<!doctype html><body style="margin:0"><canvas id="c"></canvas>
<script type="module">
const params = new URLSearchParams(location.search);
const [w, h] = params.get('size').split('x').map(Number);
const canvas = document.getElementById('c');
canvas.width = w; canvas.height = h;
const gl = canvas.getContext('webgl2', { preserveDrawingBuffer: true });
window.lab = { errors: [], frames: 0, params: Object.fromEntries(params), gl,
  snapshot: async () => canvas.toDataURL('image/png') };
${extra}
lab.ready = new Promise((resolve) => requestAnimationFrame(() => {
  gl.clearColor(1, 0.5, 0, 1); gl.clear(gl.COLOR_BUFFER_BIT); lab.frames++; resolve(lab);
}));
</script></body>`;

  before(async () => {
    fs.mkdirSync(root, { recursive: true });
    fs.writeFileSync(path.join(root, 'lab.html'), labPage());
    fs.writeFileSync(path.join(root, 'noisy.html'), labPage("console.error('boom'); new Image().src = 'missing.png';"));
    fs.writeFileSync(path.join(root, 'laberr.html'), labPage("lab.errors.push('fragment shader: syntax error');"));
    fs.writeFileSync(path.join(root, 'nolab.html'), '<!doctype html><canvas width="20" height="10"></canvas>');
    lab = await startLab({ root });
  });
  after(() => lab?.close());

  test('Chromium gives a WebGL2 context', async () => {
    const page = await (await labContext(lab.browser)).newPage();
    try {
      await page.goto(`${lab.baseUrl}/nolab.html`);
      const info = await page.evaluate(() => {
        const gl = document.createElement('canvas').getContext('webgl2');
        return gl && { version: gl.getParameter(gl.VERSION) };
      });
      assert.ok(info, 'getContext("webgl2") returned null');
      assert.match(info.version, /WebGL 2/);
    } finally {
      await page.close();
    }
  });

  test('openPage waits for lab.ready, passes params, and screenshot returns the canvas', async () => {
    assert.equal(pageUrl('http://h', '/a.html', { x: 1 }), 'http://h/a.html?size=512x512&ui=0&x=1');
    const opened = await openPage(lab, 'lab.html', { size: '64x32', shader: 'phong' });
    try {
      const state = await opened.page.evaluate(() => ({ frames: window.lab.frames, params: window.lab.params }));
      assert.equal(state.frames, 1);
      assert.deepEqual(state.params, { size: '64x32', ui: '0', shader: 'phong' });
      assert.deepEqual(opened.errors(), []);
      const img = decodePng(await screenshot(opened.page));
      assert.deepEqual([img.width, img.height], [64, 32]);
      const [r, g, b, a] = img.data;
      assert.deepEqual([r, b, a], [255, 0, 255]);
      assert.ok(g >= 127 && g <= 128, `green ${g}`);
      const refs = { referencesDir: path.join(tmp, 'brefs'), outputDir: path.join(tmp, 'bout'), made: await madeBy(lab, opened.page) };
      assert.match(refs.made.browser, /^chromium \d+\.\d+\.\d+\.\d+$/);
      assert.match(refs.made.renderer, /SwiftShader/, 'the harness expects software WebGL (infra/browser.js CHROMIUM_ARGS)');
      expectMatchesReference(encodePng(img), 'orange', { ...refs, update: true });
      assert.equal(expectMatchesReference(await screenshot(opened.page), 'orange', { ...refs, update: false }).rule, 'exact');
    } finally {
      await opened.close();
    }
  });

  test('openPage fails on console errors and failed requests unless allowErrors', async () => {
    await assert.rejects(openPage(lab, 'noisy.html'), (err) => {
      assert.match(err.message, /open-page: .*noisy\.html/);
      assert.match(err.message, /console\.error: boom/);
      assert.match(err.message, /HTTP 404: .*missing\.png/);
      return true;
    });
    const opened = await openPage(lab, 'noisy.html', {}, { allowErrors: true });
    try {
      assert.ok(opened.errors().some((e) => e.includes('boom')));
    } finally {
      await opened.close();
    }
  });

  test('openPage fails on window.lab.errors', async () => {
    await assert.rejects(openPage(lab, 'laberr.html'), /window\.lab\.errors:\n {2}- fragment shader: syntax error/);
  });

  test('openPage names the missing window.lab; screenshot falls back to the canvas', async () => {
    // The limit covers the load too: 5 s, so a busy machine's slow load of this tiny page still
    // ends in the wait for window.lab, the step under test, rather than in the load.
    await assert.rejects(openPage(lab, 'nolab.html', {}, { timeout: 5000 }), /window\.lab to be defined/);
    const page = await (await labContext(lab.browser)).newPage();
    try {
      await page.goto(`${lab.baseUrl}/nolab.html`);
      const img = decodePng(await screenshot(page));
      assert.deepEqual([img.width, img.height], [20, 10]);
    } finally {
      await page.close();
    }
  });
});
