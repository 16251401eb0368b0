// The instructor's Moodle round trip at the edge of the grader (course/grade/grade.js). Before
// grading: the worksheet read (so a wrong one fails in a second, not after the renders) and
// Moodle's "Download all submissions" zips turned into hand-ins with their submissions
// (course/moodle/submissions.js). After, from the grader's results: grading/similarity.html with
// each hand-in named by its people, the grading worksheet filled (grading/worksheet.csv), and the
// feedback pages for "Upload multiple feedback files in a zip" (grading/feedback.zip and
// grading/feedback/). Nothing is opened again: the grader returns what it opened. A hand-in the
// download did not give back (course/moodle/submissions.js) gets no grade and a comment that
// does not blame the student (course/moodle/comment.js).
import fs from 'node:fs';
import path from 'node:path';
import { grade as runGrader, REPO_ROOT } from '../grade/grade.js';
import { openInputs } from '../grade/handins.js';
import { strings } from '../feedback/i18n.js';
import { feedbackHtml } from '../feedback/page.js';
import { writeFeedbackPages } from '../feedback/write.js';
import { writeSimilarity } from '../similarity/write.js';
import { expandBulks } from './submissions.js';
import { readWorksheet, writeWorksheet, gradeCell } from './worksheet.js';
import { matchParticipants } from './match.js';
import { commentHtml, severalHtml, unreadHtml, unreadReason } from './comment.js';
import { writeFeedbackFiles } from './feedback-files.js';

function readSheet(worksheet) {
  let bytes;
  try {
    bytes = fs.readFileSync(worksheet);
  } catch (err) {
    throw new Error(`roundtrip: cannot read the worksheet ${worksheet} (${err.code}); download it with "Download grading worksheet"`, {
      cause: err,
    });
  }
  return readWorksheet(bytes);
}

/** The worksheet filled from the matched hand-ins, and the feedback zip; returns what moodle reports. */
function fillWorksheet({ sheet, match, peopleOf, out, lang }) {
  const fills = new Map();
  const pages = [];
  const maxGrade = sheet.columns.maxGrade;
  for (const row of sheet.rows) {
    const list = row.participantId === null ? null : match.byParticipant.get(row.participantId);
    if (!list) continue;
    if (list.length > 1) {
      fills.set(row.participantId, { grade: null, comment: severalHtml(list.length, lang) });
    } else if (list[0].submission?.unread) {
      // Damaged in the instructor's download, not by the student: no grade, and no blame.
      fills.set(row.participantId, { grade: null, comment: unreadHtml(lang) });
    } else {
      const { graded } = list[0];
      // A hand-in the grader could not open gets no grade: a 0 is the instructor's decision.
      fills.set(row.participantId, {
        grade: graded.rejected ? null : gradeCell(graded.total, row.cells[maxGrade], sheet.language),
        comment: commentHtml(graded, lang),
      });
    }
    for (const h of list) {
      const shown = h.submission?.unread ? { ...h.graded, rejected: unreadReason(lang) } : h.graded;
      pages.push({
        fullname: h.person.fullname,
        participantId: row.participantId,
        html: feedbackHtml({ graded: shown, people: peopleOf.get(h.graded) ?? [], lang }),
      });
    }
  }
  const sheetOut = path.join(out, 'worksheet.csv');
  fs.writeFileSync(sheetOut, writeWorksheet(sheet, fills));
  const zipFile = path.join(out, 'feedback.zip');
  writeFeedbackFiles(pages, { dir: path.join(out, 'feedback'), zipFile, lang });
  const filled = [...fills.values()].filter((f) => f.grade !== null).length;
  return {
    worksheet: sheetOut,
    feedback: zipFile,
    filled,
    kept: sheet.rows.filter((r) => r.participantId !== null).length - filled,
    unmatched: match.unmatched.map((h) => h.graded.file),
  };
}

/**
 * gradeForMoodle({ inputs | opened, out, worksheet, lang, ...grade() options }) -> grade()'s
 * result plus `moodle`: { worksheet, feedback, similarity (paths written), filled, kept,
 * unmatched, notes }. `opened`: course/grade/handins.js openInputs()'s, when the caller opened
 * the inputs already (tools/grade.js does, to see whether any is a bulk download).
 */
export async function gradeForMoodle({
  inputs,
  opened = null,
  out = 'grading',
  worksheet = null,
  lang = 'es',
  root = REPO_ROOT,
  grade = runGrader,
  ...options
}) {
  strings(lang);
  out = path.resolve(out);
  if (worksheet && path.resolve(worksheet) === path.join(out, 'worksheet.csv')) {
    throw new Error(`roundtrip: the worksheet ${worksheet} would be overwritten by the filled one; keep the download outside ${out}`);
  }
  const sheet = worksheet ? readSheet(worksheet) : null;
  opened ??= await openInputs(inputs, root);
  fs.mkdirSync(out, { recursive: true });
  const { handins, submissions, notes } = await expandBulks(opened.handins, path.join(out, 'moodle', 'submissions'), opened.pages.kit);
  const result = await grade({ ...options, opened: { pages: opened.pages, handins }, out, root });
  const graded = result.graded.map((g, i) => ({ graded: g, file: path.resolve(g.file), submission: submissions[i] }));

  // Each hand-in labelled by its people when the worksheet knows them, else by its folder or file.
  const match = sheet ? matchParticipants(graded, sheet) : null;
  const peopleOf = new Map();
  for (const [, list] of match?.byParticipant ?? [])
    for (const h of list)
      peopleOf.set(h.graded, [...(peopleOf.get(h.graded) ?? []), h.person.fullname || `Participant ${h.person.participantId}`]);
  const byGraded = new Map(graded.map((h) => [h.graded, h]));
  const label = (g) =>
    (peopleOf.get(g) ?? (byGraded.get(g).submission ? [byGraded.get(g).submission.name] : [path.basename(g.file)])).join(', ');
  const similarity = writeSimilarity({ out, graded: result.graded, kit: result.kit, label, outside: result.outside });

  const moodle = { similarity, worksheet: null, feedback: null, filled: 0, kept: 0, unmatched: [], notes };
  if (!sheet) {
    // Without the worksheet a folder's number may be a group's, not a participant's: no upload zip.
    moodle.feedback = writeFeedbackPages({ dir: path.join(out, 'feedback'), graded: result.graded, lang, people: (g) => [label(g)] });
    return { ...result, moodle };
  }
  return { ...result, moodle: { ...moodle, ...fillWorksheet({ sheet, match, peopleOf, out, lang }) } };
}
