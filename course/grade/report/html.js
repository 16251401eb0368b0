// What every part of report.html shares: escaping (everything from a hand-in is hostile input)
// and the address of a file of the grading folder, relative to it.
import path from 'node:path';

/** Text made safe for HTML: every page built from a hand-in (the report, feedback, similarity) escapes with it. */
export const escapeHtml = (value) =>
  String(value ?? '').replace(/[&<>"']/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;', "'": '&#39;' })[c]);

/** `file` as a relative URL from the folder `from` (each segment encoded). */
export function relativeUrl(from, file) {
  return path.relative(from, path.resolve(file)).split(path.sep).map(encodeURIComponent).join('/');
}

/** `file` as a relative path from the folder `from`, for showing (never the machine's absolute path). */
export function relativePath(from, file) {
  return path.relative(from, path.resolve(file)).split(path.sep).join('/');
}
