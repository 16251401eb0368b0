// The Moodle round trip (course/moodle/): Moodle's names, the worksheet and the comments
// (course/feedback/summary.js) on their own; the similarity report (course/similarity/) on twenty
// independent hand-ins and a renamed copy (no browser); then, in Chromium, two "Download all
// submissions" zips built from Moodle's naming (individual with an English worksheet, groups
// with a Spanish one) graded end to end, each zip and kit page read once.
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
import { shaderSources } from '../../handin/shader-tags.js';
import { PAGES } from '../../js/lessons.js';
import { formatReadme } from '../../handin/readme.js';
import { parseSubmissionSegment, feedbackFolder } from '../../course/moodle/names.js';
import { readWorksheet, gradeCell, participantIdOf, WorksheetError } from '../../course/moodle/worksheet.js';
import { targetsOf, worksheetPeople } from '../../course/moodle/match.js';
import { commentLines } from '../../course/feedback/summary.js';
import { compareHandins } from '../../course/similarity/compare.js';
import { gradeForMoodle } from '../../course/moodle/roundtrip.js';
import { submissionFolder, bulkZip, worksheetCsv } from '../fixtures/moodle-bulk.js';
import { independentVariants, renamedCopy } from '../fixtures/moodle-variants.js';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'shader-lab-moodle-test-'));
after(() => fs.rmSync(tmp, { recursive: true, force: true }));
const { solution, kit } = readKitPages(ROOT);
const LESSON_PAGES = ['phong.html', 'envMapping.html', 'normalMapping.html'];
const sourcesOf = (pages) => Object.fromEntries(LESSON_PAGES.map((p) => [p, shaderSources(pages[p])]));

describe('Moodle names, worksheet and comments', () => {
  const FOLDERS = [
    { who: 'Moodle 4.1 individual', args: { fullname: 'Ana García', uniqueid: 1001 }, name: 'Ana García', id: 1001, folder: 'Ana García_1001_assignsubmission_file' },
    { who: 'Moodle 4.1 name with _ and \'', args: { fullname: "Jon_Smith O'Neil", uniqueid: 1004 }, name: 'Jon Smith ONeil', id: 1004, folder: 'Jon Smith ONeil_1004_assignsubmission_file' },
    { who: 'Moodle 4.1 group', args: { group: 'Grupo A', groupid: 501 }, name: 'Grupo A', id: 501, folder: 'Grupo A_501_assignsubmission_file' },
    { who: 'Moodle 3.x individual', args: { fullname: 'Ana García', uniqueid: 1001, moodle: '3.1' }, name: 'Ana García', id: 1001, folder: 'Ana García_1001_assignsubmission_file_' },
    { who: 'Moodle 3.x group member', args: { fullname: 'Pablo Ruiz', uniqueid: 2003, group: 'Grupo B', moodle: '3.1' }, name: 'Grupo B-Pablo Ruiz', id: 2003, folder: 'Grupo B-Pablo Ruiz_2003_assignsubmission_file_' },
  ];
  for (const f of FOLDERS) {
    test(`submission folder, ${f.who}: "${f.folder}"`, () => {
      const folder = submissionFolder(f.args);
      assert.equal(folder, f.folder);
      const parsed = parseSubmissionSegment(folder);
      assert.deepEqual({ name: parsed.name, id: parsed.id, plugin: parsed.plugin, rest: parsed.rest }, { name: f.name, id: f.id, plugin: 'file', rest: '' });
    });
  }
  test('flat files (folders off), the default group and names that are not Moodle\'s', () => {
    assert.deepEqual(parseSubmissionSegment('Ana García_1001_assignsubmission_file_VID_practica03_Grupo01.zip'),
      { prefix: 'Ana García_1001_assignsubmission_file', name: 'Ana García', id: 1001, plugin: 'file', rest: 'VID_practica03_Grupo01.zip' });
    assert.equal(parseSubmissionSegment('Default group_assignsubmission_file').id, null);
    for (const other of ['phong.html', 'VID_practica03_Grupo01.zip', 'Ana_x1_assignsubmission_file', '__MACOSX']) assert.equal(parseSubmissionSegment(other), null, other);
  });
  test('the feedback folder is one Moodle\'s importer splits into name, id, plugin', () => {
    const folder = feedbackFolder('Jon_Smith O\'Neil', 1004);
    assert.equal(folder, 'Jon Smith ONeil_1004_assignfeedback_file');
    assert.deepEqual(folder.split('_', 5).slice(1), ['1004', 'assignfeedback', 'file']); // importziplib.php
  });

  const GRADES = [
    ['10.00', 83.3, 'en', '8.33'], ['10,00', 66.7, 'es', '6,67'], ['100.00', 100, 'en', '100.00'], ['10.0', 33.3, 'en', '3.3'],
    ['1.000,00', 50, 'es', '500,00'], ['10', 33.3, 'en', '3.33'], ['0.00', 50, 'en', null], ['', 50, 'es', null],
  ];
  for (const [max, total, lang, cell] of GRADES) {
    test(`grade ${total}/100 on a worksheet whose maximum is "${max}" (${lang}) -> ${JSON.stringify(cell)}`, () => assert.equal(gradeCell(total, max, lang), cell));
  }
  test('participant identifiers as Moodle writes them (hiddenuser + uniqueid)', () => {
    assert.equal(participantIdOf('Participant 1001', 'Participant'), 1001);
    assert.equal(participantIdOf('Participante2001', 'Participante'), 2001);
    assert.equal(participantIdOf('Participant x', 'Participant'), null);
    assert.equal(participantIdOf('1001', 'Participant'), null);
  });

  const people = [{ uniqueid: 1, fullname: 'A', email: 'a@x', submitted: true }];
  const BAD = [
    { name: 'a French header', bytes: () => Buffer.from('Identifiant,Note,Dernière modification (note)\n"Participant 1",,\n'), expect: /not a Moodle grading worksheet's in English or Spanish/ },
    { name: 'a scale instead of points', bytes: () => Buffer.from(worksheetCsv({ lang: 'en', people, maxGrade: '10.00' }).bytes.toString().replace('Maximum Grade', 'Scale')), expect: /graded on a scale/ },
    { name: 'a Latin-1 file', bytes: () => Buffer.from(worksheetCsv({ lang: 'es', people, maxGrade: '10,00' }).bytes.toString('utf8'), 'latin1'), expect: /not UTF-8/ },
    { name: 'an empty file', bytes: () => Buffer.alloc(0), expect: /empty/ },
  ];
  for (const bad of BAD) {
    test(`a worksheet with ${bad.name} is refused, saying why`, () => {
      assert.throws(() => readWorksheet(bad.bytes()), (err) => err instanceof WorksheetError && bad.expect.test(err.message));
    });
  }

  test('who a folder stands for: group by name, member by id (and their group), nobody', () => {
    const csv = worksheetCsv({ lang: 'es', team: true, maxGrade: '10,00', people: [
      { uniqueid: 2001, fullname: 'Ana', email: 'a@x', group: 'Grupo A', submitted: true },
      { uniqueid: 2002, fullname: 'Bea', email: 'b@x', group: 'Grupo A', submitted: true },
      { uniqueid: 2003, fullname: 'Pablo', email: 'p@x', group: 'Grupo_B', submitted: true },
      { uniqueid: 2005, fullname: 'Sin', email: 's@x', group: 'Grupo predeterminado', submitted: true },
    ] });
    const sheet = readWorksheet(csv.bytes);
    const who = (folder) => targetsOf(parseSubmissionSegment(folder), worksheetPeople(sheet), sheet).map((p) => p.participantId);
    assert.deepEqual(who(submissionFolder({ group: 'Grupo A', groupid: 501 })), [2001, 2002]);
    assert.deepEqual(who(submissionFolder({ group: 'Grupo_B', groupid: 502 })), [2003]);
    assert.deepEqual(who(submissionFolder({ fullname: 'Bea', uniqueid: 2002, group: 'Grupo A', moodle: '3.1' })), [2001, 2002]);
    assert.deepEqual(who(submissionFolder({ fullname: 'Sin', uniqueid: 2005, moodle: '3.1' })), [2005]);
    assert.deepEqual(who(submissionFolder({ fullname: 'Nadie', uniqueid: 9999 })), []);
  });

  test('the comment names failing scenes with their pixel share and compile errors at their lines', () => {
    const graded = { rejected: '', total: 33.3, pages: {
      'phong.html': { score: 0, problem: '', compileErrors: ['raw'], shaderErrors: [{ stage: 'fragment', line: 88, message: "'m' : syntax error" }], scenes: [{ name: 'default', points: 2, pass: false, result: 'shader does not compile', offShare: null }] },
      'envMapping.html': { score: 100, problem: '', compileErrors: [], scenes: [{ name: 'default', points: 2, pass: true, result: 'pass', offShare: 0 }] },
      'normalMapping.html': { score: 0, problem: '', compileErrors: [], scenes: [{ name: 'default', points: 2, pass: false, result: 'x', offShare: 0.198 }, { name: 'cube', points: 1, pass: false, result: 'timed out twice — check this hand-in by hand', trouble: true, offShare: null }] },
    } };
    assert.deepEqual(commentLines(graded, 'es'), [
      'Nota automática: 33,3 / 100',
      "phong.html: 0 / 100 (0 de 2 puntos). No compila: fragment shader, línea 88: 'm' : syntax error.",
      'envMapping.html: 100 / 100 (2 de 2 puntos).',
      'normalMapping.html: 0 / 100 (0 de 3 puntos). Fallan: default (19,8 % de píxeles distintos), cube (se colgó o falló dos veces; lo revisa el profesor).',
    ]);
    assert.match(commentLines(graded, 'en')[3], /Failing: default \(19\.8% of pixels off\), cube \(hung or failed twice; the instructor looks at it\)/);
  });
});

describe('similarity report (no browser)', () => {
  const kitSources = sourcesOf(kit);
  const variants = independentVariants(kitSources['phong.html'], 20);
  const handins = variants.map((v, i) => ({ id: `v${i}`, label: `independent ${i}`, sources: { ...kitSources, 'phong.html': v.shaders } }));
  handins.push({ id: 'copy', label: 'copy of 7', sources: { ...kitSources, 'phong.html': renamedCopy(kitSources['phong.html'], variants[7]) } });
  handins.push({ id: 'kitA', label: 'kit A', sources: kitSources }, { id: 'kitB', label: 'kit B', sources: kitSources });
  const result = compareHandins(handins, kitSources);

  test('the twenty independent hand-ins really differ: no two share their choices', () => {
    assert.equal(new Set(variants.map((v) => JSON.stringify(v.choice))).size, 20);
    assert.ok(result.ranking.filter((p) => p.a.id.startsWith('v') && p.b.id.startsWith('v')).every((p) => p.score < 0.9));
  });
  test('the renamed copy is ranked first', () => {
    const [first, second] = result.ranking;
    assert.deepEqual([first.a.id, first.b.id], ['v7', 'copy'], JSON.stringify(result.ranking.slice(0, 3).map((p) => [p.a.id, p.b.id, p.score])));
    assert.ok(first.score > 0.95 && first.score > second.score + 0.15, `${first.score} vs ${second.score}`);
    assert.equal(result.pairs[0].a.id, 'v7');
  });
  test('the kit skeleton every hand-in shares is not counted', () => {
    const kitPair = result.ranking.find((p) => p.a.id === 'kitA' && p.b.id === 'kitB');
    assert.equal(kitPair.score, 0);
    assert.ok(!result.pairs.some((p) => p.a.id.startsWith('kit') || p.b.id.startsWith('kit')));
    // None of the copy's shared statements is the kit's (its sRGB functions, its declarations).
    const kitLines = new Set(kitSources['phong.html'].fragmentShader.split('\n').map((l) => l.trim()).filter(Boolean));
    const copyPair = result.pairs[0];
    const shown = copyPair.shared.map((s) => variants[7].shaders[s.id].split('\n')[s.left.first - 1].trim());
    assert.ok(shown.length > 10);
    assert.deepEqual(shown.filter((l) => kitLines.has(l) && !/^[{}]$/.test(l)), []);
  });
});

// ---- In Chromium: the round trip end to end, one scene per page to keep it short.
const SCENES = { size: '160x160', pages: { phong: [{ name: 'default', points: 2, params: {} }], envMapping: [{ name: 'default', points: 2, params: {} }], normalMapping: [{ name: 'default', points: 2, params: {} }] } };
const readme = (group) => strToU8(formatReadme({ group, authors: [{ name: `Autor ${group}`, hours: '6' }], decisions: 'Ninguna.', sources: 'El guion.' }));
const handinZip = (pages, group) => zipSync({ ...Object.fromEntries(Object.entries(pages).map(([k, v]) => [k, strToU8(v)])), 'README.md': readme(group) });
const pick = (pages) => Object.fromEntries(LESSON_PAGES.map((p) => [p, pages[p]]));
const broken = () => ({ ...pick(solution), 'phong.html': solution['phong.html'].replace('float m = 1.0 / roughness;', 'float m = 1.0 / roughness') });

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

describe('the round trip in Chromium', () => {
  const runs = {};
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
    const specs = {
      en: { bulk: enBulk, sheet: worksheetCsv({ lang: 'en', people: EN_PEOPLE, maxGrade: '10.00' }) },
      es: { bulk: esBulk, sheet: worksheetCsv({ lang: 'es', team: true, people: ES_PEOPLE, maxGrade: '10,00', bom: true, eol: '\r\n', quoteAll: true }) },
    };
    for (const [lang, spec] of Object.entries(specs)) {
      const dir = path.join(tmp, lang);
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
        result = await gradeForMoodle({ inputs: [bulkFile], out, worksheet: sheetFile, lang, sceneFiles: [scenesFile], jobs: 1, timeoutMs: 20_000, workRoot: tmp });
      } finally {
        fs.readFileSync = readFileSync;
      }
      runs[lang] = { result, out, spec, reads, bulkFile, sheetFile, written: fs.readFileSync(path.join(out, 'worksheet.csv')) };
    }
  });

  test('nothing is read twice: the bulk download, each hand-in in it, the control, the worksheet and the kit pages once', () => {
    for (const lang of ['en', 'es']) {
      const { reads, bulkFile, sheetFile, result } = runs[lang];
      const zips = [...reads].filter(([file]) => /\.zip$/i.test(file));
      const handins = zips.filter(([file]) => file.includes(`${path.sep}submissions${path.sep}`));
      assert.equal(handins.length, result.rows.length, `${lang}: every hand-in read (${zips.map(([f]) => path.basename(f))})`);
      assert.deepEqual(zips.filter(([, n]) => n !== 1), [], `${lang}: zips read more than once`);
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

  test('English worksheet: each participant\'s grade and comment, the others untouched', () => {
    const { header, byId } = cells(runs.en);
    const g = column(header, 'Grade');
    const c = column(header, 'Feedback comments');
    assert.equal(byId[1001][g], '10.00');
    assert.match(byId[1001][c], /^Automatic grade: 100 \/ 100<br>phong\.html: 100 \/ 100 \(2 of 2 points\)\./);
    assert.equal(byId[1002][g], '0.00');
    assert.match(byId[1002][c], /phong\.html: 0 \/ 100 \(0 of 2 points\)\. Failing: default \(\d+(\.\d+)?% of pixels off\)/);
    assert.equal(byId[1003][g], '', 'nothing handed in: no grade');
    assert.equal(byId[1003][c], 'Sin entrega, habló conmigo', 'and the instructor\'s comment is kept');
    assert.equal(byId[1004][g], '', 'a broken zip gets no 0 the instructor did not decide');
    assert.match(byId[1004][c], /could not be graded: not a zip file/);
    assert.equal(byId[1005][g], '3.33', 'loose files: phong right, envMapping the kit, normalMapping missing');
    assert.match(byId[1005][c], /normalMapping\.html: 0 \/ 100 \(0 of 2 points\)\. normalMapping\.html missing/);
  });

  test('Spanish group worksheet: every member gets the group\'s grade; BOM and CRLF kept', () => {
    const { header, byId } = cells(runs.es);
    const g = column(header, 'Calificación');
    const c = column(header, 'Comentarios de retroalimentación');
    assert.equal(byId[2001][g], '6,67');
    assert.equal(byId[2002][g], '6,67');
    assert.equal(byId[2001][c], byId[2002][c]);
    assert.match(byId[2001][c], /^Nota automática: 66,7 \/ 100<br>phong\.html: 0 \/ 100 \(0 de 2 puntos\)\. No compila/);
    // At the student's own line: just after the statement whose ";" was taken out.
    const line = Number(/No compila: fragment shader, línea (\d+)/.exec(byId[2001][c])?.[1]);
    const edited = broken()['phong.html'].split('\n').findIndex((l) => l.includes('float m = 1.0 / roughness')) + 1;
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
        assert.deepEqual(afterRows[r].filter((_, i) => !filled.includes(i)), before[r].filter((_, i) => !filled.includes(i)), `row ${r}`);
      }
      // A row nobody filled is the same bytes.
      const untouched = lang === 'en' ? 'Participant 1003' : 'Participante2004';
      const line = (buf) => buf.toString('utf8').split(/\r?\n/).find((l) => l.includes(untouched));
      assert.equal(line(runs[lang].written), line(runs[lang].spec.sheet.bytes));
    });
  }

  test('feedback.zip: one folder per participant as Moodle\'s importer reads them, pages self-contained', () => {
    const en = unzipSync(fs.readFileSync(path.join(runs.en.out, 'feedback.zip')));
    assert.deepEqual(Object.keys(en).sort(), [
      'Ana García_1001_assignfeedback_file/practica03-feedback.html', 'Eva Ruiz_1005_assignfeedback_file/practica03-feedback.html',
      'Jon Smith ONeil_1004_assignfeedback_file/practica03-feedback.html', 'Luis Pérez_1002_assignfeedback_file/practica03-feedback.html',
    ]);
    const es = unzipSync(fs.readFileSync(path.join(runs.es.out, 'feedback.zip')));
    assert.deepEqual(Object.keys(es).sort(), ['Ana Sanz_2001_assignfeedback_file/practica03-retroalimentacion.html', 'Bea Gil_2002_assignfeedback_file/practica03-retroalimentacion.html', 'Pablo Ruiz_2003_assignfeedback_file/practica03-retroalimentacion.html']);
    const page = new TextDecoder().decode(en['Luis Pérez_1002_assignfeedback_file/practica03-feedback.html']);
    assert.equal((page.match(/<img src="data:image\/png;base64,/g) ?? []).length, 9, 'reference, render and difference for the three scenes');
    assert.doesNotMatch(page, /(src|href)="(?!data:)/, 'nothing outside the file');
    const spanish = new TextDecoder().decode(es['Ana Sanz_2001_assignfeedback_file/practica03-retroalimentacion.html']);
    assert.match(spanish, /<html lang="es">[\s\S]*Errores de compilación[\s\S]*Referencia \(solución\)[\s\S]*Tu imagen[\s\S]*Diferencia/);
  });

  test('grades.csv and the similarity page come with every run; the inputs are untouched', () => {
    assert.equal(runs.en.result.rows.length, 4);
    assert.equal(runs.es.result.rows.length, 2);
    assert.match(runs.en.result.rows.find((r) => r.file.includes('Ana García_1001')).file, /moodle\/submissions\/.*Ana García_1001_assignsubmission_file\/VID_practica03_Grupo01\.zip$/);
    const html = fs.readFileSync(path.join(runs.en.out, 'similarity.html'), 'utf8');
    assert.match(html, /This page changes no grade/);
    assert.deepEqual(fs.readFileSync(path.join(tmp, 'en', 'Grading worksheet.csv')), runs.en.spec.sheet.bytes);
  });
});

describe('the grade CLI with Moodle options', () => {
  const run = (args) => spawnSync(process.execPath, [path.join(ROOT, 'tools/grade.js'), ...args], { cwd: ROOT, encoding: 'utf8', timeout: 60_000 });
  const CASES = [
    { name: 'a worksheet that is not Moodle\'s', args: () => [tmp, '--worksheet', path.join(tmp, 'w.csv'), '--out', path.join(tmp, 'cli')], code: 1, stderr: /not a Moodle grading worksheet's in English or Spanish/ },
    { name: 'an unknown --lang', args: () => [tmp, '--lang', 'fr'], code: 2, stderr: /--lang es or en/ },
    { name: 'a worksheet where the filled one goes', args: () => [tmp, '--worksheet', path.join(tmp, 'cli', 'worksheet.csv'), '--out', path.join(tmp, 'cli')], code: 2, stderr: /--worksheet outside --out/ },
  ];
  before(() => fs.writeFileSync(path.join(tmp, 'w.csv'), 'Name,Mark\nAna,7\n'));
  for (const c of CASES) {
    test(`${c.name}: exit ${c.code}, before any grading`, () => {
      const result = run(c.args());
      assert.equal(result.status, c.code, result.stderr);
      assert.match(result.stderr, c.stderr);
      assert.ok(!fs.existsSync(path.join(tmp, 'cli', 'grades.csv')));
    });
  }
});
