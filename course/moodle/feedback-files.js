// The feedback pages laid out for Moodle's "Upload multiple feedback files in a zip"
// (mod/assign/feedback/file/importziplib.php): one folder per participant named
// "fullname_uniqueid_assignfeedback_file" (feedbackFolder builds it), the page
// inside it. The importer keeps the path after that folder as the feedback file's name
// (is_valid_filename_for_import()), so the student gets exactly this file. Written both as a
// folder to look at and as the zip to upload.
import fs from 'node:fs';
import path from 'node:path';
import { zipSync, strToU8 } from 'fflate';
import { FEEDBACK_NAMES } from '../feedback/write.js';
import { feedbackFolder } from './names.js';

/**
 * Writes `items` ([{ fullname, participantId, html, name? }]) under `dir` (emptied first) and
 * as `zipFile`; two pages for one participant get numbered names. Returns the zip's entry names.
 */
export function writeFeedbackFiles(items, { dir, zipFile, lang }) {
  fs.rmSync(dir, { recursive: true, force: true });
  const tree = {};
  for (const item of items) {
    const folder = feedbackFolder(item.fullname, item.participantId);
    let name = item.name ?? FEEDBACK_NAMES[lang];
    for (let n = 2; tree[`${folder}/${name}`]; n++) name = `${n}-${item.name ?? FEEDBACK_NAMES[lang]}`;
    tree[`${folder}/${name}`] = strToU8(item.html);
  }
  for (const [name, bytes] of Object.entries(tree)) {
    const file = path.join(dir, ...name.split('/'));
    fs.mkdirSync(path.dirname(file), { recursive: true });
    fs.writeFileSync(file, bytes);
  }
  fs.writeFileSync(zipFile, zipSync(tree));
  return Object.keys(tree);
}
