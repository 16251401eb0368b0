// The instructor's Moodle round trip around the grader (course/grade/grade.js): Moodle's
// "Download all submissions" zip in, unpacked into grading/moodle/submissions/ and graded like
// any hand-ins; out, the grading worksheet filled (grading/worksheet.csv), the feedback pages
// for "Upload multiple feedback files in a zip" (grading/feedback.zip and grading/feedback/),
// and grading/similarity.html. The worksheet is read before grading starts, so a wrong one
// fails in a second, not after the renders.
import fs from 'node:fs';
import path from 'node:path';
import { grade as runGrader, REPO_ROOT } from '../grade/grade.js';
import { listHandins, openHandin } from '../grade/handins.js';
import { readKitPages } from '../kit/pages.js';
import { LESSONS } from '../../js/lessons.js';
import { findShaderTags } from '../../handin/shader-tags.js';
import { readBulk, unpackBulk } from './bulk.js';
import { readWorksheet, writeWorksheet, gradeCell } from './worksheet.js';
import { matchParticipants } from './match.js';
import { commentHtml, severalHtml } from './comment.js';
import { feedbackHtml } from './feedback.js';
import { writeFeedbackFiles, FEEDBACK_NAMES } from './feedback-files.js';
import { compareHandins } from './similarity.js';
import { similarityHtml } from './similarity-report.js';
import { strings } from './i18n.js';

/** The inputs with each bulk download among them replaced by its unpacked hand-ins. */
async function expandBulks(inputs, dir) {
  const files = [];
  const origins = new Map(); // hand-in file -> { submission, notes, bulk }
  const notes = [];
  fs.rmSync(dir, { recursive: true, force: true });
  for (const file of listHandins(inputs)) {
    const bulk = await readBulk(file);
    if (!bulk) {
      files.push(file);
      continue;
    }
    const target = path.join(dir, path.basename(file).replace(/\.zip$/i, '').replace(/[^\w.-]+/g, '_'));
    for (const s of bulk.skipped) notes.push(`${path.basename(file)}: ${s.name} skipped: ${s.why}`);
    for (const item of await unpackBulk(bulk, target)) {
      notes.push(...item.notes);
      if (!item.file) continue;
      files.push(item.file);
      origins.set(path.resolve(item.file), { submission: item.submission, bulk: file });
    }
  }
  return { files, origins, notes };
}

/** The student's shaders of each lesson page, at the lines of their own file, for similarity.js. */
async function studentSources(file, kit) {
  const handin = await openHandin(file, kit);
  if (handin.rejected) return null;
  const sources = {};
  for (const page of LESSONS) {
    const prepared = handin.pages[page];
    if (!prepared?.composed) continue;
    sources[page] = Object.fromEntries(findShaderTags(prepared.composed).filter((t) => t.id)
      .map((t) => [t.id, { text: t.text, firstLine: t.line + (prepared.lineDelta[t.stage] ?? 0) }]));
  }
  return sources;
}

const kitSources = (kit) => Object.fromEntries(LESSONS.map((page) => [page, Object.fromEntries(findShaderTags(kit[page]).filter((t) => t.id).map((t) => [t.id, { text: t.text, firstLine: t.line }]))]));

/**
 * gradeForMoodle({ inputs, out, worksheet, lang, ...grade() options }) -> grade()'s result plus
 * `moodle`: { worksheet, feedback, similarity (paths written), filled, kept, unmatched, notes }.
 */
export async function gradeForMoodle({ inputs, out = 'grading', worksheet = null, lang = 'es', root = REPO_ROOT, grade = runGrader, ...options }) {
  strings(lang);
  out = path.resolve(out);
  const sheetOut = path.join(out, 'worksheet.csv');
  if (worksheet && path.resolve(worksheet) === sheetOut) {
    throw new Error(`course/moodle/roundtrip.js: the worksheet ${worksheet} would be overwritten by the filled one; keep the download outside ${out}`);
  }
  let sheet = null;
  if (worksheet) {
    let bytes;
    try {
      bytes = fs.readFileSync(worksheet);
    } catch (err) {
      throw new Error(`course/moodle/roundtrip.js: cannot read the worksheet ${worksheet} (${err.code}); download it with "Download grading worksheet"`);
    }
    sheet = readWorksheet(bytes);
  }
  fs.mkdirSync(out, { recursive: true });
  const { files, origins, notes } = await expandBulks(inputs, path.join(out, 'moodle', 'submissions'));
  const result = await grade({ ...options, inputs: files, out, root });
  const { kit } = readKitPages(root);
  const handins = result.graded.map((graded) => ({ graded, file: path.resolve(graded.file), ...(origins.get(path.resolve(graded.file)) ?? { submission: null }) }));

  // Similarity: every hand-in that opened, labelled by its people when the worksheet knows them.
  const match = sheet ? matchParticipants(handins, sheet) : null;
  const peopleOf = new Map();
  for (const [, list] of match?.byParticipant ?? []) for (const h of list) peopleOf.set(h.graded, [...(peopleOf.get(h.graded) ?? []), h.person.fullname || `Participant ${h.person.participantId}`]);
  const label = (h) => (peopleOf.get(h.graded) ?? (h.submission ? [h.submission.name] : [path.basename(h.file)])).join(', ');
  const compared = [];
  for (const h of handins) {
    if (h.graded.rejected) continue;
    const sources = await studentSources(h.file, kit);
    if (sources) compared.push({ id: h.graded.id, label: label(h), sources });
  }
  const similarityFile = path.join(out, 'similarity.html');
  fs.writeFileSync(similarityFile, similarityHtml(compareHandins(compared, kitSources(kit)), compared.length));

  const moodle = { similarity: similarityFile, worksheet: null, feedback: null, filled: 0, kept: 0, unmatched: [], notes };
  const feedbackDir = path.join(out, 'feedback');
  if (!sheet) {
    // Without the worksheet a folder's number may be a group's, not a participant's: no upload zip.
    fs.rmSync(feedbackDir, { recursive: true, force: true });
    fs.mkdirSync(feedbackDir, { recursive: true });
    for (const h of handins) fs.writeFileSync(path.join(feedbackDir, `${h.graded.id}-${FEEDBACK_NAMES[lang]}`), feedbackHtml({ graded: h.graded, people: [label(h)], lang }));
    moodle.feedback = feedbackDir;
    return { ...result, moodle };
  }

  const fills = new Map();
  const pages = [];
  const maxGrade = sheet.columns.maxGrade;
  for (const row of sheet.rows) {
    const list = row.participantId === null ? null : match.byParticipant.get(row.participantId);
    if (!list) continue;
    if (list.length > 1) {
      fills.set(row.participantId, { grade: null, comment: severalHtml(list.length, lang) });
    } else {
      const { graded } = list[0];
      // A hand-in the grader could not open gets no grade: a 0 is the instructor's decision.
      fills.set(row.participantId, { grade: graded.rejected ? null : gradeCell(graded.total, row.cells[maxGrade], sheet.language), comment: commentHtml(graded, lang) });
    }
    for (const h of list) pages.push({ fullname: h.person.fullname, participantId: row.participantId, html: feedbackHtml({ graded: h.graded, people: peopleOf.get(h.graded) ?? [], lang }) });
  }
  fs.writeFileSync(sheetOut, writeWorksheet(sheet, fills));
  const zipFile = path.join(out, 'feedback.zip');
  writeFeedbackFiles(pages, { dir: feedbackDir, zipFile, lang });
  Object.assign(moodle, {
    worksheet: sheetOut,
    feedback: zipFile,
    filled: [...fills.values()].filter((f) => f.grade !== null).length,
    kept: sheet.rows.filter((r) => r.participantId !== null).length - [...fills.values()].filter((f) => f.grade !== null).length,
    unmatched: match.unmatched.map((h) => h.graded.file),
  });
  return { ...result, moodle };
}
