// Calibrating the grading metric on every browser engine: the solution, its correct rewrites
// and every known mistake of the catalogue, drawn on the public scenes in each engine and
// compared with the references a student's self-check compares with, which Chromium makes (the
// kit builder draws them). A limit that works lies above the
// largest off-share of a correct page and below the smallest off-share of a wrong variant in the
// scenes meant to catch it; the table says both, per engine, and the margin of the limit.
// What is drawn (candidates) and how a render is judged (judgeDrawn) are the replay's too; this
// module is the drawing, in the browsers. npm run calibrate; the figures go in the grader's
// README, "Calibration across renderers".
import fs from 'node:fs';
import path from 'node:path';
import { REPO_ROOT, startLab } from '../../infra/browser.js';
import { openPage, pngBytes } from '../../infra/open-page.js';
import { ENGINES } from '../../infra/engines.js';
import { compiles } from '../../lesson/capture.js';
import { parseSize } from '../../lesson/url.js';
import { decodePng } from '../../infra/png.js';
import { limitsFor } from '../../lesson/metric-across.js';
import { shaderSources } from '../../lesson/shader-tags.js';
import { loadScenes, DEFAULT_SCENES } from './scenes.js';
import { candidates } from './calibration-candidates.js';
import { judgeDrawn } from './calibration-judge.js';
import { pageSignatures } from './calibration-naming.js';

/** Draws every candidate on every scene of `page` in an open page; resolves to { renderer, drawn: [{ candidate, scene, image }] }. */
async function drawAll(opened, page, scenes, root, options) {
  const drawn = [];
  let renderer = null;
  for (const candidate of candidates(page, root, options)) {
    const sources = shaderSources(candidate.html);
    const shaders = { vertex: sources.vertexShader, fragment: sources.fragmentShader, html: candidate.html };
    const compiled = await opened.capture({ shaders, snapshot: false });
    if (compiled.failure || !compiles(compiled)) {
      throw new Error(`calibration: ${page} ${candidate.name} does not compile: ${compiled.failure ?? compiled.shaderErrors[0].message}`);
    }
    renderer = compiled.renderer;
    for (const scene of scenes) {
      const r = await opened.capture({ params: scene.params });
      if (!r.png) throw new Error(`calibration: ${page} ${candidate.name} ${scene.name}: ${r.failure ?? 'no image'}`);
      const png = pngBytes(r.png);
      drawn.push({ candidate, scene, image: decodePng(png), png });
    }
  }
  return { renderer, drawn };
}

/** What drew the renders calibrate wrote to its `imagesDir`: { versions, renderers } by setup. */
export const MADE_BY = 'made-by.json';

// The renderers a student's self-check may meet, each with its multisampling on and off
// (the `antialias` key): Chromium on SwiftShader (the references' own), Firefox on Mesa
// llvmpipe and on Mesa softpipe (the Firefox launcher's FIREFOX_GL).
export const SETUPS = [
  { name: 'chromium', engine: 'chromium', antialias: true },
  { name: 'chromium aa=0', engine: 'chromium', antialias: false },
  { name: 'firefox', engine: 'firefox', gl: 'llvmpipe', antialias: true },
  { name: 'firefox aa=0', engine: 'firefox', gl: 'llvmpipe', antialias: false },
  { name: 'firefox softpipe', engine: 'firefox', gl: 'softpipe', antialias: true },
  { name: 'firefox softpipe aa=0', engine: 'firefox', gl: 'softpipe', antialias: false },
];

/** The setups of `engines` (ENGINES names) or of their SETUPS names. */
export function setupsFor(names) {
  const found = SETUPS.filter((s) => names.includes(s.name) || (names.includes(s.engine) && s.antialias && s.gl !== 'softpipe'));
  const unknown = names.filter((n) => !SETUPS.some((s) => s.name === n || s.engine === n));
  if (unknown.length) throw new Error(`calibration: unknown setup "${unknown[0]}" (known: ${SETUPS.map((s) => s.name).join(', ')})`);
  return found;
}

/**
 * calibrate({ setups (SETUPS entries; default: `engines`' own), engines, sceneFile, root, onEngine,
 * imagesDir, naming, combos }) -> { size, versions, renderers, rows, naming }: one row per setup,
 * page, candidate and scene: { engine (the setup's name), page, scene, candidate, correct, meant (a
 * wrong variant's scene meant to catch it), offShare, meanDiff, limits, pass }. References:
 * Chromium's render of the solution with multisampling, as the kit's self-check has them; `limits`
 * and `pass` are the self-check's (limitsFor, compareFor). `imagesDir`: every render is also
 * written there as <setup>/<page>/<scene>/<candidate>.png. `naming` ('all': every entry drawn, and
 * `combos`; true: those of the table): also what the self-check names each wrong candidate, from the signatures the kit
 * builder makes of the references' renders, one nameCandidate() row per setup and candidate.
 */
export async function calibrate({
  engines = ['chromium'],
  setups = setupsFor(engines),
  sceneFile = DEFAULT_SCENES,
  root = REPO_ROOT,
  onEngine = () => {},
  imagesDir = null,
  naming = false,
  combos = [],
} = {}) {
  const scenes = loadScenes([sceneFile]);
  parseSize(scenes.size);
  const reference = SETUPS[0];
  const order = [reference, ...setups.filter((s) => s.name !== reference.name)];
  const references = {};
  const signatures = {};
  const rows = [];
  const named = [];
  const versions = {};
  const renderers = {};
  for (const setup of order) {
    if (!ENGINES.includes(setup.engine)) throw new Error(`calibration: unknown engine "${setup.engine}" (known: ${ENGINES.join(', ')})`);
    const params = { size: scenes.size, ui: '0', lang: 'en', ...(setup.antialias ? {} : { antialias: '0' }) };
    const session = await startLab({ engine: setup.engine, ...(setup.gl ? { gl: setup.gl } : {}) });
    try {
      versions[setup.name] = session.version;
      for (const [key, list] of Object.entries(scenes.pages)) {
        const page = `${key}.html`;
        const opened = await openPage(session, page, params);
        try {
          const { renderer, drawn } = await drawAll(opened, page, list, root, { naming, combos });
          renderers[setup.name] = renderer;
          const limits = limitsFor(renderers[reference.name], renderer, { antialias: setup.antialias, lesson: key });
          for (const { candidate, scene, image } of drawn) {
            if (setup === reference && candidate.name === 'solution') references[`${key}/${scene.name}`] = image;
          }
          if (naming && setup === reference) signatures[key] = pageSignatures(page, drawn, references);
          if (imagesDir) {
            for (const { candidate, scene, png } of drawn) {
              const dir = path.join(imagesDir, setup.name, key, scene.name);
              fs.mkdirSync(dir, { recursive: true });
              fs.writeFileSync(path.join(dir, `${candidate.name}.png`), png);
            }
          }
          if (!setups.includes(setup)) continue;
          const judged = judgeDrawn({ setup: setup.name, key, drawn, references, limits, signatures: naming && signatures[key] });
          rows.push(...judged.rows);
          named.push(...judged.named);
        } finally {
          await opened.close();
        }
      }
    } finally {
      await session.close();
    }
    onEngine(setup.name);
  }
  if (imagesDir) fs.writeFileSync(path.join(imagesDir, MADE_BY), `${JSON.stringify({ versions, renderers }, null, 2)}\n`);
  return { size: scenes.size, versions, renderers, rows, naming: named, signatures };
}
