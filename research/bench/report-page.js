// The report's benchmark (npm run bench:report): how heavy the report page is
// and how fast Chromium opens it, for a grading folder (or a class graded for it, the grading
// benchmark's, buildClass), and whether the summary and the class table fit in
// the first two screens of a 1366×768 laptop.
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { pathToFileURL } from 'node:url';
import { launchBrowser, closeBrowser } from '../../infra/browser.js';
import { buildClass } from './grading-class.js';
import { grade } from '../../course/grade/grade.js';
import { sampleTreeCpu } from './process-cpu.js';

const SCREEN = { width: 1366, height: 768 };

function folderBytes(dir) {
  let total = 0;
  for (const entry of fs.readdirSync(dir, { withFileTypes: true })) {
    const file = path.join(dir, entry.name);
    total += entry.isDirectory() ? folderBytes(file) : fs.statSync(file).size;
  }
  return total;
}

/**
 * Measures `grading`/report.html `runs` times in one Chromium: { handins, bytes, imageBytes,
 * loads: [{ domContentLoaded, load } ms from navigation start], cpuPerOpen (CPU seconds of the
 * browser per opening, screenshots included), summaryBottom, tableBottom (px
 * from the top at 1366×768), screen }. `screenshot`: a file for the first screen.
 */
export async function measureReport({ grading, runs = 5, screenshot = null }) {
  const file = path.join(grading, 'report.html');
  const html = fs.readFileSync(file, 'utf8');
  const browser = await launchBrowser();
  try {
    const loads = [];
    let layout = null;
    // CPU seconds of the browser's processes over the openings: what a busy machine does not
    // inflate, unlike the wall clock.
    const cpu = sampleTreeCpu({ everyMs: 200 });
    for (let i = 0; i < runs; i++) {
      const page = await browser.newPage();
      await page.setViewport(SCREEN);
      await page.goto(pathToFileURL(file).href, { waitUntil: 'load' });
      loads.push(
        await page.evaluate(() => {
          const [n] = performance.getEntriesByType('navigation');
          return { domContentLoaded: n.domContentLoadedEventEnd, load: n.loadEventEnd };
        }),
      );
      if (i === 0) {
        layout = await page.evaluate(() => ({
          summaryBottom: document.querySelector('#summary').getBoundingClientRect().bottom + window.scrollY,
          tableBottom: document.querySelector('#grades').getBoundingClientRect().bottom + window.scrollY,
        }));
        if (screenshot) await page.screenshot({ path: screenshot });
      }
      await page.close();
    }
    const cpuPerOpen = cpu.stop() / runs;
    const imagesDir = path.join(grading, 'images');
    return {
      handins: (html.match(/<article>/g) ?? []).length,
      bytes: Buffer.byteLength(html),
      imageBytes: fs.existsSync(imagesDir) ? folderBytes(imagesDir) : 0,
      loads,
      cpuPerOpen,
      ...layout,
      screen: SCREEN,
    };
  } finally {
    await closeBrowser(browser);
  }
}

/** Grades a class of `count` hand-ins (the grading benchmark's) into a temporary folder; returns { grading, dispose() }. */
export async function gradeClass({ count, jobs = 2, lang = 'es' }) {
  const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'shader-lab-bench-report-'));
  buildClass(path.join(tmp, 'handins'), count);
  const grading = path.join(tmp, 'grading');
  await grade({ inputs: [path.join(tmp, 'handins')], out: grading, jobs, lang, workRoot: tmp, timeoutMs: 120_000 });
  return { grading, dispose: () => fs.rmSync(tmp, { recursive: true, force: true }) };
}

const median = (list) => [...list].sort((a, b) => a - b)[Math.floor(list.length / 2)];
const mb = (bytes) => (bytes / 1e6).toFixed(2);

/** The measurement as a markdown table. */
export function reportTable(m) {
  const load = median(m.loads.map((l) => l.load));
  const dcl = median(m.loads.map((l) => l.domContentLoaded));
  return [
    '| hand-ins | report.html MB | images MB | DOMContentLoaded ms (median) | load ms (median) | CPU s per opening | load average | summary ends px | table ends px | two screens px |',
    '|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|',
    `| ${m.handins} | ${mb(m.bytes)} | ${mb(m.imageBytes)} | ${dcl.toFixed(0)} | ${load.toFixed(0)} | ${m.cpuPerOpen.toFixed(2)} | ${os.loadavg()[0].toFixed(1)} | ${Math.round(m.summaryBottom)} | ${Math.round(m.tableBottom)} | ${2 * m.screen.height} |`,
  ].join('\n');
}
