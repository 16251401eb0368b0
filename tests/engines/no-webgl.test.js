// A browser without WebGL 2, said plainly, in both engines: Chromium with --disable-webgl
// --disable-3d-apis, and headless Firefox (no Xvfb) with webgl.disabled. The page shows the
// noWebGL string in the page's language, window.lab says webgl: false, lab.ready is already
// rejected with that message when window.lab appears (the test API's labWithoutWebGL),
// and no script error escapes. UPDATE=1 writes the Spanish pages to docs/no-webgl-<engine>.png.
import { describe, test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { engines } from '../../infra/engines.js';
import { startLab, CHROMIUM_ARGS, REPO_ROOT } from '../../infra/browser.js';
import { labContext } from '../../infra/open-page.js';
import { collectPageErrors } from '../../infra/page-errors.js';
import { strings } from '../../js/i18n.js';

const VIEWPORT = { width: 800, height: 600 };
const LANGS = ['es', 'en'];

// Installed before the page's scripts: when the page's test API assigns window.lab, note whether lab.ready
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
      Promise.resolve(lab?.ready).then(
        () => (watch.ready = 'resolved'),
        () => (watch.ready = 'rejected'),
      );
      setTimeout(() => (watch.afterTask = watch.ready), 0);
    },
  });
}

// Per engine, how to launch it without WebGL; the pages are opened the same way in both.
const WITHOUT_WEBGL = {
  chromium: { args: [...CHROMIUM_ARGS, '--disable-webgl', '--disable-3d-apis'] },
  // Headless Firefox refuses WebGL here on its own (AllowWebgl2:false); the pref makes that
  // hold on any machine, whatever Firefox decides about its drivers.
  firefox: { headless: true, prefs: { 'webgl.disabled': true } },
};

/** A page of `session` at 800x600 with watchLab installed before the page's scripts. */
async function openWatched(session) {
  const page = await (await labContext(session.browser)).newPage();
  // Both emulate a viewport here: Chromium over the DevTools protocol, headless Firefox over
  // BiDi (browsingContext.setViewport); the lesson tests size the canvas with `size=` instead.
  await page.setViewport(VIEWPORT);
  await page.evaluateOnNewDocument(watchLab);
  return page;
}

/** The noWebGL template of `lang` split around {reason}: [before, after]. */
function template(lang) {
  const [head, tail] = strings(lang).noWebGL.split('{reason}');
  return { head, tail };
}

const here = engines();
for (const engine of Object.keys(WITHOUT_WEBGL)) {
  const skip = !here.includes(engine) && `${engine} is not among the engines here (infra/engines.js)`;
  describe(`no WebGL, ${engine}`, { skip }, () => {
    let session;
    before(async () => {
      session = await startLab({ engine, ...WITHOUT_WEBGL[engine] });
    });
    after(async () => session?.close());

    for (const lang of LANGS) {
      test(`lang=${lang}: the message in ${lang}, lab.webgl false, lab.ready rejected at once`, async (t) => {
        const page = await openWatched(session);
        const reported = collectPageErrors(page);
        try {
          await page.goto(`${session.baseUrl}/phong.html?lang=${lang}`, { waitUntil: 'load' });
          const seen = await page.evaluate(async () => {
            const lab = window.lab;
            const reason = await Promise.resolve(lab?.ready).then(
              () => null,
              (e) => String(e?.message ?? e),
            );
            const box = document.querySelector('.lab-message.lab-error');
            const rect = box?.getBoundingClientRect();
            const style = box && getComputedStyle(box);
            const top = rect && document.elementFromPoint(rect.left + rect.width / 2, rect.top + rect.height / 2);
            return {
              exists: Boolean(lab),
              webgl: lab?.webgl,
              errors: lab?.errors,
              reason,
              watch: window.__labWatch,
              text: box?.querySelector('span')?.textContent ?? null,
              rect: rect && { left: rect.left, top: rect.top, right: rect.right, bottom: rect.bottom },
              shown: Boolean(
                style && style.display !== 'none' && style.visibility === 'visible' && Number(style.opacity) > 0.9 && box.contains(top),
              ),
              viewport: [innerWidth, innerHeight],
              htmlLang: document.documentElement.lang,
            };
          });
          t.diagnostic(
            `window.lab set ${seen.watch?.setAtMs.toFixed(0)} ms after navigation start (the page's scripts loading), lab.ready ${seen.watch?.afterTask} within that task`,
          );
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
          assert.ok(
            left >= 0 && top >= 0 && right <= seen.viewport[0] && bottom <= seen.viewport[1],
            `the message lies inside the ${seen.viewport.join('x')} window: ${JSON.stringify(seen.rect)}`,
          );
          assert.ok(seen.shown, 'the message is displayed, opaque, and nothing covers it');
          // three.js reports the failed context on the console itself (WebGLRenderer's constructor);
          // anything else reported would be the page's own trouble.
          assert.deepEqual(
            reported.filter((text) => !text.startsWith('console.error: THREE.WebGLRenderer:')),
            [],
          );
          if (lang === 'es') {
            const file = process.env.UPDATE
              ? path.join(REPO_ROOT, `docs/no-webgl-${engine}.png`)
              : path.join(REPO_ROOT, `tests/output/engines/no-webgl-${engine}.png`);
            fs.mkdirSync(path.dirname(file), { recursive: true });
            await page.screenshot({ path: file });
          }
        } finally {
          await page.close();
        }
      });
    }
  });
}
