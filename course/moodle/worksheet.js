// Moodle's offline grading worksheet ("Download grading worksheet", mod/assign/feedback/offline/
// locallib.php download_grades(), a CSV of mod/assign/gradingtable.php's columns): read it,
// then write it back with the grade and feedback-comments cells filled, and nothing else
// changed but, in those rows, a Spanish "Last modified (grade)" date rewritten in the form
// Moodle's importer reads (importableModified). Rows we do not fill are copied byte for
// byte; filled rows are written again by csv-stringify with the file's delimiter, quoting and
// line ending; the BOM stays if it was there.
import { parse } from 'csv-parse/sync';
import { stringify } from 'csv-stringify/sync';
import { WORKSHEET_LANGUAGES, REQUIRED_COLUMNS } from './strings.js';
import { importableModified } from './dates.js';

/** A worksheet we cannot fill; the message says what to do. */
export class WorksheetError extends Error {}

const BOM = [0xef, 0xbb, 0xbf];
const fail = (message) => {
  throw new WorksheetError(`worksheet: ${message}`);
};

function detectDelimiter(firstLine) {
  const counts = [',', ';', '\t'].map((d) => [d, firstLine.split(d).length - 1]);
  counts.sort((a, b) => b[1] - a[1]);
  return counts[0][1] > 0 ? counts[0][0] : ',';
}

/** The language whose names the header uses, or a WorksheetError naming both languages' columns. */
function detectLanguage(header) {
  const cells = header.map((h) => h.trim());
  const matches = Object.entries(WORKSHEET_LANGUAGES).filter(([, names]) => REQUIRED_COLUMNS.every((key) => cells.includes(names[key])));
  if (matches.length === 1) return matches[0][0];
  const expected = Object.entries(WORKSHEET_LANGUAGES)
    .map(([lang, names]) => `${lang}: ${REQUIRED_COLUMNS.map((k) => JSON.stringify(names[k])).join(', ')}`)
    .join('; ');
  return fail(
    `the header (${cells.map((c) => JSON.stringify(c)).join(', ')}) is not a Moodle grading worksheet's in English or Spanish (needed ${expected}); download it again with "Download grading worksheet" in the assignment's grading actions`,
  );
}

/**
 * Parses the worksheet's bytes. Returns { bytes, bom, eol, delimiter, quoteAll, language,
 * header, columns: { identifier, grade, modified, maxGrade, comments, group, fullname } (indexes
 * or -1), rows: [{ cells, start, end, participantId }] } with start/end the row's byte range.
 */
export function readWorksheet(bytes) {
  const buffer = Buffer.from(bytes);
  const bom = BOM.every((b, i) => buffer[i] === b);
  let text;
  try {
    text = new TextDecoder('utf-8', { fatal: true }).decode(buffer.subarray(bom ? 3 : 0));
  } catch {
    fail(
      'the worksheet is not UTF-8 text; use the CSV Moodle downloads (a spreadsheet may have saved it in another encoding: save it as "CSV UTF-8")',
    );
  }
  if (!text.trim()) fail('the worksheet is empty');
  const eol = /\r\n/.test(text) ? '\r\n' : /\n/.test(text) ? '\n' : /\r/.test(text) ? '\r' : '\n';
  const firstLine = text.split(/\r\n|\n|\r/)[0];
  const delimiter = detectDelimiter(firstLine);
  let records;
  try {
    records = parse(buffer.subarray(bom ? 3 : 0), {
      delimiter,
      record_delimiter: eol,
      relax_column_count: true,
      skip_empty_lines: false,
      info: true,
    });
  } catch (err) {
    fail(`the worksheet is not valid CSV (${err.message}); download it again from Moodle`);
  }
  const [head, ...body] = records;
  const header = head.record;
  const language = detectLanguage(header);
  const names = WORKSHEET_LANGUAGES[language];
  const column = (key) => header.findIndex((h) => h.trim() === names[key]);
  const columns = Object.fromEntries(
    ['identifier', 'grade', 'modified', 'maxGrade', 'scale', 'comments', 'group', 'fullname'].map((k) => [k, column(k)]),
  );
  if (columns.maxGrade < 0) {
    fail(
      columns.scale >= 0
        ? `this assignment is graded on a scale ("${names.scale}" column); the grader's totals are points 0-100, so set the assignment's grade type to Point and download the worksheet again`
        : `no "${names.maxGrade}" column; download the worksheet again from Moodle`,
    );
  }
  const offset = bom ? 3 : 0;
  let at = offset + head.info.bytes;
  const rows = body.map(({ record, info }) => {
    const row = {
      cells: record,
      start: at,
      end: offset + info.bytes,
      participantId: participantIdOf(record[columns.identifier], names.participant),
    };
    at = row.end;
    return row;
  });
  return {
    bytes: buffer,
    bom,
    eol,
    delimiter,
    quoteAll: /^"/.test(firstLine),
    language,
    header,
    columns,
    rows,
    headerEnd: offset + head.info.bytes,
  };
}

/**
 * "Participant 12345" -> 12345. Moodle's importer cuts get_string('hiddenuser') off the front
 * (importgradeslib.php, next()); English has a space after it, Spanish none. Null otherwise.
 */
export function participantIdOf(cell, prefix) {
  const text = String(cell ?? '').trim();
  if (!text.startsWith(prefix)) return null;
  const id = text.slice(prefix.length).trim();
  return /^\d+$/.test(id) ? Number(id) : null;
}

/**
 * The grade cell for a 0-100 total on the worksheet's scale: total / 100 x the row's "Maximum
 * Grade", written as that cell is (its decimals and decimal separator: Moodle writes both with
 * format_float() in the site's language, and reads the grade back with unformat_float()).
 */
export function gradeCell(total, maxGradeCell, language) {
  const text = String(maxGradeCell ?? '').trim();
  const sep =
    text.includes(',') && (!text.includes('.') || text.lastIndexOf(',') > text.lastIndexOf('.'))
      ? ','
      : text.includes('.')
        ? '.'
        : WORKSHEET_LANGUAGES[language].decimalSeparator;
  const other = sep === ',' ? '.' : ',';
  const max = Number(text.split(other).join('').replace(sep, '.'));
  if (!(max > 0)) return null;
  const decimals = text.includes(sep) ? text.length - text.lastIndexOf(sep) - 1 : 2;
  return ((total / 100) * max).toFixed(decimals).replace('.', sep);
}

/**
 * The worksheet's bytes with `fills` (Map participantId -> { grade: cell text | null, comment:
 * text | null }) written into the grade and feedback-comments cells; null leaves a cell alone.
 * A filled row's "Last modified (grade)" is rewritten when Moodle could not read it back.
 */
export function writeWorksheet(sheet, fills) {
  const { columns, delimiter, eol } = sheet;
  const parts = [sheet.bytes.subarray(0, sheet.headerEnd)];
  for (const row of sheet.rows) {
    const fill = row.participantId === null ? null : fills.get(row.participantId);
    const raw = sheet.bytes.subarray(row.start, row.end);
    if (!fill || (fill.grade === null && (fill.comment === null || columns.comments < 0))) {
      parts.push(raw);
      continue;
    }
    const cells = [...row.cells];
    const width = Math.max(cells.length, sheet.header.length);
    while (cells.length < width) cells.push('');
    if (fill.grade !== null) cells[columns.grade] = fill.grade;
    if (fill.comment !== null && columns.comments >= 0) cells[columns.comments] = fill.comment;
    // A date Moodle's importer cannot read back would make it skip the row (importableModified).
    const modified = importableModified(cells[columns.modified], sheet.language);
    if (modified !== null) cells[columns.modified] = modified;
    const endsWithEol = raw.toString('utf8').endsWith(eol);
    const line = stringify([cells], { delimiter, record_delimiter: eol, quoted: sheet.quoteAll, quoted_empty: sheet.quoteAll });
    parts.push(Buffer.from(endsWithEol ? line : line.slice(0, -eol.length), 'utf8'));
  }
  return Buffer.concat(parts);
}
