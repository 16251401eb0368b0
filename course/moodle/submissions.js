// Before grading: the opened hand-ins (openHandins) with each Moodle "Download all
// submissions" zip among them replaced by the hand-ins it holds, each with the submission it came
// from (whose folder names the participant or group: the worksheet matching reads it). A bulk download is
// read from what opening it as a hand-in already read; its hand-ins are unpacked into
// grading/moodle/submissions/ and opened once each, like any other. A download that cannot be
// read as a whole stops the grading: what it holds is unknown, so no worksheet can be filled.
import fs from 'node:fs';
import path from 'node:path';
import { HANDIN_PATTERN } from '../../lesson/naming.js';
import { openHandins } from '../grade/handins.js';
import { readBulk, unpackBulk } from './bulk.js';
import { damagedDownload } from './damaged.js';

// A hand-in as the grader's openHandin returns it, refused for `why` without
// being written or opened.
function refusedHandin(file, why) {
  const match = HANDIN_PATTERN.exec(path.basename(file));
  return { file, group: match ? Number(match[1]) : null, rejected: why, warnings: [], pages: {}, readme: null };
}

/**
 * expandBulks(handins, dir, kitPages) -> { handins, submissions, notes }: `submissions[i]` is the
 * Moodle submission of `handins[i]` ({ prefix, name, id, ..., unread } or null for a hand-in given
 * as itself; `unread`: why its file could not be read out of the download, '' when it could),
 * `notes` what was skipped and why. Throws DamagedDownloadError for a download that starts as
 * Moodle's but cannot be read as a whole, before anything is unpacked.
 */
export async function expandBulks(opened, dir, kitPages) {
  // Every download read before anything is unpacked or graded: a damaged one makes all results partial.
  const bulks = [];
  for (const handin of opened) {
    const damaged = handin.rejected && !handin.bundle ? damagedDownload(handin.file, handin.rejected) : null;
    if (damaged) throw damaged;
    bulks.push(handin.bundle ? await readBulk(handin.file, handin.bundle) : null);
    delete handin.bundle; // the bytes it kept are needed no more
  }
  const handins = [];
  const submissions = [];
  const notes = [];
  fs.rmSync(dir, { recursive: true, force: true });
  for (const [i, handin] of opened.entries()) {
    const bulk = bulks[i];
    if (!bulk) {
      handins.push(handin);
      submissions.push(null);
      continue;
    }
    const download = path.basename(handin.file);
    const target = path.join(dir, download.replace(/\.zip$/i, '').replace(/[^\w.-]+/g, '_'));
    for (const s of bulk.skipped) notes.push(`${download}: ${s.name} skipped: ${s.why}`);
    for (const item of await unpackBulk(bulk, target)) {
      notes.push(...item.notes);
      if (!item.file) continue;
      if (item.unread) {
        const why =
          `could not be read from the download ${download} (${item.unread}): the download is damaged there, not the student's file; ` +
          'download it again from Moodle, or ask the student for the file; the worksheet leaves its grade to you';
        notes.push(`${item.submission.prefix}/${path.basename(item.file)}: ${why}`);
        handins.push(refusedHandin(item.file, why));
      } else if (item.refused) {
        handins.push(refusedHandin(item.file, item.refused));
      } else {
        handins.push(...(await openHandins([item.file], kitPages)));
      }
      submissions.push({ ...item.submission, unread: item.unread });
    }
  }
  return { handins, submissions, notes };
}
