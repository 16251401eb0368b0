// What the course tools agree on: which pages there are, which of them a student completes and
// hands in, and how the hand-in is named (handout, section 6). Pure: the hand-in page, the
// hand-in CLI, the kit builder and the grader all import it.

/** Every page of the kit, at the kit's root. */
export const PAGES = ['simpleTexture.html', 'phong.html', 'envMapping.html', 'normalMapping.html'];

/**
 * The pages a student completes (sections 3 to 5) and hands in; simpleTexture.html is the
 * finished example (section 2), so it is neither handed in nor graded.
 */
export const LESSONS = ['phong.html', 'envMapping.html', 'normalMapping.html'];

/** The ids of the script tags holding the GLSL, as js/lab.js reads them. */
export const SHADER_IDS = ['vertexShader', 'fragmentShader'];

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
  if (n === null) throw new Error(`course/handin/lessons.js: group must be a number from 1 to 999, got ${JSON.stringify(group)}`);
  return `VID_practica03_Grupo${String(n).padStart(2, '0')}.zip`;
}

/** 'phong.html' -> 'phong': the key used in scene files, CSV columns and image folders. */
export function lessonKey(page) {
  return page.replace(/\.html$/, '');
}
