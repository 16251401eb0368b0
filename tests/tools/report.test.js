// report.html and the feedback pages as people read them, in Chromium (one browser for all):
// the class table sorted and filtered by mouse and by keyboard, the dashboard at 1366×768 with
// nothing covered and the summary and the table in the first two screens, the images enlarged
// on a click, the language of --lang, no absolute path; the feedback pages named by group; and
// every scene link of the report and of the feedback opens the lesson page whose lab.state is
// the scene's parameters, for every public scene (the self-check's links: the kit's test).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { pathToFileURL } from 'node:url';
import { reportHtml } from '../../course/grade/report.js';
import { feedbackHtml } from '../../course/feedback/page.js';
import { writeFeedbackPages } from '../../course/feedback/write.js';
import { lessonKey } from '../../lesson/pages.js';
import { createSchema } from '../../js/params.js';
import { REPO_ROOT, startLab } from '../../infra/browser.js';
import { labContext, openLabPage } from '../../infra/open-page.js';
import { reportClass } from '../fixtures/report-class.js';

const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'shader-lab-report-test-'));
const out = path.join(tmp, 'grading');
const CLASS = 100;
const { graded, scenes, lessons } = reportClass(out, CLASS);
const SCREEN = { width: 1366, height: 768 };
const schema = createSchema();
let lab;
let page;

before(async () => {
  lab = await startLab({ root: REPO_ROOT });
  page = await (await labContext(lab.browser)).newPage();
  await page.setViewport(SCREEN);
  fs.writeFileSync(path.join(out, 'report.html'), reportHtml({ graded, scenes, out, lessons, lang: 'es', root: REPO_ROOT }));
  await page.goto(pathToFileURL(path.join(out, 'report.html')).href);
});
after(async () => {
  await page?.close();
  await lab?.close();
  fs.rmSync(tmp, { recursive: true, force: true });
});

const column = (i) => page.$$eval('#class-table tbody tr:not([hidden])', (rows, n) => rows.map((r) => Number(r.cells[n].dataset.v)), i);
const ascending = (list) => list.every((x, i) => i === 0 || list[i - 1] <= x);
const descending = (list) => list.every((x, i) => i === 0 || list[i - 1] >= x);

test('the table sorts by a header, by mouse and by keyboard', async () => {
  await page.click('#class-table thead button[data-key="total"]');
  assert.ok(ascending(await column(1)), 'a click sorts ascending');
  await page.click('#class-table thead button[data-key="total"]');
  assert.ok(descending(await column(1)), 'a second click sorts descending');
  assert.equal(await page.$eval('#class-table thead th:nth-child(2)', (th) => th.getAttribute('aria-sort')), 'descending');
  await page.focus('#class-table thead button[data-key="phong"]');
  await page.keyboard.press('Enter');
  assert.ok(ascending(await column(2)), 'Enter on the focused header sorts');
  await page.keyboard.press('Space');
  assert.ok(descending(await column(2)), 'Space sorts the other way');
  await page.keyboard.down('Shift');
  await page.keyboard.press('Tab');
  await page.keyboard.up('Shift');
  await page.keyboard.press('Enter');
  assert.ok(ascending(await column(1)), 'Shift+Tab reaches the header before, Enter sorts by it');
});

test('the table filters by text, typed after a click or reached with Tab', async () => {
  const name = graded.flatMap((g) => lessons.map((p) => g.pages[p].diagnosis?.matches[0]?.[0]?.name.es)).find(Boolean);
  const expected = graded.filter((g) => lessons.some((p) => g.pages[p].diagnosis?.matches[0]?.[0]?.name.es === name)).length;
  await page.click('#filter');
  await page.keyboard.type(name);
  const shown = await page.$$eval('#class-table tbody tr:not([hidden])', (rows) => rows.map((r) => r.textContent));
  assert.equal(shown.length, expected, `rows naming ${name}`);
  assert.ok(shown.every((text) => text.includes(name)));
  assert.match(await page.$eval('#shown', (e) => e.textContent), new RegExp(`^${expected} de ${CLASS}$`));
  await page.focus('#class-table thead button[data-key="group"]');
  await page.keyboard.down('Shift');
  await page.keyboard.press('Tab');
  await page.keyboard.up('Shift');
  assert.equal(await page.evaluate(() => document.activeElement.id), 'filter', 'Shift+Tab from the first header reaches the filter');
  await page.keyboard.down('Control');
  await page.keyboard.press('KeyA');
  await page.keyboard.up('Control');
  await page.keyboard.press('Backspace');
  assert.equal((await column(0)).length, CLASS, 'an empty filter shows every row');
});

test('at 1366×768 the summary and the table fit in two screens, nothing covered; a click enlarges a scene', async () => {
  await page.evaluate(() => window.scrollTo(0, 0));
  const shot = path.join(tmp, 'dashboard.png');
  await page.screenshot({ path: shot });
  const bottom = await page.$eval('#grades', (e) => e.getBoundingClientRect().bottom + window.scrollY);
  assert.ok(bottom <= 2 * SCREEN.height, `summary and table end at ${bottom} px`);
  assert.ok(
    await page.$eval('#summary', (e) => e.getBoundingClientRect().bottom <= window.innerHeight),
    'the summary fits the first screen',
  );
  const covered = await page.evaluate(() => {
    const targets = [
      '#summary h2',
      '.histogram',
      '.rates',
      '.mistakes-box h3',
      '#filter',
      '#class-table thead th',
      '#class-table tbody tr:first-child td',
    ];
    const bad = [];
    for (const selector of targets) {
      for (const el of document.querySelectorAll(selector)) {
        el.scrollIntoView({ block: 'nearest', inline: 'nearest' });
        const r = el.getBoundingClientRect();
        const hit = document.elementFromPoint(r.left + r.width / 2, r.top + Math.min(r.height / 2, 8));
        if (!(el === hit || el.contains(hit))) bad.push(`${selector} under ${hit?.tagName}.${hit?.className}`);
        if (r.right > document.documentElement.clientWidth) bad.push(`${selector} past the right edge`);
      }
    }
    window.scrollTo(0, 0);
    return bad;
  });
  assert.deepEqual(covered, []);
  await page.click('article button.zoom');
  assert.equal(await page.$$eval('#zoom[open] .big img', (list) => list.length), 3, 'reference, hand-in and difference');
  await page.keyboard.press('Escape');
  assert.equal(await page.$('#zoom[open]'), null, 'Escape closes the enlarged view');
});

test('only failing scenes are shown, the passing ones on demand; Spanish with es, English with en; no absolute path', () => {
  const es = fs.readFileSync(path.join(out, 'report.html'), 'utf8');
  const en = reportHtml({ graded, scenes, out, lessons, lang: 'en', root: REPO_ROOT });
  assert.match(es, /<html lang="es">[\s\S]*Resumen de la clase[\s\S]*Errores conocidos/);
  assert.match(en, /<html lang="en">[\s\S]*Class summary[\s\S]*Known mistakes/);
  assert.doesNotMatch(es, /Class summary|Known mistakes|passing scenes/);
  for (const html of [es, en]) {
    assert.doesNotMatch(html, /(href|src)="(\/|file:)/, 'every address relative');
    // A link may climb out of the grading folder to the repository, never name it from the root.
    const text = html.replace(/(\.\.\/)+/g, '');
    for (const absolute of [tmp, REPO_ROOT, os.tmpdir()]) assert.ok(!text.includes(absolute), `${absolute} in the report`);
  }
  const failing = graded.reduce((n, g) => n + lessons.reduce((m, p) => m + g.pages[p].scenes.filter((s) => !s.pass).length, 0), 0);
  const outside = es.replace(/<details class="passing">[\s\S]*?<\/details>/g, '');
  assert.equal((outside.match(/class="open"/g) ?? []).length, failing, 'one link per failing scene outside the folded lists');
});

test('feedback pages are named by group', () => {
  const dir = path.join(tmp, 'feedback');
  writeFeedbackPages({ dir, graded: graded.slice(0, 3), lang: 'es', people: () => [], scenes });
  assert.deepEqual(fs.readdirSync(dir).sort(), [
    'VID_practica03_Grupo01.html',
    'VID_practica03_Grupo02.html',
    'VID_practica03_Grupo03.html',
  ]);
});

// The links of a page (report or feedback) that open a scene, resolved as the page's own address would.
const links = (html, pageUrl) =>
  [...html.matchAll(/<a class="open" href="([^"]+)"/g)].map((m) => new URL(m[1].replace(/&amp;/g, '&'), pageUrl).href);

test('every link to a scene, in the report and the feedback, opens the page with the scene state', async () => {
  // The report as if it were written to a grading folder of the served repository; the
  // feedback page as if saved in the kit folder (the served root), as it says.
  const report = reportHtml({ graded, scenes, out: path.join(REPO_ROOT, 'grading'), lessons, lang: 'en', root: REPO_ROOT });
  const feedback = graded.map((g) => feedbackHtml({ graded: g, lang: 'es', scenes, fileName: 'f.html' })).join('\n');
  const all = new Set([...links(report, `${lab.baseUrl}/grading/report.html`), ...links(feedback, `${lab.baseUrl}/f.html`)]);
  // One page opened per scene (and one per inspector view): the other links to it must ask for
  // the same state but for the language.
  const opened = new Map();
  for (const href of all) {
    const url = new URL(href);
    const lesson = url.pathname.split('/').pop();
    const params = Object.fromEntries(url.searchParams);
    const own = Object.keys(params).filter((k) => !['size', 'ui', 'lang', 'inspect', 'inspectAs'].includes(k));
    const scene = scenes.pages[lessonKey(lesson)].find(
      (s) => Object.keys(s.params).length === own.length && own.every((k) => s.params[k] === params[k]),
    );
    assert.ok(scene, `${href} is a scene of ${lesson}`);
    assert.equal(params.size, scenes.size);
    assert.equal(params.ui, '1', 'the panel on');
    const key = `${lesson} ${scene.name}${params.inspect ? ` ${params.inspect}` : ''}`;
    const { lang, ...state } = params;
    if (opened.has(key)) {
      assert.deepEqual(opened.get(key), state, href);
      continue;
    }
    opened.set(key, state);
    const tab = await openLabPage(lab.browser, href);
    try {
      const shown = await tab.page.evaluate(() => window.lab.state);
      for (const [k, value] of Object.entries(params)) assert.deepEqual(shown[k], schema.read(k, value), `${href}: ${k}`);
    } finally {
      await tab.close();
    }
  }
  const scenesOpened = new Set([...opened.keys()].map((k) => k.split(' ').slice(0, 2).join(' ')));
  const every = Object.entries(scenes.pages).flatMap(([key, list]) => list.map((s) => `${key}.html ${s.name}`));
  assert.deepEqual([...scenesOpened].sort(), every.sort(), 'every public scene opened');
  assert.ok(
    [...all].some((h) => /inspect=vNormal/.test(h)),
    'a diagnosis that names a quantity opens the inspector on it',
  );
});
