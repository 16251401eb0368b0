// A browser without WebGL 2, said plainly, in both engines: Chromium with --disable-webgl
// --disable-3d-apis, and headless Firefox (no Xvfb) with webgl.disabled. The page shows the
// noWebGL message of js/i18n.js in the page's language, window.lab says webgl: false, lab.ready
// is already rejected with that message when window.lab appears (js/lab-api.js labWithoutWebGL),
// and no script error escapes. UPDATE=1 writes the Spanish pages to docs/no-webgl-<engine>.png.
import { describe, test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { engines } from '../../infra/engines.js';
import { startLab, CHROMIUM_ARGS, REPO_ROOT } from '../../infra/browser.js';
import { startFirefoxLab } from '../../infra/firefox.js';
import { strings } from '../../js/i18n.js';

const VIEWPORT = { width: 800, height: 600 };
const LANGS = ['es', 'en'];

// Installed before the page's scripts: when lab.js assigns window.lab, note whether lab.ready
// has settled by the end of that task. The rejection's handlers are microtasks and the check a
// macrotask (setTimeout 0), so "rejected" means it rejected at once, whatever the machine's load.
function watchLab() {
  let value;
  Object.defineProperty(window, 'lab', {
    configurable: true,
    get: () => value,
    set(lab) {
      value = lab;
      const watch = (window.__labWatch = { setAtMs: performance.now(), ready: 'pending' });
      Promise.resolve(lab?.ready).then(() => (watch.ready = 'resolved'), () => (watch.ready = 'rejected'));
      setTimeout(() => (watch.afterTask = watch.ready), 0);
    },
  });
}

// Per engine: a session without WebGL and a page in it at 800x600 with watchLab installed.
// The two drivers differ only in names (playwright addInitScript, puppeteer evaluateOnNewDocument).
const DRIVERS = {
  chromium: {
    start: () => startLab({ args: [...CHROMIUM_ARGS, '--disable-webgl', '--disable-3d-apis'] }),
    async open(session) {
      const context = await session.browser.newContext({ viewport: VIEWPORT, deviceScaleFactor: 1 });
      await context.route('**/favicon.ico', (route) => route.fulfill({ status: 204, body: '' }));
      const page = await context.newPage();
      await page.addInitScript(watchLab);
      return { page, close: () => context.close() };
    },
  },
  firefox: {
    // Headless Firefox refuses WebGL here on its own (AllowWebgl2:false); the pref makes that
    // hold on any machine, whatever Firefox decides about its drivers.
    start: () => startFirefoxLab({ headless: true, prefs: { 'webgl.disabled': true } }),
    async open(session) {
      const { page, close } = await session.newPage();
      // Headless Firefox does emulate a viewport over BiDi (browsingContext.setViewport).
      await page.setViewport(VIEWPORT);
      await page.evaluateOnNewDocument(watchLab);
      return { page, close };
    },
  },
};

/** The noWebGL template of `lang` split around {reason}: [before, after]. */
function template(lang) {
  const [head, tail] = strings(lang).noWebGL.split('{reason}');
  return { head, tail };
}

const here = engines();
for (const engine of Object.keys(DRIVERS)) {
  const skip = !here.includes(engine) && `${engine} is not among the engines here (infra/engines.js)`;
  describe(`no WebGL, ${engine}`, { skip }, () => {
    let session;
    before(async () => {
      session = await DRIVERS[engine].start();
    });
    after(async () => session?.close());

    for (const lang of LANGS) {
      test(`lang=${lang}: the message in ${lang}, lab.webgl false, lab.ready rejected at once`, async (t) => {
        const { page, close } = await DRIVERS[engine].open(session);
        const pageErrors = [];
        const consoleErrors = [];
        page.on('pageerror', (err) => pageErrors.push(err.message));
        page.on('console', (msg) => msg.type() === 'error' && consoleErrors.push(msg.text()));
        page.on('response', (res) => res.status() >= 400 && !res.url().endsWith('/favicon.ico') && pageErrors.push(`HTTP ${res.status()} ${res.url()}`));
        try {
          await page.goto(`${session.baseUrl}/phong.html?lang=${lang}`, { waitUntil: 'load' });
          const seen = await page.evaluate(async () => {
            const lab = window.lab;
            const reason = await Promise.resolve(lab?.ready).then(() => null, (e) => String(e?.message ?? e));
            const box = document.querySelector('.lab-message.lab-error');
            const rect = box?.getBoundingClientRect();
            const style = box && getComputedStyle(box);
            const top = rect && document.elementFromPoint(rect.left + rect.width / 2, rect.top + rect.height / 2);
            return {
              exists: Boolean(lab), webgl: lab?.webgl, errors: lab?.errors, reason, watch: window.__labWatch,
              text: box?.querySelector('span')?.textContent ?? null,
              rect: rect && { left: rect.left, top: rect.top, right: rect.right, bottom: rect.bottom },
              shown: Boolean(style && style.display !== 'none' && style.visibility === 'visible' && Number(style.opacity) > 0.9 && box.contains(top)),
              viewport: [innerWidth, innerHeight], htmlLang: document.documentElement.lang,
            };
          });
          t.diagnostic(`window.lab set ${seen.watch?.setAtMs.toFixed(0)} ms after navigation start (the page's scripts loading), lab.ready ${seen.watch?.afterTask} within that task`);
          assert.ok(seen.exists, 'window.lab exists');
          assert.equal(seen.webgl, false);
          assert.equal(seen.watch.afterTask, 'rejected', 'lab.ready had rejected by the end of the task that set window.lab');
          assert.equal(seen.htmlLang, lang);
          const { head, tail } = template(lang);
          const other = template(lang === 'es' ? 'en' : 'es');
          assert.ok(seen.text?.startsWith(head) && seen.text.endsWith(tail), `the message is the ${lang} noWebGL string: ${seen.text}`);
          assert.ok(!seen.text.startsWith(other.head));
          assert.deepEqual(seen.errors, [seen.text]);
          assert.equal(seen.reason, seen.text, 'lab.ready rejects with the message shown');
          const { left, top, right, bottom } = seen.rect;
          assert.ok(left >= 0 && top >= 0 && right <= seen.viewport[0] && bottom <= seen.viewport[1], `the message lies inside the ${seen.viewport.join('x')} window: ${JSON.stringify(seen.rect)}`);
          assert.ok(seen.shown, 'the message is displayed, opaque, and nothing covers it');
          assert.deepEqual(pageErrors, []);
          // three.js reports the failed context on the console itself (WebGLRenderer's constructor);
          // anything else there would be the page's own trouble.
          assert.deepEqual(consoleErrors.filter((text) => !text.startsWith('THREE.WebGLRenderer:')), []);
          if (lang === 'es') {
            const file = process.env.UPDATE ? path.join(REPO_ROOT, `docs/no-webgl-${engine}.png`) : path.join(REPO_ROOT, `tests/output/engines/no-webgl-${engine}.png`);
            fs.mkdirSync(path.dirname(file), { recursive: true });
            await page.screenshot({ path: file });
          }
        } finally {
          await close();
        }
      });
    }
  });
}
