// The pure parts of the report, the feedback pages and the scene links: the histogram's bins,
// a scene's note in a language, a scene's link parameters, a feedback page's name, and the
// mistakes counted over a class (histogram, mistakeCounts, sceneNote, sceneParams, feedbackBaseName);
// and report.html as a function of the class alone, never of how busy the machine was.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { histogram, mistakeCounts } from '../../course/grade/report/summary.js';
import { sceneNote } from '../../lesson/scene-note.js';
import { lessonUrl, sceneParams } from '../../lesson/url.js';
import { feedbackBaseName } from '../../course/feedback/write.js';
import { reportHtml } from '../../course/grade/report.js';
import { readDiagnosis } from '../../course/grade/diagnosis-read.js';
import { reportClass } from '../fixtures/report-class.js';

test('the histogram counts [0, 10) … [90, 100) and 100 apart', () => {
  const counts = histogram([0, 9.99, 10, 55.5, 99.9, 100, 100]);
  assert.deepEqual(counts, [2, 1, 0, 0, 0, 1, 0, 0, 0, 1, 2]);
});

for (const [note, lang, expected] of [
  [{ es: 'esfera gris', en: 'grey sphere' }, 'es', 'esfera gris'],
  [{ es: 'esfera gris', en: 'grey sphere' }, 'en', 'grey sphere'],
  [{ en: 'grey sphere' }, 'es', 'grey sphere'],
  ['one text', 'es', 'one text'],
  ['', 'en', ''],
  [undefined, 'en', ''],
]) {
  test(`a scene's note ${JSON.stringify(note)} in ${lang}: ${JSON.stringify(expected)}`, () =>
    assert.equal(sceneNote(note, lang), expected));
}

test("a scene's link: its parameters, the grading size, the panel on, the language, the inspector's keys", () => {
  const scene = { name: 'side-light', params: { axes: '0', camera: '1.8,-1.8,0', roughness: '-3' } };
  assert.equal(
    lessonUrl('.', 'phong.html', sceneParams(scene, { size: '256x256', lang: 'es', inspect: { inspect: 'vNormal', inspectAs: 'length' } })),
    './phong.html?axes=0&camera=1.8%2C-1.8%2C0&roughness=-3&inspect=vNormal&inspectAs=length&size=256x256&ui=1&lang=es',
  );
  assert.equal(
    lessonUrl('..', 'phong.html', sceneParams(scene, { size: '256x256', lang: 'en' })),
    '../phong.html?axes=0&camera=1.8%2C-1.8%2C0&roughness=-3&size=256x256&ui=1&lang=en',
  );
});

for (const [graded, expected] of [
  [{ id: 'h001', group: 7, file: 'in/x.zip' }, 'VID_practica03_Grupo07'],
  [{ id: 'h002', group: 123, file: 'in/x.zip' }, 'VID_practica03_Grupo123'],
  [{ id: 'h003', group: null, file: 'in/entrega final.zip' }, 'entrega final'],
]) {
  test(`a feedback page's name: ${expected}`, () => assert.equal(feedbackBaseName(graded), expected));
}

test('each named mistake is counted once per group, most groups first, and read through the accessor', () => {
  const out = fs.mkdtempSync(path.join(os.tmpdir(), 'shader-lab-report-parts-'));
  try {
    const { graded, lessons } = reportClass(out, 12);
    const counts = mistakeCounts(graded, lessons);
    for (const { mistake, groups } of counts) {
      const expected = graded.filter((g) =>
        lessons.some((p) =>
          readDiagnosis(g.pages[p])
            ?.matches.flat()
            .some((m) => m.id === mistake.id),
        ),
      );
      assert.deepEqual(groups, expected, mistake.id);
    }
    assert.ok(counts.every((c, i) => i === 0 || counts[i - 1].groups.length >= c.groups.length));
  } finally {
    fs.rmSync(out, { recursive: true, force: true });
  }
});

// How often a browser was restarted depends on the machine's load (a step over --timeout is
// retried and draws the same pixels): given to the report, it made two gradings of one class differ.
test('report.html is the same bytes however often the run restarted a browser', () => {
  const out = fs.mkdtempSync(path.join(os.tmpdir(), 'shader-lab-report-parts-'));
  try {
    const { graded, scenes, lessons } = reportClass(out, 6);
    const html = (restarts) => reportHtml({ graded, scenes, out, lessons, lang: 'en', restarts });
    assert.equal(html(3), html(0));
    assert.equal(html(3), reportHtml({ graded, scenes, out, lessons, lang: 'en' }));
  } finally {
    fs.rmSync(out, { recursive: true, force: true });
  }
});
