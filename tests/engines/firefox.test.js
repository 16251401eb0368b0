// The second engine: every lesson page in Firefox ESR (headful on Xvfb, Mesa llvmpipe, over
// WebDriver BiDi: infra/firefox.js) loads without errors and draws its default scene at 256x256,
// and that render is compared with Chromium's (SwiftShader) by the grading metric
// (lesson/metric.js), as the grader would if a student's page were rendered in Firefox.
// The off-shares are measurement for the metric's calibration: the limits below hold with a
// margin of about 3x over what was measured (the numbers are beside each row); ENGINE_SCENES=1
// also measures every public scene of lesson/scenes.json. Figures go to
// tests/output/engines/firefox-vs-chromium.json; the engines' frame times are a bench row
// (research/bench, "Frame time by engine"). The self-check in Firefox (firefox-handin.js) and the
// page tests' scenes in Firefox (firefox-scenes.js) run first, on the same Firefox (shared-labs):
// the last test here closes it.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import crypto from 'node:crypto';
import fs from 'node:fs';
import path from 'node:path';
import pngjs from 'pngjs';
import { engines } from '../../infra/engines.js';
import { launchFirefox, running } from '../../infra/firefox.js';
import { startLab, REPO_ROOT } from '../../infra/browser.js';
import { openPage, screenshot } from '../../infra/open-page.js';
import { decodePng } from '../harness/compare.js';
import {
  PROBE_CASES,
  PIXELS,
  TIGHT,
  light,
  halfway,
  nDotH,
  tangentToView,
  probeAll,
  coveredPixels,
  worstDifference,
  choiceOf,
  rowName,
} from '../harness/probe-float64.js';
import { COLOURS } from '../../js/inspector/glsl.js';
import { compareImages } from '../../lesson/metric.js';
import { RESEARCH_ENTRY } from '../../research/entry.js';
import { expectHabitHints } from '../harness/habits.js';
import { readKitPages } from '../../course/kit/pages.js';
import { shaderSources } from '../../lesson/shader-tags.js';
import { LESSONS } from '../../lesson/pages.js';
import { sharedLab, closeSharedLabs } from '../harness/shared-labs.js';
import './firefox-handin.js';
import './firefox-scenes.js';

const { PNG } = pngjs;
const SIZE = '256x256';
const OUT = path.join(REPO_ROOT, 'tests/output/engines');
const here = engines();
const noFirefox = !here.includes('firefox') && 'Firefox is not among the engines here (infra/engines.js; ENGINES=firefox to require it)';
const noChromium = !here.includes('chromium') && 'ENGINES leaves Chromium out: no render to compare with';

// Measured here (Firefox 153 ESR on llvmpipe vs Chromium on SwiftShader, 256x256): off-share
// 0.020% / 0.003% / 0.166% / 0.041%, mean difference 0.067 / 0.007 / 0.175 / 0.063. Off pixels
// are silhouette and axis-line pixels (MSAA coverage, line ends) plus, on envMapping and
// normalMapping, texels of high-frequency textures (LOD and filtering: see the report).
// envMapping's default scene fails the grading metric across engines (0.166% > 0.1%).
const PAGES = [
  { page: 'simpleTexture', maxOffShare: 0.0006, maxMeanDiff: 0.2 },
  { page: 'phong', maxOffShare: 0.0002, maxMeanDiff: 0.05 },
  { page: 'envMapping', maxOffShare: 0.005, maxMeanDiff: 0.5 },
  { page: 'normalMapping', maxOffShare: 0.0015, maxMeanDiff: 0.2 },
];
const CLEAR = [0x70, 0x70, 0x80]; // js/viewer.js CLEAR_COLOR

let firefox;
let chromium;
const figures = { engines: here, firefox: {}, chromium: {}, scenes: [] };

before(async () => {
  if (noFirefox) return;
  firefox = await sharedLab({ engine: 'firefox' });
  figures.firefox = { version: firefox.version, launchMs: firefox.launchMs };
  if (!noChromium) {
    chromium = await startLab();
    figures.chromium = { version: chromium.version, launchMs: chromium.launchMs };
  }
});
after(async () => {
  await closeSharedLabs();
  await chromium?.close();
  if (firefox) {
    fs.mkdirSync(OUT, { recursive: true });
    fs.writeFileSync(path.join(OUT, 'firefox-vs-chromium.json'), `${JSON.stringify(figures, null, 2)}\n`);
  }
});

function meshShare({ data }) {
  let drawn = 0;
  for (let i = 0; i < data.length; i += 4) {
    if (Math.abs(data[i] - CLEAR[0]) + Math.abs(data[i + 1] - CLEAR[1]) + Math.abs(data[i + 2] - CLEAR[2]) > 6) drawn++;
  }
  return drawn / (data.length / 4);
}

/** A fresh page of `session` (either engine): its snapshot and how long it took to load. */
async function render(session, page, params) {
  const opened = await openPage(session, `${page}.html`, { size: SIZE, ...params });
  try {
    return { png: await opened.snapshot(), loadMs: opened.loadMs };
  } finally {
    await opened.close();
  }
}

// Of the pixels, so two runs (or two scenes) can be told identical or not.
const md5 = ({ data }) => crypto.createHash('md5').update(data).digest('hex');

async function compareScene(t, page, scene, params) {
  const ff = await render(firefox, page, params);
  const image = PNG.sync.read(ff.png);
  const row = { page, scene, firefox: { loadMs: ff.loadMs, md5: md5(image) } };
  figures.scenes.push(row);
  if (noChromium) return { image, row };
  const cr = await render(chromium, page, params);
  const reference = PNG.sync.read(cr.png);
  const result = compareImages(reference, image);
  Object.assign(row, {
    chromium: { loadMs: cr.loadMs, md5: md5(reference) },
    offShare: result.offShare,
    meanDiff: result.meanDiff,
    maxDiff: result.maxDiff,
    pass: result.pass,
  });
  t.diagnostic(
    `${page}/${scene}: off ${(100 * result.offShare).toFixed(3)}%, mean ${result.meanDiff.toFixed(3)}, max ${result.maxDiff}, ` +
      `load Firefox ${ff.loadMs} ms / Chromium ${cr.loadMs} ms`,
  );
  fs.mkdirSync(OUT, { recursive: true });
  fs.writeFileSync(path.join(OUT, `${page}-${scene}-firefox.png`), ff.png);
  fs.writeFileSync(path.join(OUT, `${page}-${scene}-chromium.png`), cr.png);
  return { image, row, result };
}

for (const { page, maxOffShare, maxMeanDiff } of PAGES) {
  test(`firefox: ${page} loads without errors, draws its default scene at ${SIZE}, close to Chromium's`, { skip: noFirefox }, async (t) => {
    const { image, result } = await compareScene(t, page, 'default', {});
    assert.deepEqual([image.width, image.height], [256, 256]);
    // The default mesh covers about 7% of the canvas; a black or empty frame fails here.
    assert.ok(meshShare(image) > 0.03, `only ${(100 * meshShare(image)).toFixed(2)}% of the pixels differ from the clear colour`);
    if (!result) return t.skip(noChromium);
    assert.ok(
      result.offShare <= maxOffShare,
      `${(100 * result.offShare).toFixed(3)}% of pixels off by more than 8 (limit ${100 * maxOffShare}%)`,
    );
    assert.ok(result.meanDiff <= maxMeanDiff, `mean difference ${result.meanDiff.toFixed(3)} (limit ${maxMeanDiff})`);
  });
}

test("firefox: a fresh kit page warns of nothing: the kit's own declarations are not the student's", { skip: noFirefox }, async () => {
  const { kit } = readKitPages(REPO_ROOT);
  const opened = await openPage(firefox, 'phong.html', { size: '64x64' });
  try {
    for (const page of LESSONS) {
      const { vertexShader: vertex, fragmentShader: fragment } = shaderSources(kit[page]);
      const got = await opened.page.evaluate(
        async (shaders, html) => ({ compiled: await window.lab.setShaders(shaders, { html }), warnings: [...window.lab.warnings] }),
        { vertex, fragment },
        kit[page],
      );
      assert.deepEqual(got, { compiled: true, warnings: [] }, page);
    }
  } finally {
    await opened.close();
  }
});

test(
  'firefox: each GLSL ES 1.00 habit GLSL ES 3.00 refuses is explained under its error, in Spanish and English',
  { skip: noFirefox },
  async () => {
    await expectHabitHints(firefox);
  },
);

test(
  'firefox: the research entry takes the place of js/index.js through the import map (it reads mipmaps=0)',
  { skip: noFirefox },
  async () => {
    const research = await startLab({ engine: 'firefox', browser: firefox.browser, imports: RESEARCH_ENTRY });
    try {
      const opened = await openPage(research, 'phong.html', { size: SIZE, mipmaps: '0' });
      try {
        assert.equal(await opened.page.evaluate(() => window.lab.state.mipmaps), false);
      } finally {
        await opened.close();
      }
    } finally {
      await research.close();
    }
  },
);

test(
  'firefox: every public scene, measured (ENGINE_SCENES=1)',
  { skip: noFirefox || (!process.env.ENGINE_SCENES && 'set ENGINE_SCENES=1 to measure every public scene') },
  async (t) => {
    const { pages } = JSON.parse(fs.readFileSync(path.join(REPO_ROOT, 'lesson/scenes.json'), 'utf8'));
    for (const [page, scenes] of Object.entries(pages)) {
      for (const { name, params } of scenes) {
        const { image } = await compareScene(t, page, name, params);
        assert.ok(meshShare(image) > 0.005, `${page}/${name}: nothing drawn`);
      }
    }
  },
);

// The inspector's probe (README "Inspector") in llvmpipe: the value lab.probe reads agrees with
// the float64 value from the probe's own inputs within the bounds SwiftShader meets
// (tests/harness/probe-float64.js): llvmpipe computes in fp32 as SwiftShader does, so no wider
// bound is needed (each subtest reports its largest difference). A wrong variable must fail
// them by far: the rows of WRONG probe one variable against another's formula.
const PROBED = ['phong.html', 'envMapping.html', 'normalMapping.html'];
// A matrix read by rows instead of columns, and a tangent left in the mesh's space, must fail too.
const transposed = (q) => {
  const m = tangentToView(q);
  return [0, 1, 2].map((r) => m.map((column) => column[r]));
};
const WRONG = {
  'phong.html': [
    ['for.l', 0, halfway(0), 'h'],
    ['for.h', 0, light(0), 'l'],
    ['for.nDotL', 0, nDotH(0), 'n·h'],
  ],
  'normalMapping.html': [
    ['main.tangentToView', -1, transposed, 'matrix by rows'],
    ['vertex:vTangent', -1, (q) => q.object.tangent, "tangent in the mesh's space"],
  ],
};
for (const pagePath of PROBED) {
  const { params, probes } = PROBE_CASES[pagePath];
  test(`firefox: ${pagePath}: lab.probe = the float64 formula at ${PIXELS} pixels, for each variable`, { skip: noFirefox }, async (t) => {
    const opened = await openPage(firefox, pagePath, params);
    try {
      const covered = await coveredPixels(opened.page);
      assert.equal(covered.length, PIXELS, `only ${covered.length} of the grid's pixels are on the mesh`);
      for (const row of probes) {
        const [variable, , formula, tolerance, , field] = row;
        await t.test(rowName(row), async (s) => {
          const worst = worstDifference(await probeAll(opened.page, choiceOf(row), covered), variable, formula, field);
          s.diagnostic(`largest relative difference ${worst.toExponential(2)} (limit ${tolerance})`);
          assert.ok(worst <= tolerance, `${variable}: largest relative difference ${worst.toExponential(2)} > ${tolerance}`);
        });
      }
      for (const [variable, iteration, formula, against] of WRONG[pagePath] ?? []) {
        await t.test(`${variable} against the float64 ${against} fails the bound`, async (s) => {
          const worst = worstDifference(await probeAll(opened.page, { variable, iteration }, covered), variable, formula);
          s.diagnostic(`largest relative difference ${worst.toExponential(2)}`);
          // Three orders of magnitude over the bound: no tolerance near it could let this pass.
          assert.ok(worst > 1000 * TIGHT, `${variable} is within ${worst.toExponential(2)} of ${against}`);
        });
      }
    } finally {
      await opened.close();
    }
  });
}

// The NaN picture of README "Inspector": sqrt of a negative number on the half of the sphere
// where x > 0 (GLSL ES 3.00 §8.2 leaves sqrt(x < 0) undefined; llvmpipe gives NaN, as SwiftShader
// does in tests/pages/inspector.test.js), in the NaN colour with its pixel count, in Spanish.
// UPDATE=1 writes it to docs/inspector-nan-es.png, otherwise to tests/output/engines/.
test('firefox: sqrt of a negative number on half the sphere shows the NaN colour, with its pixel count', { skip: noFirefox }, async () => {
  const opened = await openPage(firefox, 'phong.html', { lang: 'es', ui: 1, size: '1024x768', texture: 'none', camera: '0,0,2.5' });
  try {
    const { page } = opened;
    const report = await page.evaluate(async () => {
      const vertex = document.getElementById('vertexShader').textContent;
      const fragment = document.getElementById('fragmentShader').textContent;
      const last = 'gl_FragColor = vec4(to_sRGB(exposure * I), 1.0);';
      await window.lab.setShaders({ vertex, fragment: fragment.replace(last, `float bad = sqrt(-vPosition.x);\n  ${last}`) });
      return window.lab.inspect('main.bad');
    });
    const { counts, covered, reached } = report.survey;
    assert.ok(counts.nan > 0.35 * covered && counts.nan < 0.65 * covered, `NaN on ${counts.nan} of ${covered} pixels, not about half`);
    assert.equal(counts.finite + counts.nan + counts.posInf + counts.negInf, reached);
    const png = decodePng(await screenshot(page));
    const nan = COLOURS.nan.map((c) => Math.round(c * 255));
    let shown = 0;
    for (let i = 0; i < png.data.length; i += 4) if (nan.every((c, k) => png.data[i + k] === c)) shown += 1;
    // The canvas is antialiased, the float target is not: the region's edge pixels blend.
    assert.ok(Math.abs(shown - counts.nan) < 0.05 * counts.nan, `${shown} pixels of the NaN colour on screen, ${counts.nan} counted`);
    // The picture: the Inspect folder open and the others closed, the probe over the NaN half.
    await page.evaluate(() => {
      const titles = ['Qué hacer', 'Modelo', 'Texturas', 'Vista', 'Sombreado', 'Inspeccionar', 'Herramientas'];
      for (const element of document.querySelectorAll('*')) {
        if (element.children.length === 0 && titles.includes(element.textContent.trim())) element.click();
      }
    });
    // lil-gui animates a folder opening or closing under its class lil-transition.
    await page.waitForFunction(() => !document.querySelector('.lil-transition'), { timeout: 5000 });
    await page.mouse.move(572, 384);
    await page.waitForFunction(() => document.body.innerText.includes('main.bad = NaN'), { timeout: 5000 });
    const file = path.join(REPO_ROOT, process.env.UPDATE ? 'docs' : 'tests/output/engines', 'inspector-nan-es.png');
    fs.mkdirSync(path.dirname(file), { recursive: true });
    await page.screenshot({ path: file });
  } finally {
    await opened.close();
  }
});

test('firefox: close() leaves no Xvfb or Firefox running, also when the launch fails', { skip: noFirefox }, async () => {
  assert.equal(running().length, 2, 'the session runs one Xvfb and one Firefox');
  await firefox.close();
  assert.deepEqual(running(), []);
  // A Firefox that cannot start: the Xvfb started for it is stopped before the error surfaces.
  await assert.rejects(
    launchFirefox({ executablePath: '/bin/false', timeout: 20_000 }),
    /firefox: could not launch \/bin\/false on Xvfb :\d+/,
  );
  assert.deepEqual(running(), []);
});
