// The worksheet's "Last modified (grade)" cell as Moodle's importer reads it back. Moodle writes
// it with userdate() (mod/assign/gradingtable.php, col_timemarked(), forced when downloading "as
// it affects import"): the language pack's strftimedaydatetime, in Spanish (es langconfig.php)
// '%A, %d de %B de %Y, %H:%M', "lunes, 3 de marzo de 2025, 10:15". The importer reads it with
// PHP's strtotime() (mod/assign/feedback/offline/importgradeslib.php, next()), which knows
// English words only: the Spanish date gives false, and process_import_grades()
// (offline/locallib.php) takes a grade stored after `false + 60` seconds as changed since the
// download, so without "Ignore modified" it skips that participant's grade and comment. The
// same instant written as ISO 8601 ("2025-03-03 10:15"), which strtotime() reads in the
// server's time zone as it reads the English form, passes its check.
import { WORKSHEET_LANGUAGES } from './strings.js';

// The month names %B writes in Spanish, lower case, as ICU (Intl) spells them.
const monthNames = (locale) =>
  Array.from({ length: 12 }, (_, m) =>
    new Intl.DateTimeFormat(locale, { month: 'long', timeZone: 'UTC' }).format(Date.UTC(2001, m, 15)).toLowerCase(),
  );
const SPANISH_MONTHS = monthNames('es');
// %A is optional: a language pack's strftimedatetime ('%d de %B de %Y, %H:%M') has none.
const SPANISH_DATE = /^\s*(?:[\p{L}]+,\s*)?(\d{1,2}) de (\p{L}+) de (\d{4}),\s*(\d{1,2}):(\d{2})\s*$/u;
const pad = (n) => String(n).padStart(2, '0');

/**
 * The cell rewritten so strtotime() reads the instant it shows, or null when it needs no change
 * (an English date, "-" for never graded) or is not a date we know (then left as it came).
 */
export function importableModified(cell, language) {
  if (!WORKSHEET_LANGUAGES[language] || language === 'en') return null;
  const match = SPANISH_DATE.exec(String(cell ?? ''));
  if (!match) return null;
  const [day, name, year, hour, minute] = [Number(match[1]), match[2].toLowerCase(), match[3], Number(match[4]), Number(match[5])];
  const month = SPANISH_MONTHS.indexOf(name === 'setiembre' ? 'septiembre' : name);
  if (month < 0 || day < 1 || day > 31 || hour > 23 || minute > 59) return null;
  return `${year}-${pad(month + 1)}-${pad(day)} ${pad(hour)}:${pad(minute)}`;
}
