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
import { spawn } from 'node:child_process';
import { startLab, REPO_ROOT } from '../../infra/browser.js';
import { openPage, screenshot } from '../../infra/open-page.js';
import { decodePng, expectMatchesReference, exactDiffs } from '../harness/compare.js';
import { madeBy } from '../harness/made-by.js';
import { sub, length } from '../../research/reference/vec3.js';
import {
  GRID,
  PIXELS,
  PROBE_CASES,
  TIGHT,
  toCamera,
  probeAll,
  coveredPixels,
  worstDifference,
  choiceOf,
  rowName,
} from '../harness/probe-float64.js';
import { POLL_MS } from '../../js/inspector/watch.js';
import { ORBIT_STEP as ORBIT } from '../../js/canvas-keys.js';
import { strings } from '../../js/i18n.js';
import { SHIPPED_FOLDERS } from '../../course/kit/build.js';
import { COLOURS } from '../../js/inspector/glsl.js';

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

// The file's first test, on the phong page the later tests keep: nothing has inspected on it yet.
test('a page that does not inspect never loads the parser; the first lab.inspect() does', async () => {
  assert.ok(!pages.has('phong.html'), 'the phong page was opened before this test');
  const { page } = await warm('phong.html');
  const parserFiles = () =>
    page.evaluate(() =>
      performance
        .getEntriesByType('resource')
        .map((e) => e.name)
        .filter((n) => n.includes('glsl-parser')),
    );
  assert.deepEqual(await parserFiles(), []);
  const { variables } = await page.evaluate(() => window.lab.inspect());
  assert.ok(variables.some((v) => v.id === 'main.I'));
  assert.ok((await parserFiles()).some((n) => n.endsWith('/parser/parser.js')));
});

// The grid pixels on the mesh, found once per page: every row of a page probes the same state.
const onMesh = new Map(); // pagePath -> Promise of [x, y][]
for (const [pagePath, { params, probes }] of Object.entries(PROBE_CASES)) {
  for (const row of probes) {
    const [variable, , formula, tolerance, , field] = row;
    test(`${pagePath}: lab.probe of ${rowName(row)} = float64 formula at ${PIXELS} pixels`, async () => {
      const { page } = await warm(pagePath);
      await page.evaluate((p) => window.lab.reset(p), params);
      if (!onMesh.has(pagePath)) onMesh.set(pagePath, coveredPixels(page));
      const covered = await onMesh.get(pagePath);
      assert.equal(covered.length, PIXELS, `only ${covered.length} of the grid's pixels are on the mesh`);
      const worst = worstDifference(await probeAll(page, choiceOf(row), covered), variable, formula, field);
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
  const nan = COLOURS.nan.map((c) => Math.round(c * 255));
  let shown = 0;
  for (let i = 0; i < png.data.length; i += 4) if (nan.every((c, k) => png.data[i + k] === c)) shown += 1;
  // The canvas is antialiased, the float target is not: the region's edge pixels blend.
  assert.ok(Math.abs(shown - counts.nan) < 0.05 * counts.nan, `${shown} pixels of the NaN colour on screen, ${counts.nan} counted`);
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

test("normalMapping.html: its matrices and its vertex shader's locals and outputs are listed by what the shaders declare, and shown", async () => {
  const { page } = await warm('normalMapping.html');
  await page.evaluate(() => window.lab.reset({ texture: 'none', camera: '1.5,2,4' }));
  const { variables } = await page.evaluate(() => window.lab.inspect());
  const matrices = variables.filter((v) => v.stage === 'fragment' && /^mat/.test(v.type));
  assert.deepEqual(
    matrices.map((v) => [v.id, v.type, v.columns, v.kind]),
    [['main.tangentToView', 'mat3', 3, 'local']],
  );
  const vertex = variables.filter((v) => v.stage === 'vertex');
  assert.deepEqual(
    vertex.map((v) => [v.id, v.kind, v.points.length]),
    [
      ['vertex:tangent', 'attribute', 1],
      ['vertex:bitangent', 'attribute', 1],
      ['vertex:vPosition', 'output', 1],
      ['vertex:vNormal', 'output', 1],
      ['vertex:vTangent', 'output', 1],
      ['vertex:vBitangent', 'output', 1],
      ['vertex:vUv', 'output', 1],
      ['vertex:main.viewPosition', 'local', 1],
    ],
  );
  // Each column of the matrix is its own picture; column 2 and the matrix times (0, 0, 1) are N.
  const pictures = [];
  for (const choice of [0, 1, 2, -1].map((column) => ({ variable: 'main.tangentToView', column, vector: '0,0,1' }))) {
    const report = await page.evaluate((c) => window.lab.inspect(c), choice);
    assert.deepEqual([report.error, report.survey.reached], [null, report.survey.covered], JSON.stringify(choice));
    pictures.push(await screenshot(page));
  }
  assert.ok(!pictures[0].equals(pictures[1]) && !pictures[1].equals(pictures[2]), 'the columns look the same');
  assert.ok(pictures[2].equals(pictures[3]), 'the matrix times (0, 0, 1) is not its third column');
  // The vertex shader's tangent, carried by a varying of the inspector's, is what the fragment
  // shader receives in its own vTangent.
  const pixels = GRID.slice(16, 33);
  const [carried, received] = [await probeAll(page, 'vertex:vTangent', pixels), await probeAll(page, 'vTangent', pixels)];
  let compared = 0;
  for (let i = 0; i < pixels.length; i++) {
    if (!carried[i].probe.covered) continue;
    compared += 1;
    const apart = Math.max(...carried[i].probe.value.map((c, k) => Math.abs(c - received[i].probe.value[k])));
    assert.ok(apart <= TIGHT, `(${pixels[i]}): the carried tangent is ${apart} from the varying`);
  }
  assert.ok(compared > 10, `only ${compared} pixels on the mesh`);
  await page.evaluate(() => window.lab.inspect(null));
});

test('phong.html: a capture before an early return of main is still drawn where that return ran', async () => {
  const { page } = await warm('phong.html');
  await page.evaluate(() => window.lab.reset({ texture: 'none' }));
  const found = await page.evaluate(async () => {
    const vertex = document.getElementById('vertexShader').textContent;
    const fragment = document.getElementById('fragmentShader').textContent;
    // The left half of the canvas ends main early, in a block and in a bare if.
    const early = fragment.replace(
      'vec3 v = normalize(-vPosition);',
      'vec3 v = normalize(-vPosition);\n  if (gl_FragCoord.x < 200.0) { gl_FragColor = vec4(1.0); return; }\n  if (gl_FragCoord.x < 256.0) return;',
    );
    await window.lab.setShaders({ vertex, fragment: early });
    const report = await window.lab.inspect('main.v');
    const probes = [];
    for (const x of [190, 230, 290]) probes.push(await window.lab.probe(x, 256));
    return { error: report.error, survey: report.survey, probes, shaderErrors: window.lab.shaderErrors.length };
  });
  await page.evaluate(async () => {
    await window.lab.inspect(null);
    await window.lab.setShaders({
      vertex: document.getElementById('vertexShader').textContent,
      fragment: document.getElementById('fragmentShader').textContent,
    });
  });
  assert.deepEqual([found.error, found.shaderErrors], [null, 0]);
  assert.equal(found.survey.reached, found.survey.covered, 'pixels that returned early show as not reached');
  for (const probe of found.probes) {
    assert.ok(probe.reached, `(${probe.x}, ${probe.y}) not reached`);
    const worst = worstDifference([{ probe, lights: [], roughness: null }], 'main.v', toCamera);
    assert.ok(worst <= TIGHT, `(${probe.x}, ${probe.y}): main.v off by ${worst.toExponential(2)}`);
  }
});

// The pictures of README "Inspector", in Spanish, with the Inspect folder open and the probe
// under the pointer: a float of a loop at one iteration (phong's n·l of light 0), and
// normalMapping's tangent-to-view matrix applied to (0, 0, 1), which gives the normal N, with the
// probe listing the matrix by columns. UPDATE=1 writes them to docs/, otherwise to
// tests/output/pages/.
const PICTURES = [
  {
    file: 'inspector-es.png',
    page: 'phong.html',
    params: { texture: 'none', camera: '0,0,2.5' },
    choice: { variable: 'for.nDotL', iteration: 0 },
    pointer: [620, 470],
    shows: /for\.nDotL = \d/,
  },
  {
    file: 'inspector-matrix-es.png',
    page: 'normalMapping.html',
    params: { camera: '0.9,1.2,2.4' },
    choice: { variable: 'main.tangentToView', column: -1, vector: '0,0,1' },
    pointer: [540, 360],
    shows: /main\.tangentToView = \n\s*\[0\] \(.*\)\n\s*\[1\] \(.*\)\n\s*\[2\] \(.*\)\n\s*dibujado: \(/,
  },
];
for (const { file, page: pagePath, params, choice, pointer, shows } of PICTURES) {
  test(`${pagePath}: the picture ${file} of ${choice.variable} inspected, probed under the pointer`, async () => {
    const opened = await openPage(lab, pagePath, { lang: 'es', ui: 1, size: '1024x768', ...params });
    try {
      const { page } = opened;
      const report = await page.evaluate((c) => window.lab.inspect(c), choice);
      assert.equal(report.error, null);
      await page.evaluate(() => {
        const titles = ['Qué hacer', 'Modelo', 'Texturas', 'Vista', 'Sombreado', 'Inspeccionar', 'Herramientas'];
        for (const element of document.querySelectorAll('*')) {
          if (element.children.length === 0 && titles.includes(element.textContent.trim())) element.click();
        }
      });
      // lil-gui animates a folder opening or closing under its class lil-transition.
      await page.waitForFunction(() => !document.querySelector('.lil-transition'), { timeout: 5000 });
      await page.mouse.move(...pointer);
      await page.waitForFunction(() => document.querySelector('.lab-inspect-probe'), { timeout: 5000 });
      assert.match(await page.evaluate(() => document.querySelector('.lab-inspect').innerText), shows);
      const out = path.join(REPO_ROOT, process.env.UPDATE ? 'docs' : 'tests/output/pages', file);
      fs.mkdirSync(path.dirname(out), { recursive: true });
      await page.screenshot({ path: out });
    } finally {
      await opened.close();
    }
  });
}

const { SCENES: PHONG } = await import('./scenes/phong.js');
const REFERENCES = {
  'simpleTexture.html': 'earth-default',
  'phong.html': 'earth',
  'envMapping.html': 'default',
  'normalMapping.html': 'default',
};
// Each inspected in turn; normalMapping's also by its matrix and its vertex shader's tangent.
const VARIABLES = {
  'simpleTexture.html': ['vUv'],
  'phong.html': ['main.I'],
  'envMapping.html': ['main.r'],
  'normalMapping.html': ['main.n', { variable: 'main.tangentToView', column: -1, vector: '0,0,1' }, 'vertex:vTangent'],
};
for (const [pagePath, name] of Object.entries(REFERENCES)) {
  test(`${pagePath}: inspection off gives the reference image ${name} back, byte for byte`, async () => {
    const { page } = await warm(pagePath);
    const page0 = pagePath.replace('.html', '');
    const { SCENES } = pagePath === 'phong.html' ? { SCENES: PHONG } : await import(`./scenes/${page0}.js`);
    const scene = SCENES.find((s) => s.name === name);
    await page.evaluate((p) => window.lab.reset(p), Object.fromEntries(Object.entries(scene.params).map(([k, v]) => [k, String(v)])));
    const before = await screenshot(page);
    for (const variable of VARIABLES[pagePath]) {
      const { error } = await page.evaluate((v) => window.lab.inspect(v), variable);
      assert.equal(error, null, JSON.stringify(variable));
      const inspected = await screenshot(page);
      assert.ok(
        exactDiffs(decodePng(inspected), decodePng(before)).differing > 1000,
        `inspecting ${JSON.stringify(variable)} did not change the picture`,
      );
    }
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

// python3 -m http.server on `root` at a free port: { baseUrl, log() (its request lines), close() }.
async function startPython(root) {
  const child = spawn('python3', ['-u', '-m', 'http.server', '0', '--bind', '127.0.0.1', '--directory', root], {
    stdio: ['ignore', 'pipe', 'pipe'],
  });
  let log = '';
  child.stderr.on('data', (d) => (log += d));
  const port = await new Promise((resolve, reject) => {
    let out = '';
    child.stdout.on('data', (d) => {
      out += d;
      const m = /port (\d+)/.exec(out);
      if (m) resolve(Number(m[1]));
    });
    child.once('exit', (code) => reject(new Error(`python3 -m http.server exited (${code}): ${log}`)));
  });
  return {
    baseUrl: `http://127.0.0.1:${port}`,
    log: () => log.split('\n').filter((l) => l.includes('"GET ')),
    close: () => new Promise((resolve) => (child.exitCode !== null ? resolve() : (child.once('exit', resolve), child.kill()))),
  };
}

// The server's own log where it has one (python's), else what the page fetched of its file.
const fetchesOfPage = (page) =>
  page.evaluate(() => performance.getEntriesByType('resource').filter((e) => new URL(e.name).pathname.endsWith('/phong.html')).length);

for (const server of ['npm start (pushed)', 'python3 -m http.server (polled)']) {
  test(`watching the file with ${server}: an idle tab asks at most once a second; saving reloads the shaders, camera and controls kept`, async () => {
    // A copy served from a temporary root (the kit's folders linked): the repository's page is never written.
    const root = fs.mkdtempSync(path.join(os.tmpdir(), 'shader-lab-watch-'));
    for (const dir of [...SHIPPED_FOLDERS, 'node_modules']) fs.symlinkSync(path.join(REPO_ROOT, dir), path.join(root, dir));
    const file = path.join(root, 'phong.html');
    const html = fs.readFileSync(path.join(REPO_ROOT, 'phong.html'), 'utf8');
    fs.writeFileSync(file, html);
    const python = server.startsWith('python');
    const session = python
      ? { ...(await startPython(root)), browser: lab.browser, plugins: [] }
      : await startLab({ root, browser: lab.browser });
    let opened;
    try {
      opened = await openPage(session, 'phong.html', { watch: 1, camera: '1,2,4', exposure: 12, size: '128x128' });
      const { page } = opened;
      assert.equal(await page.evaluate(() => window.lab.state.watch), true);
      await sleep(POLL_MS * 1.5); // the watcher has its baseline
      const asked = () => (python ? session.log().filter((l) => l.includes('GET /phong.html')).length : fetchesOfPage(page));
      const before = await asked();
      const IDLE_S = 5;
      await sleep(IDLE_S * 1000);
      const during = (await asked()) - before;
      // Polled: one a second (and a tick's worth of slack at the window's ends); pushed: none.
      assert.ok(
        python ? during <= IDLE_S + 1 : during === 0,
        `${during} requests for the page in ${IDLE_S} s idle:\n${python ? session.log().slice(-12).join('\n') : ''}`,
      );
      const edited = html.replace('gl_FragColor = vec4(to_sRGB(exposure * I), 1.0);', 'gl_FragColor = vec4(0.0, 1.0, 0.0, 1.0); // saved');
      assert.notEqual(edited, html);
      const saved = Date.now();
      fs.writeFileSync(file, edited);
      await page.waitForFunction(() => window.lab.material.fragmentShader.includes('// saved'), { timeout: 3000 });
      const took = Date.now() - saved;
      const state = await page.evaluate(() => window.lab.state);
      assert.deepEqual([state.camera, state.exposure], [[1, 2, 4], 12]);
      assert.ok(took < (python ? 2500 : 1000), `${took} ms`);
      // The new picture: the saved shader's green where the mesh is.
      const { width, height, data } = decodePng(await screenshot(page));
      const centre = (Math.floor(height / 2) * width + Math.floor(width / 2)) * 4;
      assert.deepEqual([...data.subarray(centre, centre + 3)], [0, 255, 0]);
      // Off: a second save is not picked up.
      await page.evaluate(() => window.lab.set({ watch: false }));
      fs.writeFileSync(file, html);
      await sleep(POLL_MS * 2.5);
      assert.ok(await page.evaluate(() => window.lab.material.fragmentShader.includes('// saved')), 'reloaded with watch off');
    } finally {
      await opened?.close();
      await session.close();
      fs.rmSync(root, { recursive: true, force: true });
    }
  });
}

// Opens every closed folder of the panel (the tallest it gets) and waits two frames.
const openFolders = (page) =>
  page.evaluate(async () => {
    for (const title of document.querySelectorAll('.lil-gui.lil-closed > .lil-title')) title.click();
    await new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve)));
  });

// Points of `selector`'s box (a 6x4 grid inside its border) where something else is on top.
const coveredPoints = (page, selector) =>
  page.evaluate((sel) => {
    const box = document.querySelector(sel);
    const r = box.getBoundingClientRect();
    const covered = [];
    for (let i = 0; i < 6; i++) {
      for (let j = 0; j < 4; j++) {
        const x = r.left + 2 + ((r.width - 4) * i) / 5;
        const y = r.top + 2 + ((r.height - 4) * j) / 3;
        const top = document.elementFromPoint(x, y);
        if (!box.contains(top)) covered.push(`(${Math.round(x)}, ${Math.round(y)}) under ${top?.className || top?.tagName}`);
      }
    }
    return covered;
  }, selector);

test('normalMapping.html at 1366x768, Spanish, every folder open: nothing of the inspector is covered (screenshot)', async () => {
  const opened = await openPage(lab, 'normalMapping.html', { size: null, ui: 1, lang: 'es', inspect: 'main.n' });
  const { page } = opened;
  try {
    await page.setViewport({ width: 1366, height: 768 });
    await page.evaluate(() => window.lab.render());
    await openFolders(page);
    // The probe's lines make the legend as tall as it gets.
    await page.mouse.move(683, 384);
    await page.waitForFunction(() => document.querySelector('.lab-inspect-probe'), { timeout: 5000 });
    const png = await page.screenshot({ type: 'png' });
    fs.mkdirSync(path.join(REPO_ROOT, 'tests/output/pages'), { recursive: true });
    fs.writeFileSync(path.join(REPO_ROOT, 'tests/output/pages/inspector-1366x768.png'), png);
    assert.deepEqual(await coveredPoints(page, '.lab-inspect'), []);
    const rects = await page.evaluate(() =>
      Object.fromEntries(
        ['.lab-inspect', '.lil-gui.lil-root', '.lab-task[lang="es"]'].map((s) => {
          const r = document.querySelector(s).getBoundingClientRect();
          return [s, [r.left, r.top, r.right, r.bottom]];
        }),
      ),
    );
    const [legend, panel] = [rects['.lab-inspect'], rects['.lil-gui.lil-root']];
    assert.ok(legend[2] <= panel[0], `the legend ${legend} reaches under the panel ${panel}`);
    assert.ok(legend[0] >= 0 && legend[3] <= 768, `the legend ${legend} is off the window`);
  } finally {
    await opened.close();
  }
});

test('phong.html in Spanish: the inspector speaks Spanish with HTML lines; the iteration menu only in a loop; keyboard orbit and probe', async () => {
  // A variable that is not there (the address asks for it): said in Spanish.
  const opened = await openPage(lab, 'phong.html', { ui: 1, lang: 'es', inspect: 'TBN' });
  const { page } = opened;
  try {
    await page.waitForFunction(() => document.querySelector('.lab-inspect-error'), { timeout: 5000 });
    const missing = await page.evaluate(() => document.querySelector('.lab-inspect-error').textContent);
    assert.match(missing, /^Los shaders no tienen ninguna variable 'TBN' que mostrar; elige una de: .*main\.v.*vertex:main\.viewPosition/);
    await page.evaluate(() => window.lab.set({ inspect: 'main.v' }));
    const html = fs.readFileSync(path.join(REPO_ROOT, 'phong.html'), 'utf8');
    const tagLine = html.split('\n').findIndex((l) => l.includes('id="fragmentShader"')) + 1;
    await openFolders(page);
    const row = (key) =>
      page.evaluate((k) => {
        const el = document.querySelector(`.lil-controller[data-key="${k}"]`);
        return (
          el && { shown: getComputedStyle(el).display !== 'none', options: [...el.querySelectorAll('option')].map((o) => o.textContent) }
        );
      }, key);
    // A statement's label is its HTML line, as an error's is.
    const { points } = await page.evaluate(() => window.lab.inspect().then((r) => r.variables.find((v) => v.id === 'main.v')));
    assert.ok(points.length > 0);
    const at = await row('inspectAt');
    assert.ok(at.options.includes(`línea ${tagLine + points[0].line - 1}: ${points[0].text.slice(0, 48)}`), at.options.join('\n'));
    assert.equal((await row('inspectIteration')).shown, false, 'main.v is in no loop');
    await page.evaluate(() => window.lab.set({ inspect: 'for.l' }));
    await page.waitForFunction(
      () => getComputedStyle(document.querySelector('.lil-controller[data-key="inspectIteration"]')).display !== 'none',
      { timeout: 5000 },
    );

    // The canvas by keyboard: labelled in the page's language, focusable, arrows orbit, + zooms.
    const canvas = await page.evaluate(() => {
      const c = document.querySelector('canvas');
      return { label: c.getAttribute('aria-label'), tabIndex: c.tabIndex, role: c.getAttribute('role') };
    });
    assert.deepEqual(canvas, { label: strings('es').canvasLabel, tabIndex: 0, role: 'application' });
    await page.evaluate(() => window.lab.set({ camera: [0, 0, 4] }));
    await page.focus('canvas');
    await page.keyboard.press('ArrowRight');
    const turned = await page.evaluate(() => window.lab.state.camera);
    assert.ok(Math.abs(Math.atan2(turned[0], turned[2]) + ORBIT) < 1e-9 && Math.abs(Math.hypot(...turned) - 4) < 1e-9, `${turned}`);
    await page.keyboard.press('+');
    assert.ok(Math.abs(Math.hypot(...(await page.evaluate(() => window.lab.state.camera))) - 4 / 1.1) < 1e-9);

    // The probe by keyboard: Shift+arrows from the centre, the same answer as lab.probe there.
    await page.evaluate(() => window.lab.set({ inspect: 'main.v' }));
    await page.focus('canvas');
    await page.keyboard.down('Shift');
    await page.keyboard.press('ArrowRight');
    await page.keyboard.up('Shift');
    const { width, height } = await page.evaluate(() => {
      const r = document.querySelector('canvas').getBoundingClientRect();
      return { width: r.width, height: r.height };
    });
    const [x, y] = [Math.floor(width / 2) + 8, Math.floor(height / 2)];
    await page.waitForFunction(
      (p) => document.querySelector('.lab-inspect-probe')?.textContent.startsWith(p),
      { timeout: 5000 },
      `(${x}, ${y}):`,
    );
    const probed = await page.evaluate((px, py) => window.lab.probe(px, py), x, y);
    assert.ok(probed.covered && probed.reached, JSON.stringify(probed));
    const shown = await page.evaluate(() => document.querySelector('.lab-inspect-probe').textContent);
    assert.ok(shown.startsWith(`(${x}, ${y}): main.v = (${probed.value.map((c) => String(Number(c.toPrecision(9)))).join(', ')})`), shown);
    assert.equal(await page.evaluate(() => !document.querySelector('.lab-probe-mark').hidden), true);
  } finally {
    await opened.close();
  }
});

test('under a driver (navigator.webdriver) a page does not watch its file unless the URL says watch=1', async () => {
  const { page } = await warm('simpleTexture.html');
  assert.deepEqual(await page.evaluate(() => [navigator.webdriver, window.lab.state.watch]), [true, false]);
});
