// The Moodle round trip (course/moodle/): Moodle's names, the worksheet, its dates and the
// comments (commentLines) on their own, and downloads damaged as a whole; the
// similarity report (course/similarity/) on twenty independent hand-ins and a renamed copy, and
// on a class whose answers are alike with two hand-ins of the same text (no browser); then, in
// Chromium, three "Download all submissions" zips built from Moodle's naming (individual with an
// English worksheet, groups with a Spanish one, one with an entry damaged in the download)
// graded end to end, each zip and kit page read once; last the CLI, refusing damaged downloads.
import { describe, test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { spawnSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { zipSync, unzipSync, strToU8 } from 'fflate';
import { parse } from 'csv-parse/sync';
import { readKitPages } from '../../course/kit/pages.js';
import { shaderSources } from '../../lesson/shader-tags.js';
import { PAGES } from '../../lesson/pages.js';
import { formatReadme } from '../../lesson/readme.js';
import { parseSubmissionSegment, feedbackFolder } from '../../course/moodle/names.js';
import { readWorksheet, gradeCell, participantIdOf, WorksheetError } from '../../course/moodle/worksheet.js';
import { targetsOf, worksheetPeople } from '../../course/moodle/match.js';
import { commentLines } from '../../course/feedback/summary.js';
import { compareHandins } from '../../course/similarity/compare.js';
import { similarityHtml } from '../../course/similarity/report.js';
import { gradeClass } from '../../course/run.js';
import { openRenderer } from '../../course/grade/grade.js';
import { importableModified } from '../../course/moodle/dates.js';
import { damagedDownload, DamagedDownloadError } from '../../course/moodle/damaged.js';
import { unreadHtml } from '../../course/moodle/comment.js';
import { listZip } from '../../course/grade/archive.js';
import { strings } from '../../course/feedback/i18n.js';
import { submissionFolder, bulkZip, worksheetCsv, damageEntry, DAMAGED_DOWNLOADS } from '../fixtures/moodle-bulk.js';
import { independentVariants, renamedCopy, alikeClass, sameTextCopy } from '../fixtures/moodle-variants.js';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'shader-lab-moodle-test-'));
after(() => fs.rmSync(tmp, { recursive: true, force: true }));
const { solution, kit } = readKitPages(ROOT);
const LESSON_PAGES = ['phong.html', 'envMapping.html', 'normalMapping.html'];
const sourcesOf = (pages) => Object.fromEntries(LESSON_PAGES.map((p) => [p, shaderSources(pages[p])]));

describe('Moodle names, worksheet and comments', () => {
  const FOLDERS = [
    {
      who: 'Moodle 4.1 individual',
      args: { fullname: 'Ana García', uniqueid: 1001 },
      name: 'Ana García',
      id: 1001,
      folder: 'Ana García_1001_assignsubmission_file',
    },
    {
      who: "Moodle 4.1 name with _ and '",
      args: { fullname: "Jon_Smith O'Neil", uniqueid: 1004 },
      name: 'Jon Smith ONeil',
      id: 1004,
      folder: 'Jon Smith ONeil_1004_assignsubmission_file',
    },
    {
      who: 'Moodle 4.1 group',
      args: { group: 'Grupo A', groupid: 501 },
      name: 'Grupo A',
      id: 501,
      folder: 'Grupo A_501_assignsubmission_file',
    },
    {
      who: 'Moodle 3.x individual',
      args: { fullname: 'Ana García', uniqueid: 1001, moodle: '3.1' },
      name: 'Ana García',
      id: 1001,
      folder: 'Ana García_1001_assignsubmission_file_',
    },
    {
      who: 'Moodle 3.x group member',
      args: { fullname: 'Pablo Ruiz', uniqueid: 2003, group: 'Grupo B', moodle: '3.1' },
      name: 'Grupo B-Pablo Ruiz',
      id: 2003,
      folder: 'Grupo B-Pablo Ruiz_2003_assignsubmission_file_',
    },
  ];
  for (const f of FOLDERS) {
    test(`submission folder, ${f.who}: "${f.folder}"`, () => {
      const folder = submissionFolder(f.args);
      assert.equal(folder, f.folder);
      const parsed = parseSubmissionSegment(folder);
      assert.deepEqual(
        { name: parsed.name, id: parsed.id, plugin: parsed.plugin, rest: parsed.rest },
        { name: f.name, id: f.id, plugin: 'file', rest: '' },
      );
    });
  }
  test("flat files (folders off), the default group and names that are not Moodle's", () => {
    assert.deepEqual(parseSubmissionSegment('Ana García_1001_assignsubmission_file_VID_practica03_Grupo01.zip'), {
      prefix: 'Ana García_1001_assignsubmission_file',
      name: 'Ana García',
      id: 1001,
      plugin: 'file',
      rest: 'VID_practica03_Grupo01.zip',
    });
    assert.equal(parseSubmissionSegment('Default group_assignsubmission_file').id, null);
    for (const other of ['phong.html', 'VID_practica03_Grupo01.zip', 'Ana_x1_assignsubmission_file', '__MACOSX'])
      assert.equal(parseSubmissionSegment(other), null, other);
  });
  test("the feedback folder is one Moodle's importer splits into name, id, plugin", () => {
    const folder = feedbackFolder("Jon_Smith O'Neil", 1004);
    assert.equal(folder, 'Jon Smith ONeil_1004_assignfeedback_file');
    assert.deepEqual(folder.split('_', 5).slice(1), ['1004', 'assignfeedback', 'file']); // importziplib.php
  });

  const GRADES = [
    ['10.00', 83.3, 'en', '8.33'],
    ['10,00', 66.7, 'es', '6,67'],
    ['100.00', 100, 'en', '100.00'],
    ['10.0', 33.3, 'en', '3.3'],
    ['1.000,00', 50, 'es', '500,00'],
    ['10', 33.3, 'en', '3.33'],
    ['0.00', 50, 'en', null],
    ['', 50, 'es', null],
  ];
  for (const [max, total, lang, cell] of GRADES) {
    test(`grade ${total}/100 on a worksheet whose maximum is "${max}" (${lang}) -> ${JSON.stringify(cell)}`, () =>
      assert.equal(gradeCell(total, max, lang), cell));
  }
  test('participant identifiers as Moodle writes them (hiddenuser + uniqueid)', () => {
    assert.equal(participantIdOf('Participant 1001', 'Participant'), 1001);
    assert.equal(participantIdOf('Participante2001', 'Participante'), 2001);
    assert.equal(participantIdOf('Participant x', 'Participant'), null);
    assert.equal(participantIdOf('1001', 'Participant'), null);
  });

  const people = [{ uniqueid: 1, fullname: 'A', email: 'a@x', submitted: true }];
  const BAD = [
    {
      name: 'a French header',
      bytes: () => Buffer.from('Identifiant,Note,Dernière modification (note)\n"Participant 1",,\n'),
      expect: /not a Moodle grading worksheet's in English or Spanish/,
    },
    {
      name: 'a scale instead of points',
      bytes: () => Buffer.from(worksheetCsv({ lang: 'en', people, maxGrade: '10.00' }).bytes.toString().replace('Maximum Grade', 'Scale')),
      expect: /graded on a scale/,
    },
    {
      name: 'a Latin-1 file',
      bytes: () => Buffer.from(worksheetCsv({ lang: 'es', people, maxGrade: '10,00' }).bytes.toString('utf8'), 'latin1'),
      expect: /not UTF-8/,
    },
    { name: 'an empty file', bytes: () => Buffer.alloc(0), expect: /empty/ },
  ];
  for (const bad of BAD) {
    test(`a worksheet with ${bad.name} is refused, saying why`, () => {
      assert.throws(
        () => readWorksheet(bad.bytes()),
        (err) => err instanceof WorksheetError && bad.expect.test(err.message),
      );
    });
  }

  test('who a folder stands for: group by name, member by id (and their group), nobody', () => {
    const csv = worksheetCsv({
      lang: 'es',
      team: true,
      maxGrade: '10,00',
      people: [
        { uniqueid: 2001, fullname: 'Ana', email: 'a@x', group: 'Grupo A', submitted: true },
        { uniqueid: 2002, fullname: 'Bea', email: 'b@x', group: 'Grupo A', submitted: true },
        { uniqueid: 2003, fullname: 'Pablo', email: 'p@x', group: 'Grupo_B', submitted: true },
        { uniqueid: 2005, fullname: 'Sin', email: 's@x', group: 'Grupo predeterminado', submitted: true },
      ],
    });
    const sheet = readWorksheet(csv.bytes);
    const who = (folder) => targetsOf(parseSubmissionSegment(folder), worksheetPeople(sheet), sheet).map((p) => p.participantId);
    assert.deepEqual(who(submissionFolder({ group: 'Grupo A', groupid: 501 })), [2001, 2002]);
    assert.deepEqual(who(submissionFolder({ group: 'Grupo_B', groupid: 502 })), [2003]);
    assert.deepEqual(who(submissionFolder({ fullname: 'Bea', uniqueid: 2002, group: 'Grupo A', moodle: '3.1' })), [2001, 2002]);
    assert.deepEqual(who(submissionFolder({ fullname: 'Sin', uniqueid: 2005, moodle: '3.1' })), [2005]);
    assert.deepEqual(who(submissionFolder({ fullname: 'Nadie', uniqueid: 9999 })), []);
  });

  test('the comment names failing scenes with their pixel share and compile errors at their lines', () => {
    const graded = {
      rejected: '',
      total: 33.3,
      pages: {
        'phong.html': {
          score: 0,
          problem: '',
          compileErrors: ['raw'],
          shaderErrors: [{ stage: 'fragment', line: 88, message: "'m' : syntax error" }],
          scenes: [{ name: 'default', points: 2, pass: false, result: 'shader does not compile', offShare: null }],
        },
        'envMapping.html': {
          score: 100,
          problem: '',
          compileErrors: [],
          scenes: [{ name: 'default', points: 2, pass: true, result: 'pass', offShare: 0 }],
        },
        'normalMapping.html': {
          score: 0,
          problem: '',
          compileErrors: [],
          scenes: [
            { name: 'default', points: 2, pass: false, result: 'x', offShare: 0.198 },
            { name: 'cube', points: 1, pass: false, result: 'timed out twice — check this hand-in by hand', trouble: true, offShare: null },
          ],
        },
      },
    };
    assert.deepEqual(commentLines(graded, 'es'), [
      'Nota automática: 33,3 / 100',
      "phong.html: 0 / 100 (0 de 2 puntos). No compila: fragment shader, línea 88: 'm' : syntax error.",
      'envMapping.html: 100 / 100 (2 de 2 puntos).',
      'normalMapping.html: 0 / 100 (0 de 3 puntos). Fallan: default (19,8 % de píxeles distintos), cube (se colgó o falló dos veces; lo revisa el profesor).',
    ]);
    assert.match(
      commentLines(graded, 'en')[3],
      /Failing: default \(19\.8% of pixels off\), cube \(hung or failed twice; the instructor looks at it\)/,
    );
  });

  // "Last modified (grade)" as userdate() writes it (strftimedaydatetime; es: '%A, %d de %B de %Y, %H:%M').
  const DATES = [
    { cell: 'lunes, 3 de marzo de 2025, 10:15', lang: 'es', out: '2025-03-03 10:15', en: 'Monday, 3 March 2025, 10:15 AM' },
    {
      cell: 'miércoles, 17 de septiembre de 2025, 21:05',
      lang: 'es',
      out: '2025-09-17 21:05',
      en: 'Wednesday, 17 September 2025, 9:05 PM',
    },
    { cell: '1 de enero de 2026, 00:00', lang: 'es', out: '2026-01-01 00:00', en: 'Thursday, 1 January 2026, 12:00 AM' },
    { cell: 'Monday, 3 March 2025, 10:15 AM', lang: 'en', out: null },
    { cell: '-', lang: 'es', out: null },
    { cell: 'lunes, 3 de marzo de 2025', lang: 'es', out: null },
    { cell: 'lunes, 3 de marzp de 2025, 10:15', lang: 'es', out: null },
  ];
  for (const d of DATES) {
    test(`"Last modified (grade)" ${JSON.stringify(d.cell)} (${d.lang}) is written back as ${JSON.stringify(d.out)}`, () => {
      assert.equal(importableModified(d.cell, d.lang), d.out);
    });
  }
  // Moodle's importer reads the cell with PHP's strtotime() (importgradeslib.php, next()).
  const php = spawnSync('php', ['-v']).status === 0;
  test(
    "PHP's strtotime() reads the rewritten dates as the English ones and not the Spanish ones",
    { skip: !php && 'no php on this machine (Debian: apt-get install php-cli)' },
    () => {
      const dated = DATES.filter((d) => d.en);
      const code = `date_default_timezone_set('Europe/Madrid'); echo json_encode(array_map(fn ($s) => strtotime($s), json_decode($argv[1])));`;
      const run = spawnSync('php', ['-r', code, JSON.stringify(dated.flatMap((d) => [d.cell, d.out, d.en]))], { encoding: 'utf8' });
      assert.equal(run.status, 0, run.stderr);
      const times = JSON.parse(run.stdout);
      dated.forEach((d, i) => {
        const [spanish, rewritten, english] = times.slice(3 * i, 3 * i + 3);
        assert.equal(spanish, false, `${d.cell}: Moodle cannot read it`);
        assert.ok(Number.isInteger(rewritten) && rewritten === english, `${d.out}: ${rewritten}, ${d.en}: ${english}`);
      });
    },
  );

  for (const lang of ['es', 'en']) {
    test(`${lang}: the comment for a file the download did not give back blames the download, not the student`, () => {
      const comment = unreadHtml(lang);
      assert.match(
        comment,
        lang === 'es'
          ? /no se pudo leer de la descarga de Moodle del profesor.*El profesor lo revisará contigo/
          : /could not be read from the instructor(&#39;|')s Moodle download.*The instructor will check it with you/,
      );
      assert.doesNotMatch(comment, /zip|CRC|corrupt|could not be graded|No se pudo corregir/);
      assert.notEqual(comment, strings(lang).rejected('x'));
    });
  }
});

describe('similarity report (no browser)', () => {
  const kitSources = sourcesOf(kit);
  const variants = independentVariants(kitSources['phong.html'], 20);
  const handins = variants.map((v, i) => ({ id: `v${i}`, label: `independent ${i}`, sources: { ...kitSources, 'phong.html': v.shaders } }));
  handins.push({
    id: 'copy',
    label: 'copy of 7',
    sources: { ...kitSources, 'phong.html': renamedCopy(kitSources['phong.html'], variants[7]) },
  });
  handins.push({ id: 'kitA', label: 'kit A', sources: kitSources }, { id: 'kitB', label: 'kit B', sources: kitSources });
  const result = compareHandins(handins, kitSources);

  test('the twenty independent hand-ins really differ: no two share their choices', () => {
    assert.equal(new Set(variants.map((v) => JSON.stringify(v.choice))).size, 20);
    assert.ok(result.ranking.filter((p) => p.a.id.startsWith('v') && p.b.id.startsWith('v')).every((p) => p.score < 0.9));
  });
  test('the renamed copy is ranked first', () => {
    const [first, second] = result.ranking;
    assert.deepEqual(
      [first.a.id, first.b.id],
      ['v7', 'copy'],
      JSON.stringify(result.ranking.slice(0, 3).map((p) => [p.a.id, p.b.id, p.score])),
    );
    assert.ok(first.score > 0.95 && first.score > second.score + 0.15, `${first.score} vs ${second.score}`);
    assert.equal(result.pairs[0].a.id, 'v7');
  });
  test('the kit skeleton every hand-in shares is not counted', () => {
    const kitPair = result.ranking.find((p) => p.a.id === 'kitA' && p.b.id === 'kitB');
    assert.equal(kitPair.score, 0);
    assert.ok(!result.pairs.some((p) => p.a.id.startsWith('kit') || p.b.id.startsWith('kit')));
    // None of the copy's shared statements is the kit's (its sRGB functions, its declarations).
    const kitLines = new Set(
      kitSources['phong.html'].fragmentShader
        .split('\n')
        .map((l) => l.trim())
        .filter(Boolean),
    );
    const copyPair = result.pairs[0];
    const shown = copyPair.shared.map((s) => variants[7].shaders[s.id].split('\n')[s.left.first - 1].trim());
    assert.ok(shown.length > 10);
    assert.deepEqual(
      shown.filter((l) => kitLines.has(l) && !/^[{}]$/.test(l)),
      [],
    );
  });
});

describe('similarity in a class whose answers are alike (no browser)', () => {
  const kitSources = sourcesOf(kit);
  const alike = alikeClass(kitSources['phong.html'], 8, 3);
  const handins = alike.map((v, i) => ({ id: `a${i}`, label: `alike ${i}`, sources: { ...kitSources, 'phong.html': v.shaders } }));
  handins.push({ id: 'copy', label: 'copy of 3', sources: { ...kitSources, 'phong.html': sameTextCopy(alike[3]) } });
  const result = compareHandins(handins, kitSources);
  const isCopy = (p) => p.a.id === 'a3' && p.b.id === 'copy';

  test('every statement of the answer is common to the class, so no pair of different authors is listed', () => {
    assert.ok(result.excluded.common > 10);
    assert.ok(result.ranking.filter((p) => !p.identical).every((p) => p.score === 0));
    assert.deepEqual(
      result.pairs.filter((p) => !p.identical),
      [],
    );
  });
  test('the two hand-ins of the same text are listed first, with what only they share', () => {
    const [first] = result.pairs;
    assert.ok(first && isCopy(first), JSON.stringify(result.pairs.map((p) => [p.a.id, p.b.id])));
    assert.equal(first.identical, true);
    assert.equal(first.score, 1);
    const rare = first.rare.map((r) => `${r.kind}:${r.text}`);
    assert.ok(rare.includes(`comment:${alike[3].comment.replace(/^\/\/\s*/, '')}`), rare.join(', '));
    for (const role of ['N', 'V', 'L', 'H', 'd2']) assert.ok(rare.includes(`name:${alike[3].names[role]}`), `${role}: ${rare.join(', ')}`);
    assert.ok(
      first.rare.every((r) => r.holders === 2),
      'only the two hold them',
    );
    assert.ok(first.shared.length > 10, 'their statements are shown side by side');
  });
  test('identical textbook answers are listed too, after the pair whose shared traits are rarer', () => {
    const textbook = result.pairs.filter((p) => p.identical && !isCopy(p));
    assert.deepEqual(
      textbook.map((p) => [p.a.id, p.b.id]),
      [
        ['a8', 'a9'],
        ['a8', 'a10'],
        ['a9', 'a10'],
      ],
    );
    assert.ok(textbook.every((p) => p.weight < result.pairs[0].weight && p.rare.every((r) => r.holders === 3)));
    assert.equal(result.identical, 4);
  });
  test('the page says the copy is the same text and quotes what only the two share', () => {
    const html = similarityHtml(result, handins.length);
    assert.match(html, /alike 3 ↔ copy of 3: the same shader text/);
    assert.ok(html.includes(`<code>${alike[3].names.d2}</code> <span class="note">(only these two)</span>`));
  });
});

// ---- In Chromium: the round trip end to end, one scene per page to keep it short.
const SCENES = {
  size: '160x160',
  pages: {
    phong: [{ name: 'default', points: 2, params: {} }],
    envMapping: [{ name: 'default', points: 2, params: {} }],
    normalMapping: [{ name: 'default', points: 2, params: {} }],
  },
};
const readme = (group) =>
  strToU8(formatReadme({ group, authors: [{ name: `Autor ${group}`, hours: '6' }], decisions: 'Ninguna.', sources: 'El guion.' }));
const handinZip = (pages, group) =>
  zipSync({ ...Object.fromEntries(Object.entries(pages).map(([k, v]) => [k, strToU8(v)])), 'README.md': readme(group) });
const pick = (pages) => Object.fromEntries(LESSON_PAGES.map((p) => [p, pages[p]]));
const broken = () => ({
  ...pick(solution),
  'phong.html': solution['phong.html'].replace('float m = 1.0 / roughness;', 'float m = 1.0 / roughness'),
});

const EN_PEOPLE = [
  { uniqueid: 1001, fullname: 'Ana García', email: 'ana@example.org', submitted: true },
  { uniqueid: 1002, fullname: 'Luis Pérez', email: 'luis@example.org', submitted: true },
  { uniqueid: 1003, fullname: 'Marta Núñez', email: 'marta@example.org', submitted: false, comment: 'Sin entrega, habló conmigo' },
  { uniqueid: 1004, fullname: "Jon_Smith O'Neil", email: 'jon@example.org', submitted: true },
  { uniqueid: 1005, fullname: 'Eva Ruiz', email: 'eva@example.org', submitted: true },
];
const ES_PEOPLE = [
  { uniqueid: 2001, fullname: 'Ana Sanz', email: 'as@example.org', group: 'Grupo A', submitted: true },
  { uniqueid: 2002, fullname: 'Bea Gil', email: 'bg@example.org', group: 'Grupo A', submitted: true },
  { uniqueid: 2003, fullname: 'Pablo Ruiz', email: 'pr@example.org', group: 'Grupo B', submitted: true },
  { uniqueid: 2004, fullname: 'Carla Vidal', email: 'cv@example.org', group: 'Grupo C', submitted: false },
];
// Graded before (their "Last modified (grade)" holds a date): one whose file the download damaged.
const DAMAGED_PEOPLE = [
  { uniqueid: 3001, fullname: 'Irene Soto', email: 'is@example.org', submitted: true, marked: true },
  { uniqueid: 3002, fullname: 'Tomás Vera', email: 'tv@example.org', submitted: true, marked: true, grade: '5,00' },
];

describe('a download damaged as a whole (no browser)', () => {
  const download = bulkZip({
    [submissionFolder(EN_PEOPLE[0])]: { 'VID_practica03_Grupo01.zip': handinZip(pick(solution), 1) },
    [submissionFolder(EN_PEOPLE[1])]: { 'VID_practica03_Grupo02.zip': handinZip(pick(kit), 2) },
  });
  const handin = handinZip(pick(solution), 3);
  for (const [how, cut] of Object.entries(DAMAGED_DOWNLOADS)) {
    test(`${how}: yauzl refuses it; a download is told from a student's hand-in cut the same way`, async () => {
      const dir = fs.mkdtempSync(path.join(tmp, 'cut-'));
      const files = { download: path.join(dir, 'PRACTICA03-42.zip'), handin: path.join(dir, 'VID_practica03_Grupo03.zip') };
      fs.writeFileSync(files.download, cut(download));
      fs.writeFileSync(files.handin, cut(handin));
      for (const file of Object.values(files))
        await assert.rejects(listZip(new Uint8Array(fs.readFileSync(file))), /not a zip file|corrupt zip/);
      const error = damagedDownload(files.download, 'not a zip file');
      assert.ok(error instanceof DamagedDownloadError);
      assert.match(
        error.message,
        /PRACTICA03-42\.zip starts as Moodle's "Download all submissions" zip but cannot be read as a whole \(not a zip file\).*Download it again from Moodle/,
      );
      assert.equal(damagedDownload(files.handin, 'not a zip file'), null);
    });
  }
});

describe('the round trip in Chromium', () => {
  const runs = {};
  let renderer = null;
  after(() => renderer?.close());
  before(async () => {
    const scenesFile = path.join(tmp, 'scenes.json');
    fs.writeFileSync(scenesFile, JSON.stringify(SCENES));
    const enBulk = bulkZip({
      [submissionFolder(EN_PEOPLE[0])]: { 'VID_practica03_Grupo01.zip': handinZip(pick(solution), 1) },
      [submissionFolder(EN_PEOPLE[1])]: { 'VID_practica03_Grupo02.zip': handinZip(pick(kit), 2) },
      [submissionFolder(EN_PEOPLE[3])]: { 'VID_practica03_Grupo04.zip': strToU8('PK\u0003\u0004 truncated upload') },
      [submissionFolder(EN_PEOPLE[4])]: { 'phong.html': solution['phong.html'], 'envMapping.html': kit['envMapping.html'] },
    });
    const esBulk = bulkZip({
      [submissionFolder({ group: 'Grupo A', groupid: 501 })]: { 'VID_practica03_Grupo11.zip': handinZip(broken(), 11) },
      [submissionFolder({ group: 'Grupo B', groupid: 502 })]: { 'VID_practica03_Grupo12.zip': handinZip(pick(kit), 12) },
    });
    // Stored, so one bit flipped in Tomás's zip fails the entry's CRC check and nothing else.
    const damagedZip = handinZip(pick(solution), 22);
    const damagedBulk = damageEntry(
      bulkZip(
        {
          [submissionFolder(DAMAGED_PEOPLE[0])]: { 'VID_practica03_Grupo21.zip': handinZip(pick(solution), 21) },
          [submissionFolder(DAMAGED_PEOPLE[1])]: { 'VID_practica03_Grupo22.zip': damagedZip },
        },
        { level: 0 },
      ),
      damagedZip,
    );
    const specs = {
      en: { bulk: enBulk, sheet: worksheetCsv({ lang: 'en', people: EN_PEOPLE, maxGrade: '10.00' }) },
      es: {
        bulk: esBulk,
        sheet: worksheetCsv({ lang: 'es', team: true, people: ES_PEOPLE, maxGrade: '10,00', bom: true, eol: '\r\n', quoteAll: true }),
      },
      damaged: { lang: 'es', bulk: damagedBulk, sheet: worksheetCsv({ lang: 'es', people: DAMAGED_PEOPLE, maxGrade: '10,00' }) },
    };
    // The three classes graded one after another in one process, as a course tool grading its
    // classes would: one renderer (browsers, warm pages, references) for the three gradings. A
    // grading opening its own is the grade tests' path.
    renderer = await openRenderer({ sceneFiles: [scenesFile], jobs: 1, timeoutMs: 20_000, workRoot: tmp });
    for (const [name, spec] of Object.entries(specs)) {
      const lang = spec.lang ?? name;
      const dir = path.join(tmp, name);
      fs.mkdirSync(dir);
      const bulkFile = path.join(dir, `PRACTICA03-Práctica 03-${lang}-42.zip`);
      const sheetFile = path.join(dir, 'Grading worksheet.csv');
      fs.writeFileSync(bulkFile, spec.bulk);
      fs.writeFileSync(sheetFile, spec.sheet.bytes);
      const out = path.join(dir, 'grading');
      // Every file the round trip reads, counted (modules that import node:fs share this object).
      const reads = new Map();
      const { readFileSync } = fs;
      fs.readFileSync = (file, ...rest) => {
        if (typeof file === 'string') reads.set(path.resolve(file), (reads.get(path.resolve(file)) ?? 0) + 1);
        return readFileSync(file, ...rest);
      };
      let result;
      try {
        result = await gradeClass({
          inputs: [bulkFile],
          out,
          worksheet: sheetFile,
          lang,
          sceneFiles: [scenesFile],
          jobs: 1,
          timeoutMs: 20_000,
          workRoot: tmp,
          renderer,
          // The known mistakes are named in the English run's comments and pages; the Spanish
          // run, whose kit hand-in would draw the whole catalogue again, is about the worksheet.
          diagnose: name === 'en',
        });
      } finally {
        fs.readFileSync = readFileSync;
      }
      runs[name] = { result, out, spec, reads, bulkFile, sheetFile, written: fs.readFileSync(path.join(out, 'worksheet.csv')) };
    }
  });

  test('nothing is read twice: the bulk download, each hand-in in it, the control, the worksheet and the kit pages once', () => {
    for (const lang of ['en', 'es']) {
      const { reads, bulkFile, sheetFile, result } = runs[lang];
      const zips = [...reads].filter(([file]) => /\.zip$/i.test(file));
      const handins = zips.filter(([file]) => file.includes(`${path.sep}submissions${path.sep}`));
      assert.equal(handins.length, result.rows.length, `${lang}: every hand-in read (${zips.map(([f]) => path.basename(f))})`);
      assert.deepEqual(
        zips.filter(([, n]) => n !== 1),
        [],
        `${lang}: zips read more than once`,
      );
      assert.equal(reads.get(path.resolve(bulkFile)), 1, `${lang}: the bulk download`);
      assert.equal(reads.get(path.resolve(sheetFile)), 1, `${lang}: the worksheet`);
      for (const page of PAGES) assert.equal(reads.get(path.join(ROOT, page)), 1, `${lang}: ${page}`);
    }
  });

  const cells = (run) => {
    const table = parse(run.written, { bom: true, relax_column_count: true });
    return { header: table[0], byId: Object.fromEntries(table.slice(1).map((r) => [r[0].replace(/\D+/g, ''), r])) };
  };
  const column = (header, name) => header.indexOf(name);

  test("English worksheet: each participant's grade and comment, the others untouched", () => {
    const { header, byId } = cells(runs.en);
    const g = column(header, 'Grade');
    const c = column(header, 'Feedback comments');
    assert.equal(byId[1001][g], '10.00');
    assert.match(byId[1001][c], /^Automatic grade: 100 \/ 100<br>phong\.html: 100 \/ 100 \(2 of 2 points\)\./);
    assert.equal(byId[1002][g], '0.00');
    assert.match(byId[1002][c], /phong\.html: 0 \/ 100 \(0 of 2 points\)\. Failing: default \(\d+(\.\d+)?% of pixels off\)/);
    assert.equal(byId[1003][g], '', 'nothing handed in: no grade');
    assert.equal(byId[1003][c], 'Sin entrega, habló conmigo', "and the instructor's comment is kept");
    assert.equal(byId[1004][g], '', 'a broken zip gets no 0 the instructor did not decide');
    assert.match(byId[1004][c], /could not be graded: not a zip file/);
    assert.equal(byId[1005][g], '3.33', 'loose files: phong right, envMapping the kit, normalMapping missing');
    assert.match(byId[1005][c], /normalMapping\.html: 0 \/ 100 \(0 of 2 points\)\. normalMapping\.html missing/);
  });

  test("Spanish group worksheet: every member gets the group's grade; BOM and CRLF kept", () => {
    const { header, byId } = cells(runs.es);
    const g = column(header, 'Calificación');
    const c = column(header, 'Comentarios de retroalimentación');
    assert.equal(byId[2001][g], '6,67');
    assert.equal(byId[2002][g], '6,67');
    assert.equal(byId[2001][c], byId[2002][c]);
    assert.match(byId[2001][c], /^Nota automática: 66,7 \/ 100<br>phong\.html: 0 \/ 100 \(0 de 2 puntos\)\. No compila/);
    // At the student's own line: just after the statement whose ";" was taken out.
    const line = Number(/No compila: fragment shader, línea (\d+)/.exec(byId[2001][c])?.[1]);
    const brokenPhong = broken()['phong.html'];
    const edited = brokenPhong.split('\n').findIndex((l) => l.includes('float m = 1.0 / roughness')) + 1;
    assert.ok(line > edited && line <= edited + 5, `line ${line}, edited ${edited}: ${byId[2001][c]}`);
    assert.equal(byId[2003][g], '0,00');
    assert.equal(byId[2004][g], '');
    assert.deepEqual([...runs.es.written.subarray(0, 3)], [0xef, 0xbb, 0xbf]);
    assert.ok(runs.es.written.includes('\r\n') && !/[^\r]\n/.test(runs.es.written.toString()), 'CRLF line endings throughout');
    assert.ok(!runs.en.written.includes('\r') && runs.en.written[0] !== 0xef, 'the English one: LF and no BOM, as it came');
  });

  for (const lang of ['en', 'es']) {
    test(`${lang}: the written worksheet equals the input but for the two filled columns`, () => {
      const before = parse(runs[lang].spec.sheet.bytes, { bom: true });
      const afterRows = parse(runs[lang].written, { bom: true });
      assert.deepEqual(afterRows[0], before[0], 'header and column order');
      assert.equal(afterRows.length, before.length);
      const names = lang === 'en' ? ['Grade', 'Feedback comments'] : ['Calificación', 'Comentarios de retroalimentación'];
      const filled = names.map((n) => before[0].indexOf(n));
      for (let r = 1; r < before.length; r++) {
        assert.deepEqual(
          afterRows[r].filter((_, i) => !filled.includes(i)),
          before[r].filter((_, i) => !filled.includes(i)),
          `row ${r}`,
        );
      }
      // A row nobody filled is the same bytes.
      const untouched = lang === 'en' ? 'Participant 1003' : 'Participante2004';
      const line = (buf) =>
        buf
          .toString('utf8')
          .split(/\r?\n/)
          .find((l) => l.includes(untouched));
      assert.equal(line(runs[lang].written), line(runs[lang].spec.sheet.bytes));
    });
  }

  test("feedback.zip: one folder per participant as Moodle's importer reads them, pages self-contained", () => {
    const en = unzipSync(fs.readFileSync(path.join(runs.en.out, 'feedback.zip')));
    assert.deepEqual(Object.keys(en).sort(), [
      'Ana García_1001_assignfeedback_file/practica03-feedback.html',
      'Eva Ruiz_1005_assignfeedback_file/practica03-feedback.html',
      'Jon Smith ONeil_1004_assignfeedback_file/practica03-feedback.html',
      'Luis Pérez_1002_assignfeedback_file/practica03-feedback.html',
    ]);
    const es = unzipSync(fs.readFileSync(path.join(runs.es.out, 'feedback.zip')));
    assert.deepEqual(Object.keys(es).sort(), [
      'Ana Sanz_2001_assignfeedback_file/practica03-retroalimentacion.html',
      'Bea Gil_2002_assignfeedback_file/practica03-retroalimentacion.html',
      'Pablo Ruiz_2003_assignfeedback_file/practica03-retroalimentacion.html',
    ]);
    const page = new TextDecoder().decode(en['Luis Pérez_1002_assignfeedback_file/practica03-feedback.html']);
    assert.equal(
      (page.match(/<img src="data:image\/png;base64,/g) ?? []).length,
      9,
      'reference, render and difference for the three scenes',
    );
    // Nothing outside the file but the links that reopen a scene on the student's own page, beside it in the kit.
    assert.doesNotMatch(page, /(src|href)="(?!data:|\.\/(phong|envMapping|normalMapping)\.html\?)/, 'nothing outside the file');
    assert.match(
      page,
      /<a class="open" href="\.\/(phong|envMapping|normalMapping)\.html\?[^"]*size=\d+x\d+&amp;ui=1&amp;lang=en"/,
      'a failing scene links to the page',
    );
    const spanish = new TextDecoder().decode(es['Ana Sanz_2001_assignfeedback_file/practica03-retroalimentacion.html']);
    assert.match(spanish, /<html lang="es">[\s\S]*Errores de compilación[\s\S]*Referencia \(solución\)[\s\S]*Tu imagen[\s\S]*Diferencia/);
  });

  test('grades.csv and the similarity page come with every run; the inputs are untouched', () => {
    assert.equal(runs.en.result.rows.length, 4);
    assert.equal(runs.es.result.rows.length, 2);
    assert.match(
      runs.en.result.rows.find((r) => r.file.includes('Ana García_1001')).file,
      /moodle\/submissions\/.*Ana García_1001_assignsubmission_file\/VID_practica03_Grupo01\.zip$/,
    );
    const html = fs.readFileSync(path.join(runs.en.out, 'similarity.html'), 'utf8');
    assert.match(html, /This page changes no grade/);
    assert.deepEqual(fs.readFileSync(path.join(tmp, 'en', 'Grading worksheet.csv')), runs.en.spec.sheet.bytes);
  });

  test('an entry the download damaged: the instructor is told, the student is not blamed, the grade stays empty', () => {
    const { result, out } = runs.damaged;
    const { header, byId } = cells(runs.damaged);
    const [g, c] = [column(header, 'Calificación'), column(header, 'Comentarios de retroalimentación')];
    assert.equal(byId[3001][g], '10,00', 'the other hand-in of the download is graded');
    assert.equal(byId[3002][g], '5,00', "the grade stays as it was: the instructor's to decide");
    assert.equal(byId[3002][c], unreadHtml('es'));
    assert.doesNotMatch(byId[3002][c], /zip|No se pudo corregir/);
    const row = result.rows.find((r) => r.file.includes('Tomás Vera_3002'));
    assert.match(
      row.reason,
      /could not be read from the download PRACTICA03-Práctica 03-es-42\.zip \(corrupt zip \(.*fails its CRC check.*\)\): the download is damaged there, not the student's file; download it again from Moodle, or ask the student for the file/,
    );
    assert.doesNotMatch(row.reason, /not a zip file/);
    assert.ok(!fs.existsSync(path.resolve(row.file)), 'no empty file written in its place');
    assert.ok(
      result.outputs.notes.some((n) =>
        /^Tomás Vera_3002_assignsubmission_file\/VID_practica03_Grupo22\.zip: could not be read from the download/.test(n),
      ),
      result.outputs.notes.join('\n'),
    );
    const csv = fs.readFileSync(path.join(out, 'grades.csv'), 'utf8');
    assert.match(csv, /could not be read from the download/);
    assert.doesNotMatch(csv, /not a zip file/);
    const page = new TextDecoder().decode(
      unzipSync(fs.readFileSync(path.join(out, 'feedback.zip')))['Tomás Vera_3002_assignfeedback_file/practica03-retroalimentacion.html'],
    );
    assert.match(page, /no se pudo leer de la descarga de Moodle del profesor/);
    assert.doesNotMatch(page, /not a zip|could not be read from the download/);
  });

  test('Spanish dates Moodle cannot read back are rewritten in the rows filled, and only there', () => {
    const before = parse(runs.damaged.spec.sheet.bytes, { bom: true });
    const afterRows = parse(runs.damaged.written, { bom: true });
    const m = before[0].indexOf('Última modificación (calificación)');
    assert.deepEqual(
      afterRows.slice(1).map((r) => r[m]),
      ['2025-03-03 10:15', '2025-03-03 10:15'],
    );
    const filled = ['Calificación', 'Comentarios de retroalimentación', 'Última modificación (calificación)'].map((n) =>
      before[0].indexOf(n),
    );
    for (let r = 1; r < before.length; r++)
      assert.deepEqual(
        afterRows[r].filter((_, i) => !filled.includes(i)),
        before[r].filter((_, i) => !filled.includes(i)),
      );
    assert.equal(before[1][m], 'lunes, 3 de marzo de 2025, 10:15', 'as Moodle wrote it');
  });
});

describe('the grade CLI with Moodle options', () => {
  const run = (args) =>
    spawnSync(process.execPath, [path.join(ROOT, 'tools/grade.js'), ...args], { cwd: ROOT, encoding: 'utf8', timeout: 60_000 });
  const CASES = [
    {
      name: "a worksheet that is not Moodle's",
      args: () => [tmp, '--worksheet', path.join(tmp, 'w.csv'), '--out', path.join(tmp, 'cli')],
      code: 1,
      stderr: /not a Moodle grading worksheet's in English or Spanish/,
    },
    { name: 'an unknown --lang', args: () => [tmp, '--lang', 'fr'], code: 2, stderr: /--lang es or en/ },
    {
      name: 'a worksheet where the filled one goes',
      args: () => [tmp, '--worksheet', path.join(tmp, 'cli', 'worksheet.csv'), '--out', path.join(tmp, 'cli')],
      code: 2,
      stderr: /--worksheet outside --out/,
    },
  ];
  // A download damaged as a whole stops the grading before it starts, with or without the worksheet.
  const download = bulkZip({
    [submissionFolder(EN_PEOPLE[0])]: { 'VID_practica03_Grupo01.zip': handinZip(pick(solution), 1) },
    [submissionFolder(EN_PEOPLE[1])]: { 'VID_practica03_Grupo02.zip': handinZip(pick(kit), 2) },
  });
  const cutFile = (how) => path.join(tmp, 'cut', `${how.replace(/\W+/g, '-')}`, 'PRACTICA03-Práctica 03-42.zip');
  const sheet = () => path.join(tmp, 'cut', 'Grading worksheet.csv');
  for (const how of Object.keys(DAMAGED_DOWNLOADS)) {
    CASES.push({
      name: `a download ${how}, with --worksheet`,
      args: () => [cutFile(how), '--worksheet', sheet(), '--out', path.join(tmp, 'cli')],
      code: 1,
      stderr:
        /PRACTICA03-Práctica 03-42\.zip starts as Moodle's "Download all submissions" zip but cannot be read as a whole \((not a zip file|corrupt zip).*\): it was cut short or damaged on the way\. Download it again from Moodle/,
    });
  }
  CASES.push({
    name: 'a download cut to 55 %, without --worksheet',
    args: () => [cutFile('cut to 55 %'), '--out', path.join(tmp, 'cli')],
    code: 1,
    stderr: /cannot be read as a whole/,
  });
  before(() => {
    fs.writeFileSync(path.join(tmp, 'w.csv'), 'Name,Mark\nAna,7\n');
    for (const [how, cut] of Object.entries(DAMAGED_DOWNLOADS)) {
      fs.mkdirSync(path.dirname(cutFile(how)), { recursive: true });
      fs.writeFileSync(cutFile(how), cut(download));
    }
    fs.writeFileSync(sheet(), worksheetCsv({ lang: 'en', people: EN_PEOPLE, maxGrade: '10.00' }).bytes);
  });
  for (const c of CASES) {
    test(`${c.name}: exit ${c.code}, before any grading`, () => {
      const result = run(c.args());
      assert.equal(result.status, c.code, result.stderr);
      assert.match(result.stderr, c.stderr);
      assert.ok(!fs.existsSync(path.join(tmp, 'cli', 'grades.csv')));
      assert.ok(!fs.existsSync(path.join(tmp, 'cli', 'worksheet.csv')));
    });
  }
});
