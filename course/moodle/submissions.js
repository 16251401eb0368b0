// Before grading: the opened hand-ins (course/grade/handins.js) with each Moodle "Download all
// submissions" zip among them replaced by the hand-ins it holds, each with the submission it came
// from (whose folder names the participant or group, course/moodle/match.js). A bulk download is
// read from what opening it as a hand-in already read; its hand-ins are unpacked into
// grading/moodle/submissions/ and opened once each, like any other.
import fs from 'node:fs';
import path from 'node:path';
import { openHandins } from '../grade/handins.js';
import { readBulk, unpackBulk } from './bulk.js';

/**
 * expandBulks(handins, dir, kitPages) -> { handins, submissions, notes }: `submissions[i]` is the
 * Moodle submission of `handins[i]` ({ prefix, name, id, ... } or null for a hand-in given as
 * itself), `notes` what was skipped and why.
 */
export async function expandBulks(opened, dir, kitPages) {
  const handins = [];
  const submissions = [];
  const notes = [];
  fs.rmSync(dir, { recursive: true, force: true });
  for (const handin of opened) {
    const bulk = handin.bundle ? await readBulk(handin.file, handin.bundle) : null;
    delete handin.bundle; // the bytes it kept are needed no more
    if (!bulk) {
      handins.push(handin);
      submissions.push(null);
      continue;
    }
    const target = path.join(dir, path.basename(handin.file).replace(/\.zip$/i, '').replace(/[^\w.-]+/g, '_'));
    for (const s of bulk.skipped) notes.push(`${path.basename(handin.file)}: ${s.name} skipped: ${s.why}`);
    for (const item of await unpackBulk(bulk, target)) {
      notes.push(...item.notes);
      if (!item.file) continue;
      handins.push(...(await openHandins([item.file], kitPages)));
      submissions.push(item.submission);
    }
  }
  return { handins, submissions, notes };
}
