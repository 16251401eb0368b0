// Who each hand-in of a bulk download belongs to, on the worksheet. The folder's number is the
// participant's uniqueid, the one in the worksheet's "Participant N" (assign::get_uniqueid_for_user),
// except in Moodle >= 4.1 team downloads, whose folders carry the group's name and id
// (downloader.php, get_student_prefix()): those match the worksheet's group column by name.
// Every member of a group gets the group's result: the worksheet has one row per member, and
// Moodle's importer sets each row's grade on its own (offline/locallib.php, process_import_grades()).
import { moodleNamePart } from './names.js';
import { WORKSHEET_LANGUAGES } from './strings.js';

/** The worksheet's people: [{ participantId, fullname, group }] (group '' without the column). */
export function worksheetPeople(sheet) {
  const { columns } = sheet;
  return sheet.rows
    .filter((row) => row.participantId !== null)
    .map((row) => ({
      participantId: row.participantId,
      fullname: columns.fullname >= 0 ? String(row.cells[columns.fullname] ?? '').trim() : '',
      group: columns.group >= 0 ? String(row.cells[columns.group] ?? '').trim() : '',
    }));
}

/**
 * The participants one submission folder stands for: a group name that the worksheet's group
 * column holds (Moodle's folder name of it, str_replace + clean_filename) gives its members; else
 * the folder's id is a participant's, and in a group assignment the whole group follows them.
 * Returns [] when the worksheet has nobody for it.
 */
export function targetsOf(submission, people, sheet) {
  const hasGroups = sheet.columns.group >= 0;
  const defaultGroup = WORKSHEET_LANGUAGES[sheet.language].defaultGroup;
  if (hasGroups) {
    const byName = people.filter((p) => p.group && moodleNamePart(p.group) === submission.name);
    if (
      byName.length &&
      (submission.id === null || !people.some((p) => p.participantId === submission.id && p.group !== byName[0].group))
    ) {
      return byName;
    }
  }
  const person = people.find((p) => p.participantId === submission.id);
  if (!person) return [];
  if (hasGroups && person.group && person.group !== defaultGroup) return people.filter((p) => p.group === person.group);
  return [person];
}

/**
 * Assigns graded hand-ins to worksheet participants. `handins`: [{ graded, submission }].
 * Returns { byParticipant: Map(participantId -> [handin]), unmatched: [handin] }: a participant
 * with two hand-ins keeps both (the worksheet leaves that grade to a human).
 */
export function matchParticipants(handins, sheet) {
  const people = worksheetPeople(sheet);
  const byParticipant = new Map();
  const unmatched = [];
  for (const handin of handins) {
    const targets = handin.submission ? targetsOf(handin.submission, people, sheet) : [];
    if (targets.length === 0) unmatched.push(handin);
    for (const person of targets) {
      if (!byParticipant.has(person.participantId)) byParticipant.set(person.participantId, []);
      byParticipant.get(person.participantId).push({ ...handin, person });
    }
  }
  return { byParticipant, unmatched, people };
}
