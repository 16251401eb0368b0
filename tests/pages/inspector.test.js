// The inspector (js/inspector/): on each solved lesson page, the value lab.probe reads for a
// student's variable agrees with the float64 value of the same formula evaluated in Node from the
// layer's inputs the probe gives at that pixel (view-space position, normal, uv) and the lights of
// lab.uniforms; a NaN region has the NaN colour and its pixel count; a loop variable follows the
// light of the chosen iteration; the copy's compile errors stay out of lab.shaderErrors; turning
// inspection off gives the lesson's reference image back. Warm: one page per lesson.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { setTimeout as sleep } from 'node:timers/promises';
import { startLab, REPO_ROOT } from '../../infra/browser.js';
import { openPage, screenshot } from '../../infra/open-page.js';
import { decodePng, expectMatchesReference, exactDiffs } from '../harness/compare.js';
import { madeBy } from '../harness/made-by.js';
import { sub, length } from '../../research/reference/vec3.js';
import { GRID, PIXELS, PROBE_CASES, probeAll, coveredPixels, worstDifference } from '../harness/probe-float64.js';
import { POLL_MS } from '../../js/inspector/watch.js';

let lab;
const pages = new Map();
before(async () => {
  lab = await startLab();
});
after(async () => {
  for (const opened of pages.values()) await opened.close();
  await lab?.close();
});

async function warm(pagePath) {
  if (!pages.has(pagePath)) pages.set(pagePath, await openPage(lab, pagePath, {}));
  return pages.get(pagePath);
}

test('a page that does not inspect never loads the parser; the first lab.inspect() does', async () => {
  const opened = await openPage(lab, 'phong.html', {});
  try {
    const parserFiles = () =>
      opened.page.evaluate(() =>
        performance
          .getEntriesByType('resource')
          .map((e) => e.name)
          .filter((n) => n.includes('glsl-parser')),
      );
    assert.deepEqual(await parserFiles(), []);
    const { variables } = await opened.page.evaluate(() => window.lab.inspect());
    assert.ok(variables.some((v) => v.id === 'main.I'));
    assert.ok((await parserFiles()).some((n) => n.endsWith('/parser/parser.js')));
  } finally {
    await opened.close();
  }
});

for (const [pagePath, { params, probes }] of Object.entries(PROBE_CASES)) {
  for (const [variable, iteration, formula, tolerance] of probes) {
    test(`${pagePath}: lab.probe of ${variable}${iteration >= 0 ? ` at iteration ${iteration}` : ''} = float64 formula at ${PIXELS} pixels`, async () => {
      const { page } = await warm(pagePath);
      await page.evaluate((p) => window.lab.reset(p), params);
      const covered = await coveredPixels(page);
      assert.equal(covered.length, PIXELS, `only ${covered.length} of the grid's pixels are on the mesh`);
      const worst = worstDifference(await probeAll(page, { variable, iteration }, covered), variable, formula);
      assert.ok(worst <= tolerance, `${variable}: largest relative difference ${worst.toExponential(2)} > ${tolerance}`);
    });
  }
}

test("phong.html: a loop variable at iterations 0 and 1 holds each light's direction, and they differ", async () => {
  const { page } = await warm('phong.html');
  await page.evaluate(() => window.lab.reset({ texture: 'none' }));
  const pixels = GRID.slice(20, 30);
  const [first, second] = [
    await probeAll(page, { variable: 'for.l', iteration: 0 }, pixels),
    await probeAll(page, { variable: 'for.l', iteration: 1 }, pixels),
  ];
  for (let i = 0; i < pixels.length; i++) {
    if (!first[i].probe.covered) continue;
    const apart = length(sub(first[i].probe.value, second[i].probe.value));
    // The lights sit on opposite sides of the sphere: their directions are far apart.
    assert.ok(apart > 0.5, `(${pixels[i]}): light 0 and light 1 directions only ${apart} apart`);
  }
  const pictures = [];
  for (const iteration of [0, 1, 2]) {
    await page.evaluate((k) => window.lab.inspect({ variable: 'for.l', iteration: k }), iteration);
    pictures.push(await screenshot(page));
  }
  assert.ok(!pictures[0].equals(pictures[1]), 'iterations 0 and 1 look the same');
  // Iteration 2 of two lights is never reached: the whole mesh shows the "not reached" pattern.
  const report = await page.evaluate(() => window.lab.inspect());
  assert.equal(report.survey.reached, 0);
  assert.ok(report.survey.covered > 10000);
});

test('phong.html: sqrt of a negative number on half the sphere shows the NaN colour, with its pixel count', async () => {
  const { page } = await warm('phong.html');
  await page.evaluate(() => window.lab.reset({ texture: 'none' }));
  const report = await page.evaluate(async () => {
    const vertex = document.getElementById('vertexShader').textContent;
    const fragment = document.getElementById('fragmentShader').textContent;
    const bad = fragment.replace('void main() {', 'void main() {\n  float bad = sqrt(-vPosition.x);');
    await window.lab.setShaders({ vertex, fragment: bad });
    return window.lab.inspect('main.bad');
  });
  const png = decodePng(await screenshot(page));
  await page.evaluate(async () => {
    await window.lab.inspect(null);
    await window.lab.setShaders({
      vertex: document.getElementById('vertexShader').textContent,
      fragment: document.getElementById('fragmentShader').textContent,
    });
  });
  const { counts, covered } = report.survey;
  assert.ok(counts.nan > 0.35 * covered && counts.nan < 0.65 * covered, `NaN on ${counts.nan} of ${covered} pixels, not about half`);
  assert.equal(counts.finite + counts.nan + counts.posInf + counts.negInf, report.survey.reached);
  let green = 0;
  for (let i = 0; i < png.data.length; i += 4) if (png.data[i] === 0 && png.data[i + 1] === 255 && png.data[i + 2] === 0) green += 1;
  // The canvas is antialiased, the float target is not: the region's edge pixels blend.
  assert.ok(Math.abs(green - counts.nan) < 0.05 * counts.nan, `${green} NaN-green pixels on screen, ${counts.nan} counted`);
});

test("phong.html: the inspector's compile errors are its own, never lab.shaderErrors, and the lesson is drawn", async () => {
  const { page } = await warm('phong.html');
  await page.evaluate(() => window.lab.reset({}));
  const lesson = await screenshot(page);
  // Element 5 of a two-light array: the copy indexes past its end, which GLSL rejects.
  const found = await page.evaluate(async () => {
    const report = await window.lab.inspect({ variable: 'lightPositions', iteration: 5 });
    return { error: report.error, chosen: report.chosen, shaderErrors: window.lab.shaderErrors.length, errors: window.lab.errors.length };
  });
  assert.match(found.error, /^inspector: the copy of your shader with the capture did not compile/);
  assert.deepEqual([found.chosen, found.shaderErrors, found.errors], [null, 0, 0]);
  assert.ok((await screenshot(page)).equals(lesson), 'the lesson is not what is drawn after the copy failed');
  await page.evaluate(() => window.lab.inspect(null));
});

const { SCENES: PHONG } = await import('./scenes/phong.js');
const REFERENCES = {
  'simpleTexture.html': 'earth-default',
  'phong.html': 'earth',
  'envMapping.html': 'default',
  'normalMapping.html': 'default',
};
const VARIABLE = { 'simpleTexture.html': 'vUv', 'phong.html': 'main.I', 'envMapping.html': 'main.r', 'normalMapping.html': 'main.n' };
for (const [pagePath, name] of Object.entries(REFERENCES)) {
  test(`${pagePath}: inspection off gives the reference image ${name} back, byte for byte`, async () => {
    const { page } = await warm(pagePath);
    const page0 = pagePath.replace('.html', '');
    const { SCENES } = pagePath === 'phong.html' ? { SCENES: PHONG } : await import(`./scenes/${page0}.js`);
    const scene = SCENES.find((s) => s.name === name);
    await page.evaluate((p) => window.lab.reset(p), Object.fromEntries(Object.entries(scene.params).map(([k, v]) => [k, String(v)])));
    const before = await screenshot(page);
    await page.evaluate((v) => window.lab.inspect(v), VARIABLE[pagePath]);
    const inspected = await screenshot(page);
    assert.ok(exactDiffs(decodePng(inspected), decodePng(before)).differing > 1000, 'inspecting did not change the picture');
    await page.evaluate(() => window.lab.inspect(null));
    const after = await screenshot(page);
    assert.ok(after.equals(before), "the picture after inspection is not the lesson's");
    expectMatchesReference(after, `${page0}/${name}`, {
      made: await madeBy(lab, page),
      scene: { page: pagePath, params: scene.params },
      update: false,
      createMissing: false,
    });
  });
}

test('watching the file: saving a copy of phong.html reloads its shaders within 2 s, camera and controls kept', async () => {
  // A copy served from a temporary root: the repository's page is never written.
  const root = fs.mkdtempSync(path.join(os.tmpdir(), 'shader-lab-watch-'));
  for (const dir of ['js', 'lesson', 'data', 'handin', 'node_modules']) fs.symlinkSync(path.join(REPO_ROOT, dir), path.join(root, dir));
  const file = path.join(root, 'phong.html');
  const html = fs.readFileSync(path.join(REPO_ROOT, 'phong.html'), 'utf8');
  fs.writeFileSync(file, html);
  const session = await startLab({ root, browser: lab.browser });
  const opened = await openPage(session, 'phong.html', { watch: 1, camera: '1,2,4', exposure: 12 });
  try {
    const { page } = opened;
    assert.equal(await page.evaluate(() => window.lab.state.watch), true);
    await sleep(POLL_MS * 2); // the watcher has its baseline
    const edited = html.replace('gl_FragColor = vec4(to_sRGB(exposure * I), 1.0);', 'gl_FragColor = vec4(0.0, 1.0, 0.0, 1.0); // saved');
    assert.notEqual(edited, html);
    const saved = Date.now();
    fs.writeFileSync(file, edited);
    await page.waitForFunction(() => window.lab.material.fragmentShader.includes('// saved'), { timeout: 2000 });
    const took = Date.now() - saved;
    const state = await page.evaluate(() => window.lab.state);
    assert.deepEqual([state.camera, state.exposure], [[1, 2, 4], 12]);
    assert.ok(took < 2000, `${took} ms`);
    // Off: a second save is not picked up.
    await page.evaluate(() => window.lab.set({ watch: false }));
    fs.writeFileSync(file, html);
    await sleep(POLL_MS * 3);
    assert.ok(await page.evaluate(() => window.lab.material.fragmentShader.includes('// saved')), 'reloaded with watch off');
  } finally {
    await opened.close();
    await session.close();
    fs.rmSync(root, { recursive: true, force: true });
  }
});

test('under a driver (navigator.webdriver) a page does not watch its file unless the URL says watch=1', async () => {
  const { page } = await warm('simpleTexture.html');
  assert.deepEqual(await page.evaluate(() => [navigator.webdriver, window.lab.state.watch]), [true, false]);
});
