// The instructor's Moodle round trip, at the edge of a class's grading (gradeClass). Before
// grading: the worksheet read (so a wrong one fails in a second, not after the renders) and
// Moodle's "Download all submissions" zips turned into hand-ins with their submissions. After,
// from the grader's results: each hand-in named by its people (for the similarity page and the
// feedback), the grading worksheet filled (grading/worksheet.csv), and the feedback pages for
// "Upload multiple feedback files in a zip" (grading/feedback.zip and grading/feedback/). Nothing
// is opened again: the grader returns what it opened. A hand-in the download did not give back
// gets no grade and a comment that does not blame the student.
import fs from 'node:fs';
import path from 'node:path';
import { feedbackHtml } from '../feedback/page.js';
import { feedbackBaseName, FEEDBACK_NAMES } from '../feedback/write.js';
import { expandBulks } from './submissions.js';
import { readWorksheet, writeWorksheet, gradeCell } from './worksheet.js';
import { matchParticipants } from './match.js';
import { commentHtml, severalHtml, unreadHtml, unreadReason } from './comment.js';
import { writeFeedbackFiles } from './feedback-files.js';

/** The grading worksheet at `worksheet`, read and checked (readWorksheet). */
export function readSheet(worksheet) {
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
function fillWorksheet({ sheet, match, peopleOf, out, lang, scenes }) {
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
        html: feedbackHtml({ graded: shown, people: peopleOf.get(h.graded) ?? [], lang, scenes, fileName: FEEDBACK_NAMES[lang] }),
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
 * openMoodle({ opened, sheet, out, lang }) -> { handins, notes, after(result) }. `sheet`: readSheet()'s, or null; `opened`:
 * the grader's openInputs()'s; `handins` are its hand-ins with each bulk download
 * unpacked into out/moodle/submissions/, for the grader; `notes` what the instructor is told
 * about the download. after(grade()'s result) -> { label(graded) (the people a hand-in is
 * for, else its submission folder or file), feedbackName(graded) (a page without the worksheet is
 * named by its participant, the folder's name and id, as in the feedback zip), fill() } where fill() writes the worksheet and the
 * feedback zip and returns { worksheet, feedback, filled, kept, unmatched }, or is null without
 * a worksheet (a folder's number may then be a group's: there is nothing to upload).
 */
export async function openMoodle({ opened, sheet = null, out, lang }) {
  fs.mkdirSync(out, { recursive: true });
  const { handins, submissions, notes } = await expandBulks(opened.handins, path.join(out, 'moodle', 'submissions'), opened.pages.kit);
  return {
    handins,
    notes,
    after(result) {
      const graded = result.graded.map((g, i) => ({ graded: g, file: path.resolve(g.file), submission: submissions[i] }));
      const match = sheet ? matchParticipants(graded, sheet) : null;
      const peopleOf = new Map();
      for (const [, list] of match?.byParticipant ?? [])
        for (const h of list)
          peopleOf.set(h.graded, [...(peopleOf.get(h.graded) ?? []), h.person.fullname || `Participant ${h.person.participantId}`]);
      const byGraded = new Map(graded.map((h) => [h.graded, h]));
      const label = (g) =>
        (peopleOf.get(g) ?? (byGraded.get(g).submission ? [byGraded.get(g).submission.name] : [path.basename(g.file)])).join(', ');
      const feedbackName = (g) => {
        const s = byGraded.get(g).submission;
        return s ? [s.name, s.id].filter((part) => part !== null && part !== undefined && part !== '').join('_') : feedbackBaseName(g);
      };
      return {
        label,
        feedbackName,
        fill: sheet ? () => fillWorksheet({ sheet, match, peopleOf, out, lang, scenes: result.scenes }) : null,
      };
    },
  };
}
