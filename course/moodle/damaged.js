// A "Download all submissions" zip that cannot be read as a whole: cut short on the way (its end
// of central directory record gone) or with its central directory damaged. yauzl, which reads
// every zip of the grader, starts from that directory, so such a file would be graded as one
// broken hand-in and every submission in it silently left out. What tells it from a student's
// broken zip is its first entry, whose local header comes first in the file (APPNOTE.TXT 4.3.6):
// Moodle's download starts with a submission folder (inSubmissionFolder). fflate's streaming
// Unzip reads local headers without the directory.
import fs from 'node:fs';
import path from 'node:path';
import { Unzip } from 'fflate';
import { looksLikeZip } from '../grade/archive.js';
import { inSubmissionFolder } from './names.js';

// Enough of a file's start for its first local header: 30 bytes, then a name and an extra
// field of at most 64 KiB each (APPNOTE.TXT 4.3.7).
const HEAD_BYTES = 30 + 2 * 65535;

/** A download that cannot be read as a whole; the message says to download it again. */
export class DamagedDownloadError extends Error {}

// The first entry's name from its local header, or null when the bytes do not start with one.
function firstEntryName(bytes) {
  if (!looksLikeZip(bytes)) return null;
  let first = null;
  const unzip = new Unzip((entry) => {
    first ??= entry.name;
  });
  try {
    unzip.push(bytes.subarray(0, HEAD_BYTES), false);
  } catch {
    return null;
  }
  return first;
}

function headOf(file) {
  const head = Buffer.alloc(HEAD_BYTES);
  let fd;
  try {
    fd = fs.openSync(file, 'r');
    return new Uint8Array(head.buffer, head.byteOffset, fs.readSync(fd, head, 0, HEAD_BYTES, 0));
  } catch {
    return new Uint8Array(0);
  } finally {
    if (fd !== undefined) fs.closeSync(fd);
  }
}

/**
 * `file` (its `bytes` when read already, else its first 128 KiB) could not be listed as a zip
 * because of `why`: a DamagedDownloadError when it starts as Moodle's download does, else null
 * (a hand-in that is broken, refused as such).
 */
export function damagedDownload(file, why, bytes = null) {
  const first = firstEntryName(bytes ?? headOf(file));
  if (first === null || !inSubmissionFolder(first)) return null;
  return new DamagedDownloadError(
    `moodle download: ${path.basename(file)} starts as Moodle's "Download all submissions" zip but cannot be read as a whole (${why}): ` +
      'it was cut short or damaged on the way. Download it again from Moodle and grade that one; nothing was graded and no worksheet written',
  );
}
