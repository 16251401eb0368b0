// Builds the hand-in zip (handout, section 6): exactly the lesson pages and the readme, named
// VID_practica03_GrupoNN.zip. The same module serves the hand-in page (browser, through the
// import map) and the hand-in CLI (Node), so both refuse and warn in the same words.
import { zipSync, strToU8 } from 'fflate';
import { LESSONS, SHADER_IDS } from '../lesson/pages.js';
import { README_NAME, handinFileName, parseGroup } from '../lesson/naming.js';
import { findShaderTags } from '../lesson/shader-tags.js';
import { outsideChanges, describeChanges } from '../lesson/line-diff.js';
import { readmeTextProblems, parseReadme } from '../lesson/readme.js';

/**
 * Compares each page outside its shaders with the kit's version (manifest.pages[name].blanked,
 * written by the kit builder). Returns { [page]: changes } with the lineChanges of each page.
 */
export function nonShaderChanges(pages, manifest) {
  const out = {};
  for (const name of LESSONS) {
    const kit = manifest?.pages?.[name]?.blanked;
    if (typeof pages[name] !== 'string' || typeof kit !== 'string') continue;
    out[name] = outsideChanges(kit, pages[name]);
  }
  return out;
}

/**
 * What stops a hand-in (problems) and what the student should know (warnings), as { es, en }.
 * `pages`: { 'phong.html': text, ... }; `manifest`: the kit manifest, or null when unknown.
 */
export function checkHandin({ group, pages, readme, manifest = null }) {
  const problems = [];
  const warnings = [];
  if (parseGroup(group) === null) {
    problems.push({ es: 'Falta el número de grupo (un número, p. ej. 7).', en: 'The group number is missing (a number, e.g. 7).' });
  }
  for (const name of LESSONS) {
    const text = pages[name];
    if (typeof text !== 'string') {
      problems.push({ es: `No se encuentra ${name}.`, en: `${name} was not found.` });
      continue;
    }
    const ids = findShaderTags(text).map((t) => t.id);
    const missing = SHADER_IDS.filter((id) => !ids.includes(id));
    if (missing.length) {
      problems.push({
        es: `${name}: faltan las etiquetas <script id="${missing.join('", "')}"> de los shaders.`,
        en: `${name}: the shader tags <script id="${missing.join('", "')}"> are missing.`,
      });
    }
  }
  for (const [name, changes] of Object.entries(nonShaderChanges(pages, manifest))) {
    if (changes.length === 0) continue;
    const where = describeChanges(changes);
    warnings.push({
      es: `${name}: hay cambios fuera de los shaders (${where}); al corregir solo se usan los shaders.`,
      en: `${name}: there are changes outside the shaders (${where}); grading uses only the shaders.`,
    });
  }
  if (!manifest) {
    warnings.push({
      es: 'No se encuentra handin/kit-manifest.json: no se comprueban los cambios fuera de los shaders.',
      en: 'handin/kit-manifest.json not found: changes outside the shaders are not checked.',
    });
  }
  const readmeGroup = parseReadme(readme).group;
  problems.push(...readmeTextProblems(readme, parseGroup(group) ?? undefined));
  if (readmeGroup !== null && parseGroup(group) !== null && readmeGroup !== parseGroup(group)) {
    problems.push({
      es: `El readme dice grupo ${readmeGroup} pero la entrega es del grupo ${parseGroup(group)}.`,
      en: `The readme says group ${readmeGroup} but the hand-in is for group ${parseGroup(group)}.`,
    });
  }
  return { problems, warnings };
}

/**
 * The hand-in: { fileName, bytes (Uint8Array, a zip), problems, warnings }. With problems,
 * bytes is null: the caller shows them and writes nothing.
 */
export function buildHandin({ group, pages, readme, manifest = null, mtime = new Date() }) {
  const { problems, warnings } = checkHandin({ group, pages, readme, manifest });
  if (problems.length) return { fileName: null, bytes: null, problems, warnings };
  const entries = Object.fromEntries(LESSONS.map((name) => [name, strToU8(pages[name])]));
  entries[README_NAME] = strToU8(readme);
  const bytes = zipSync(entries, { level: 9, mtime });
  return { fileName: handinFileName(group), bytes, problems, warnings };
}
