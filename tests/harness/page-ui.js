// What the page tests do as a student does, with puppeteer-core: click a control by its text,
// read what the page shows, fill a form, pick a file, save a download. Chromium only where the
// DevTools protocol is named (file chooser, downloads).
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { withTimeout } from '../../infra/timeout.js';

/** The innerText of the `index`-th element matching `selector`; fails naming the selector when there is none. */
export async function innerText(page, selector, index = 0) {
  const texts = await innerTexts(page, selector);
  if (index >= texts.length) throw new Error(`harness page-ui: no element ${index} matches ${selector} (${texts.length} do)`);
  return texts[index];
}

/** The innerText of every element matching `selector`, in document order. */
export function innerTexts(page, selector) {
  return page.$$eval(selector, (list) => list.map((e) => e.innerText));
}

/** Clicks the smallest element whose text is `text` (puppeteer's ::-p-text selector, pptr.dev "Text selectors"). */
export function clickText(page, text) {
  return page.click(`::-p-text(${text})`);
}

/** Types `value` into the `index`-th element matching `selector`, after emptying it (as a user who selects all and types). */
export async function fill(page, selector, value, index = 0) {
  const handle = (await page.$$(selector))[index];
  if (!handle) throw new Error(`harness page-ui: no element ${index} matches ${selector}`);
  await handle.evaluate((el) => {
    el.value = '';
  });
  await handle.type(value);
}

/**
 * Loads `file` ({ name, buffer }) through the button whose text is `buttonLabel`, as a student
 * picks it in the file dialog: the bytes are written under that name in a temporary folder,
 * since a file chooser takes paths (puppeteer FileChooser.accept).
 */
export async function chooseFile(page, buttonLabel, file) {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'shader-lab-upload-'));
  const where = path.join(dir, file.name);
  fs.writeFileSync(where, file.buffer);
  // Kept until the test process ends: the browser reads a picked file when the page reads it, not when it is picked.
  process.once('exit', () => fs.rmSync(dir, { recursive: true, force: true }));
  const [chooser] = await Promise.all([page.waitForFileChooser({ timeout: 10_000 }), clickText(page, buttonLabel)]);
  await chooser.accept([where]);
}

/**
 * Runs `action` (a click that makes the page download a file) and resolves to the saved file,
 * { name (the browser's suggested name), file (its path in `dir`) }. Downloads are allowed into
 * `dir` for the page's browser context through the DevTools protocol's
 * Browser.setDownloadBehavior, whose events say when the file is complete.
 */
export async function download(page, dir, action, { timeout = 60_000 } = {}) {
  fs.mkdirSync(dir, { recursive: true });
  const cdp = await page.browser().target().createCDPSession();
  try {
    await cdp.send('Browser.setDownloadBehavior', {
      behavior: 'allow',
      downloadPath: dir,
      eventsEnabled: true,
      browserContextId: page.browserContext().id,
    });
    const began = new Promise((resolve) => cdp.on('Browser.downloadWillBegin', resolve));
    const done = new Promise((resolve, reject) =>
      cdp.on('Browser.downloadProgress', (e) => {
        if (e.state === 'completed') resolve(e);
        if (e.state === 'canceled') reject(new Error('harness page-ui: the browser cancelled the download'));
      }),
    );
    await action();
    const { suggestedFilename } = await withTimeout(began, timeout, 'harness page-ui: the download to start');
    await withTimeout(done, timeout, `harness page-ui: the download of ${suggestedFilename}`);
    return { name: suggestedFilename, file: path.join(dir, suggestedFilename) };
  } finally {
    await cdp.detach().catch(() => {});
  }
}
