// Hand-in zips built from the lesson pages, as the hand-in page builds them (fflate), with the
// readme it writes (formatReadme's format): the benchmarks' classes and the tests' fixtures.
import { zipSync, strToU8 } from 'fflate';
import { formatReadme } from '../../lesson/readme.js';

/** The readme a hand-in of group `group` carries. */
export const readmeFor = (group) =>
  formatReadme({ group, authors: [{ name: `Autor ${group}`, hours: '6' }], decisions: 'Ninguna.', sources: 'El guion.' });

/** Zip bytes of { name: text | bytes }. */
export const zipFiles = (files) =>
  zipSync(Object.fromEntries(Object.entries(files).map(([k, v]) => [k, typeof v === 'string' ? strToU8(v) : v])));
