// Moodle's names for what it zips and what it reads back, as its source builds and parses them
// (moodle/moodle). Pure functions, no I/O.
//
// "Download all submissions", one folder (or file prefix) per submission:
// - Moodle >= 4.1, mod/assign/classes/downloader.php, get_student_prefix() and
//   load_submissionplugin_filelist(): individual `clean_filename(str_replace('_', ' ', fullname)
//   . '_' . uniqueid)`, team `clean_filename(str_replace('_', ' ', groupname) . '_' . groupid)`
//   (a user in no group: get_string('defaultteam') alone, no id), then `_assignsubmission_file`
//   and the file's own path: "Ana García_12345_assignsubmission_file/VID_practica03_Grupo01.zip".
// - Moodle 3.1 to 4.0, mod/assign/locallib.php, download_submissions(): prefix
//   `clean_filename(groupname . '-' . fullname . '_' . uniqueid)` (groupname empty for
//   individual work) and the folder `prefix . '_assignsubmission_file_'`; with the
//   "Download submissions in folders" preference off, flat files `prefix_assignsubmission_file_NAME`.
// The uniqueid (assign::get_uniqueid_for_user) is the number in the worksheet's
// "Participant N" identifier (mod/assign/gradingtable.php, col_recordid()) and the one
// mod/assign/feedback/file/importziplib.php reads back from each path part's second field.

/**
 * clean_filename() is clean_param($name, PARAM_FILE) (lib/moodlelib.php): control characters
 * and & < > " ` | ' : \ / are removed, "." and ".." become empty.
 */
export function cleanFilename(name) {
  // eslint-disable-next-line no-control-regex -- Moodle's clean_filename() drops control characters too
  const cleaned = String(name).replace(/[\u0000-\u001f\u007f&<>"`|':\\/]/gu, '');
  return cleaned === '.' || cleaned === '..' ? '' : cleaned;
}

/** What a name or group name looks like inside a Moodle path: str_replace('_', ' ') then clean_filename. */
export const moodleNamePart = (name) => cleanFilename(String(name).replaceAll('_', ' '));

/**
 * Parses the first path segment of an entry of a "Download all submissions" zip. Returns null
 * when it is not Moodle's, else { prefix, name, id (number | null), plugin, rest }: `prefix` is
 * the segment up to and including the plugin type (plus Moodle 3.x's trailing "_" when it is a
 * folder), `rest` the file name of a flat entry ('' for a folder).
 */
export function parseSubmissionSegment(segment) {
  const parts = segment.split('_');
  const at = parts.indexOf('assignsubmission');
  // The name has no "_" (Moodle replaced them), so it is one part, the id (if any) the next.
  if (at !== 1 && at !== 2) return null;
  const type = parts[at + 1];
  if (!type || !/^[a-z0-9]+$/.test(type)) return null;
  const name = parts[0];
  const id = at === 2 ? parts[1] : null;
  if (!name || (id !== null && !/^\d+$/.test(id))) return null;
  const rest = parts.slice(at + 2).join('_');
  const prefix = parts.slice(0, at + 2).join('_');
  return {
    prefix: rest === '' && parts.length > at + 2 ? `${prefix}_` : prefix,
    name,
    id: id === null ? null : Number(id),
    plugin: type,
    rest,
  };
}

/** Whether a download's entry lies in a submission folder, or is a flat file of one ("folders" off). */
export function inSubmissionFolder(entryName) {
  const [segment, ...inner] = String(entryName).split('/');
  const parsed = parseSubmissionSegment(segment);
  return Boolean(parsed) && inner.length > 0 !== Boolean(parsed.rest);
}

/**
 * The folder mod/assign/feedback/file/importziplib.php, is_valid_filename_for_import(), maps
 * to a participant: "fullname_uniqueid_assignfeedback_file". It splits the part on "_" (at most
 * 5 pieces), takes the second as the participant's uniqueid and the next two as the plugin
 * (assign::get_plugin_by_type), so the name must not hold a "_" and the id must be the number.
 */
export function feedbackFolder(fullname, participantId) {
  if (!Number.isInteger(participantId) || participantId < 0) {
    throw new Error(`names: a participant id is a whole number, got ${JSON.stringify(participantId)}`);
  }
  const name = moodleNamePart(fullname).trim() || 'Participant';
  return `${name}_${participantId}_assignfeedback_file`;
}
