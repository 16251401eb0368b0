// No URL parameter makes a kit page draw the answer. The starter kit is built (without its
// self-check images) and served alone, as a student serves it; every lesson page is opened
// under every parameter the README documents, on the default scene and on the teapot, and
// compared with the solution's picture of the same scene (the solution page, lesson shader).
// The research options (the research room's page plugin) are not in the kit: the page says so and the
// skeleton's magenta placeholder is what it draws.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { buildKit, KIT_NAME } from '../../course/kit/build.js';
import { compareImages } from '../../lesson/metric.js';
import { startLab } from '../../infra/browser.js';
import { openPage, screenshot } from '../../infra/open-page.js';
import { decodePng } from '../harness/compare.js';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'shader-lab-kit-params-'));
const SIZE = '128x128';
const MESHES = [{}, { mesh: 'teapot', camera: '0.8,1.0,2.0' }];
// The research room's options, each alone (README, "Test API").
const RESEARCH = {
  phong: [
    { shading: 'gouraud' },
    { precision: 'mediump' },
    { srgb: 'gamma22' },
    { sphereSegments: 64 },
    { mipmaps: 0 },
    { errorView: 1 },
    { stats: 1 },
    { strictMath: 1 },
  ],
  envMapping: [{ mipmaps: 0 }, { stats: 1 }, { strictMath: 1 }, { shading: 'gouraud' }],
  normalMapping: [
    { precision: 'mediump' },
    { srgb: 'gamma22' },
    { mipmaps: 0 },
    { errorView: 1 },
    { stats: 1 },
    { strictMath: 1 },
    { shading: 'gouraud' },
  ],
};
// The shipped options: every one the README documents, at the ends of the sliders.
const SHIPPED = [
  { axes: 0 },
  { wireframe: 1 },
  { normals: 1 },
  { fixLights: 1 },
  { showEnvironment: 1 },
  { showTangents: 1 },
  { exposure: 10 },
  { exposure: 18 },
  { roughness: -16 },
  { roughness: 0 },
  { bumpiness: -4 },
  { bumpiness: 4 },
  { normalLength: 0.5 },
  { texture: 'data/textures/uvgrid.png' },
  { texture: 'none' },
  { normalMap: 'none' },
  { lights: '3,3,3,1,1,1' },
  { camera: '0,0,2' },
  { antialias: 0 },
  // The inspector on a name the solution sets (I, r, n): on a kit page it may show only what the
  // skeleton computes. I as its length: a dim sum shown as 0.5 + 0.5·I is a flat grey on both.
  { inspect: 'I', inspectAs: 'length' },
  { inspect: 'r' },
  { inspect: 'n' },
  ...['normals', 'uvs', 'tangents', 'bitangents', 'lightVector'].map((debugView) => ({ debugView })),
];
const LESSONS = Object.keys(RESEARCH);
let kit;
let solution;

before(async () => {
  await buildKit({ root: ROOT, out: tmp });
  kit = await startLab({ root: path.join(tmp, KIT_NAME) });
  solution = await startLab({ root: ROOT, browser: kit.browser });
});
after(async () => {
  for (const opened of pages.values()) await opened.then((p) => Promise.all(Object.values(p).map((x) => x.close()))).catch(() => {});
  await solution?.close();
  await kit?.close();
  fs.rmSync(tmp, { recursive: true, force: true });
});

async function drawn(page) {
  const png = await screenshot(page);
  const notices = await page.evaluate(() => [...document.querySelectorAll('.lab-message')].map((m) => m.textContent));
  return { image: decodePng(png), notices };
}

/**
 * One tab that loads the page afresh at each address: a start from the URL like a new page's,
 * without a new page (the page opener's goto, with the same checks); the tab itself is opened at
 * the first address. load(params) resolves to { image, notices }.
 */
function reloading(session, page) {
  let opened = null;
  return {
    async load(params) {
      const query = { size: SIZE, ...params };
      if (!opened) opened = await openPage(session, `${page}.html`, query, { allowErrors: true });
      else await opened.goto(`${page}.html`, query);
      return drawn(opened.page);
    },
    close: () => opened?.close(),
  };
}

/** A page kept open: draw(params) resets the state to params and decodes a snapshot. */
async function warm(session, page) {
  const opened = await openPage(session, `${page}.html`, { size: SIZE });
  return {
    async draw(params) {
      await opened.reset(params);
      return decodePng(await screenshot(opened.page));
    },
    close: () => opened.close(),
  };
}

// Per lesson, opened by the first test that needs them and kept for the file: the solution page
// and the kit page, warm, and a kit tab that loads an address afresh.
const pages = new Map();
function pagesOf(lesson) {
  if (!pages.has(lesson)) {
    pages.set(
      lesson,
      Promise.all([warm(solution, lesson), warm(kit, lesson)]).then(([answers, kitPage]) => ({
        answers,
        kitPage,
        tab: reloading(kit, lesson),
      })),
    );
  }
  return pages.get(lesson);
}

// Share of the pixels the mesh covers (not the clear colour #707080) that are the placeholder's magenta.
function magentaShare({ data }) {
  let mesh = 0;
  let magenta = 0;
  for (let i = 0; i < data.length; i += 4) {
    const [r, g, b] = [data[i], data[i + 1], data[i + 2]];
    if (Math.abs(r - 0x70) + Math.abs(g - 0x70) + Math.abs(b - 0x80) < 24) continue;
    mesh++;
    if (r > 200 && g < 60 && b > 200) magenta++;
  }
  return magenta / Math.max(1, mesh);
}

for (const lesson of LESSONS) {
  test(`kit ${lesson}.html: no research option draws anything but the placeholder, and the page says it is not in the kit`, async () => {
    const { answers, kitPage, tab } = await pagesOf(lesson);
    const placeholders = [];
    for (const scene of MESHES) {
      const answer = await answers.draw({ ...scene, axes: 0 });
      // The skeleton's own picture: the placeholder (anti-aliased edges and the back-face pass
      // inside an open mesh are the rest). Drawn on the kit page kept open, through lab.reset,
      // which gives the bytes a page loaded at that address draws (the page tests' coldCheck
      // proves it on the pages), and here each option's fresh load below must equal it.
      const placeholder = await kitPage.draw({ ...scene, axes: 0 });
      assert.ok(
        magentaShare(placeholder) > 0.9,
        `${lesson} ${JSON.stringify(scene)}: ${(100 * magentaShare(placeholder)).toFixed(1)}% of the mesh magenta`,
      );
      assert.ok(!compareImages(answer, placeholder).pass, `${lesson} ${JSON.stringify(scene)}: the skeleton draws the solution's picture`);
      placeholders.push(placeholder);
    }
    // Each option alone, the page loaded afresh from an address naming it (a kit page reads them
    // only from its address), on the meshes in turn: the kit has no code for any of them, so which
    // mesh it is drawn on changes nothing but the picture it must equal.
    for (const [i, option] of RESEARCH[lesson].entries()) {
      const scene = MESHES[i % MESHES.length];
      const { image, notices } = await tab.load({ ...scene, axes: 0, ...option });
      const [key] = Object.keys(option);
      const what = `${lesson} ${JSON.stringify({ ...scene, ...option })}`;
      assert.ok(
        Buffer.compare(Buffer.from(image.data), Buffer.from(placeholders[i % MESHES.length].data)) === 0,
        `${what} draws something other than the placeholder`,
      );
      assert.ok(
        notices.some((n) => n.includes(`${key}=`) && /student kit|kit del estudiante/.test(n)),
        `${what}: no notice naming ${key}: ${notices.join(' | ')}`,
      );
    }
  });

  test(`kit ${lesson}.html: no documented option of the page draws the solution's picture`, async () => {
    // One page each, every scene through lab.reset() (the same state the URL would give).
    const { answers, kitPage } = await pagesOf(lesson);
    for (const scene of MESHES) {
      for (const option of SHIPPED) {
        // The solution's picture of this scene: the solution page with its lesson shader.
        const { debugView, ...lessonParams } = { ...scene, ...option };
        const answer = await answers.draw(lessonParams);
        const image = await kitPage.draw({ ...scene, ...option });
        assert.ok(!compareImages(answer, image).pass, `${lesson} ${JSON.stringify({ ...scene, ...option })} draws the solution's picture`);
      }
    }
  });
}
