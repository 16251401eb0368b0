// The page as a student uses it: bad files leave the scene as it was, file:// explains
// itself, an idle page draws nothing, and the URL follows the controls.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { pathToFileURL } from 'node:url';
import path from 'node:path';
import { setTimeout as sleep } from 'node:timers/promises';
import { startLab, REPO_ROOT } from '../../infra/browser.js';
import { openPage, screenshot, labContext } from '../../infra/open-page.js';
import { chooseFile, innerText } from '../harness/page-ui.js';

const IDLE_MS = 1000;
let lab;
before(async () => {
  lab = await startLab();
});
after(async () => lab?.close());

const until = (page, fn, arg) => page.waitForFunction(fn, { timeout: 10000 }, arg);

const BAD_FILES = [
  {
    name: 'an OBJ whose face points past the vertices',
    button: 'Load OBJ…',
    file: { name: 'broken.obj', buffer: Buffer.from('v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 40\n') },
    expect: /broken\.obj.*line 4: face refers to vertex 40 of 3/,
  },
  {
    name: 'a text file given as a texture',
    button: 'Load texture…',
    file: { name: 'notes.png', buffer: Buffer.from('this is not an image') },
    expect: /notes\.png/,
  },
];

for (const bad of BAD_FILES) {
  test(`${bad.name}: message on the page, previous scene kept (§2)`, async () => {
    const opened = await openPage(lab, 'simpleTexture.html', { ui: 1, lang: 'en' }, { allowErrors: true });
    const { page } = opened;
    try {
      const before = await screenshot(page);
      const texture = await page.evaluate(() => window.lab.uniforms.diffuseTexture.value.name);
      await chooseFile(page, bad.button, bad.file);
      await until(page, () => window.lab.errors.length > 0);
      const [error] = await page.evaluate(() => window.lab.errors);
      assert.match(error, bad.expect);
      assert.match(await innerText(page, '.lab-error'), bad.expect);
      assert.equal(await page.evaluate(() => window.lab.uniforms.diffuseTexture.value.name), texture);
      assert.ok((await screenshot(page)).equals(before), 'the picture changed after a bad file');
    } finally {
      await opened.close();
    }
  });
}

test('a good OBJ through the button replaces the mesh and keeps it out of the URL', async () => {
  const opened = await openPage(lab, 'simpleTexture.html', { ui: 1, lang: 'en' });
  const { page } = opened;
  try {
    const quad = 'v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nf 1/1 2/2 3/3 4/4\n';
    await chooseFile(page, 'Load OBJ…', { name: 'quad.obj', buffer: Buffer.from(quad) });
    await until(page, () => window.lab.meshInfo?.name === 'quad.obj');
    assert.deepEqual(await page.evaluate(() => [window.lab.meshInfo.vertices, window.lab.meshInfo.triangles]), [4, 2]);
    await page.evaluate(() => window.lab.set({ exposure: 12 }));
    await until(page, () => location.search.includes('exposure=12'));
    assert.doesNotMatch(await page.evaluate(() => location.search), /quad/);
  } finally {
    await opened.close();
  }
});

test('an OBJ and an image dropped on the page load into the mesh and the diffuse texture', async () => {
  const opened = await openPage(lab, 'phong.html', {});
  const { page } = opened;
  try {
    await page.evaluate(async () => {
      const transfer = new DataTransfer();
      const grid = await (await fetch('data/textures/uvgrid.png')).blob();
      transfer.items.add(new File([grid], 'dropped-grid.png', { type: 'image/png' }));
      transfer.items.add(new File([await (await fetch('data/meshes/cube.obj')).text()], 'dropped-cube.obj', { type: 'text/plain' }));
      document.body.dispatchEvent(new DragEvent('drop', { dataTransfer: transfer, bubbles: true, cancelable: true }));
    });
    await until(
      page,
      () => window.lab.meshInfo?.name === 'dropped-cube.obj' && window.lab.uniforms.diffuseTexture.value.name === 'dropped-grid.png',
    );
    assert.equal(await page.evaluate(() => window.lab.meshInfo.vertices), 24);
  } finally {
    await opened.close();
  }
});

test('opened from file:// the page shows how to serve it', async () => {
  const page = await (await labContext(lab.browser)).newPage();
  try {
    await page.goto(pathToFileURL(path.join(REPO_ROOT, 'simpleTexture.html')).href);
    await page.waitForSelector('#file-protocol-banner', { timeout: 10000 });
    const text = await innerText(page, '#file-protocol-banner');
    assert.match(text, /python3 -m http\.server 8000/);
    assert.match(text, /http:\/\/localhost:8000\/simpleTexture\.html/);
  } finally {
    await page.close();
  }
});

test('render on demand: an idle page draws no frame; lab.set draws one', async () => {
  const opened = await openPage(lab, 'phong.html');
  const { page } = opened;
  try {
    const frames = await page.evaluate(() => window.lab.frames);
    await sleep(IDLE_MS);
    assert.equal(await page.evaluate(() => window.lab.frames), frames, 'frames were drawn while idle');
    const after = await page.evaluate(async () => {
      await window.lab.set({ roughness: -4 });
      return window.lab.frames;
    });
    assert.equal(after, frames + 1);
  } finally {
    await opened.close();
  }
});

test('URL parameters set the state and the controls write it back', async () => {
  const opened = await openPage(lab, 'phong.html', { exposure: 12.5, fixLights: 1, camera: '1,2,3' });
  const { page } = opened;
  try {
    const seen = await page.evaluate(() => ({
      exposure: window.lab.uniforms.exposure.value,
      camera: window.lab.camera.position.toArray(),
      fixLights: window.lab.state.fixLights,
    }));
    assert.ok(Math.abs(seen.exposure / 2 ** 12.5 - 1) < 1e-12, `exposure uniform ${seen.exposure}`);
    assert.deepEqual(seen.camera, [1, 2, 3]);
    assert.equal(seen.fixLights, true);
    await page.evaluate(() => window.lab.set({ roughness: '-3', wireframe: true }));
    await until(page, () => location.search.includes('roughness=-3') && location.search.includes('wireframe=1'));
  } finally {
    await opened.close();
  }
});
