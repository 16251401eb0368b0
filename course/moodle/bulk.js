// Moodle's "Download all submissions" zip, read as it comes: one folder (or file prefix) per
// submission, named as parseSubmissionSegment reads Moodle's names, holding the hand-in zip or
// loose files. The outer zip is read through the grader's zip reader with limits of its own
// (BULK_LIMITS), each submission's hand-in is then written to a folder of ours and graded like
// any hand-in, so the hand-in limits (LIMITS) apply to every inner zip as well. Names from the
// zip never become paths as they are: folder and file names are rebuilt from cleaned parts.
import fs from 'node:fs';
import path from 'node:path';
import { zipSync } from 'fflate';
import { HANDIN_PATTERN } from '../../lesson/naming.js';
import { listZip, readEntry, looksLikeZip, ArchiveError, LIMITS } from '../grade/archive.js';
import { isFinderMetadata } from '../grade/zip-entry.js';
import { parseSubmissionSegment, inSubmissionFolder, cleanFilename } from './names.js';
import { damagedDownload } from './damaged.js';

export const BULK_LIMITS = {
  maxArchiveBytes: 512 * 1024 * 1024, // a course's submissions; read into memory once
  maxEntries: 5000,
  maxEntryBytes: LIMITS.maxArchiveBytes, // an entry is at most one hand-in zip
  maxTotalBytes: 2 * 1024 * 1024 * 1024,
};
// Folders inside a submission (Moodle keeps the student's own; the grader's opening of
// hand-ins walks as deep for folders of hand-ins).
const MAX_DEPTH = 3;
const LOOSE_NAME = 'loose-files.zip';

/**
 * Reads `file` as a bulk download, from what the grader's opening of it as a hand-in already
 * read (the grader's openHandin, its `bundle`: its bytes, and its listing unless the
 * hand-in limits stopped it; the hand-in limits are the tighter, so that listing holds here too).
 * Null when it is not one (not a zip, or its entries are not in Moodle's submission folders); a
 * zip that is corrupt or over the limits is then graded as the hand-in it was opened as, refused
 * with the reason, unless it is corrupt and starts as a download does (damagedDownload):
 * then it throws DamagedDownloadError. Else { file, submissions: [{ prefix, name, id, plugin,
 * files: [{ path, entry }], notes }], skipped: [{ name, why }] }, sorted by prefix.
 */
export async function readBulk(file, { bytes = null, listing = null } = {}) {
  if (!listing) {
    if (!bytes && fs.statSync(file).size > BULK_LIMITS.maxArchiveBytes) return null;
    bytes ??= new Uint8Array(fs.readFileSync(file));
    if (!looksLikeZip(bytes)) return null;
    try {
      listing = await listZip(bytes, BULK_LIMITS);
    } catch (err) {
      if (!(err instanceof ArchiveError)) throw err;
      if (!err.limit) {
        const damaged = damagedDownload(file, err.message, bytes);
        if (damaged) throw damaged;
      }
      return null;
    }
  }
  const bySegment = new Map();
  const skipped = listing.skipped.map((s) => ({ ...s }));
  let foreign = 0;
  for (const entry of listing.entries) {
    if (isFinderMetadata(entry.name)) continue;
    const [segment, ...inner] = entry.name.split('/');
    const parsed = parseSubmissionSegment(segment);
    if (!inSubmissionFolder(entry.name)) {
      foreign++;
      skipped.push({ name: entry.name, why: 'not in a Moodle submission folder (name_id_assignsubmission_file)' });
      continue;
    }
    if (parsed.plugin !== 'file') {
      skipped.push({ name: entry.name, why: `from the ${parsed.plugin} submission plugin; only file submissions are graded` });
      continue;
    }
    const key = parsed.prefix;
    if (!bySegment.has(key))
      bySegment.set(key, { prefix: key, name: parsed.name, id: parsed.id, plugin: parsed.plugin, files: [], notes: [] });
    const submission = bySegment.get(key);
    const innerPath = inner.length ? inner.join('/') : parsed.rest;
    if (inner.length > MAX_DEPTH + 1) submission.notes.push(`${entry.name} skipped: more than ${MAX_DEPTH} folders deep`);
    else submission.files.push({ path: innerPath, entry });
  }
  // A zip that is mostly something else (a hand-in with a file named like Moodle's) is not one.
  if (bySegment.size === 0 || foreign > bySegment.size) return null;
  const submissions = [...bySegment.values()].sort((a, b) => a.prefix.localeCompare(b.prefix));
  return { file, submissions, skipped };
}

const isZipName = (name) => /\.zip$/i.test(name);
const baseName = (name) => name.split('/').pop();

/**
 * Which of a submission's files are its hand-ins (the grader grades each as one):
 * its zip; among several, the one named VID_practica03_GrupoNN.zip; several others are each
 * graded (the participant then has two results and the worksheet leaves the grade to a human);
 * no zip: the loose files together. Returns [{ files, name }] with `name` the file to write.
 */
export function handinsOf(submission) {
  const { files } = submission;
  const zips = files.filter((f) => isZipName(f.path));
  const named = zips.filter((f) => HANDIN_PATTERN.test(baseName(f.path)));
  if (named.length === 1) return [{ files: named, name: baseName(named[0].path) }];
  if (zips.length > 0) return zips.map((f) => ({ files: [f], name: baseName(f.path) }));
  return files.length ? [{ files, name: LOOSE_NAME }] : [];
}

// A file or folder name of ours made from a name in the zip: Moodle's clean_filename, no
// leading dots or spaces, short enough for every file system.
function safePart(name, fallback) {
  const cleaned = cleanFilename(name)
    .replace(/[\s\u00a0]+/g, ' ')
    .replace(/^[.\s]+/, '')
    .trim()
    .slice(0, 120)
    .trim();
  return cleaned || fallback;
}

async function handinBytes(handin) {
  if (handin.name !== LOOSE_NAME) return readEntry(handin.files[0].entry);
  // Loose files become one zip: checked against the hand-in limits before anything is inflated.
  const total = handin.files.reduce((sum, f) => sum + f.entry.size, 0);
  if (handin.files.length > LIMITS.maxEntries || total > LIMITS.maxTotalBytes) {
    throw new ArchiveError(`the submission's loose files (${handin.files.length}, ${total} bytes) exceed the hand-in limits`, {
      limit: true,
    });
  }
  const tree = {};
  for (const f of handin.files) tree[f.path] = await readEntry(f.entry);
  return zipSync(tree);
}

/**
 * Writes each submission's hand-ins under `dir` (`<dir>/<prefix>/<name>`) and returns
 * [{ file, submission, notes, unread, refused }]. A hand-in whose bytes the download does not
 * give back (it fails its CRC check, lies about its size, does not inflate) is not written:
 * `unread` says why. Moodle zipped what it stored, so the damage is in the download, not in the
 * student's file. Loose files over the hand-in limits are not zipped: `refused` says why.
 */
export async function unpackBulk(bulk, dir) {
  const written = [];
  const used = new Set();
  for (const submission of bulk.submissions) {
    let folder = safePart(submission.prefix, 'submission');
    for (let n = 2; used.has(folder.toLowerCase()); n++) folder = `${safePart(submission.prefix, 'submission')}-${n}`;
    used.add(folder.toLowerCase());
    const handins = handinsOf(submission);
    const names = new Set();
    for (const handin of handins) {
      let name = safePart(handin.name, 'handin.zip');
      for (let n = 2; names.has(name.toLowerCase()); n++) name = `${n}-${safePart(handin.name, 'handin.zip')}`;
      names.add(name.toLowerCase());
      const file = path.join(dir, folder, name);
      const item = { file, submission, notes: [...submission.notes], unread: '', refused: '' };
      try {
        const bytes = await handinBytes(handin);
        fs.mkdirSync(path.dirname(file), { recursive: true });
        fs.writeFileSync(file, bytes);
      } catch (err) {
        if (!(err instanceof ArchiveError)) throw err;
        if (err.limit) item.refused = err.message;
        else item.unread = err.message;
      }
      written.push(item);
    }
    if (handins.length === 0)
      written.push({
        file: null,
        submission,
        notes: [...submission.notes, `${submission.prefix}: no files to grade`],
        unread: '',
        refused: '',
      });
  }
  return written;
}
