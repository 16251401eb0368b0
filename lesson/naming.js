// How a hand-in is named and what it holds (handout, section 6): the zip's name, the group
// number and the readme. Pure: the hand-in page, the hand-in CLI and the grader import it.

/** The readme's name inside the hand-in zip. */
export const README_NAME = 'README.md';

/** Names the grader accepts as the readme (students also write LEEME.txt, readme.txt...). */
export const README_PATTERN = /^(readme|leeme|l[eé]ame)(\.(md|txt|markdown))?$/i;

/** Hand-in zip name: VID_practica03_GrupoNN.zip (two digits at least). */
export const HANDIN_PATTERN = /^VID_practica03_Grupo(\d{1,3})\.zip$/i;

/** Parses a group number ("7", "07", " 12 ") or returns null. */
export function parseGroup(value) {
  const text = String(value ?? '').trim();
  if (!/^\d{1,3}$/.test(text)) return null;
  const n = Number(text);
  return n >= 1 ? n : null;
}

/** VID_practica03_Grupo07.zip for group 7. */
export function handinFileName(group) {
  const n = parseGroup(group);
  if (n === null) throw new Error(`hand-in: group must be a number from 1 to 999, got ${JSON.stringify(group)}`);
  return `VID_practica03_Grupo${String(n).padStart(2, '0')}.zip`;
}
