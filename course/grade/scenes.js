// Grading scenes: per lesson page, a list of page states (the URL parameters of the Test API)
// with the points each is worth. The public file, lesson/scenes.json, ships in the
// student kit (the hand-in page self-checks on it); further files, such as a hidden one kept by
// the instructor, add scenes. Format: README "Scene files".
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { validate } from '../../js/params.js';
import { KEYS } from '../../js/keys.js';
import { LESSONS, lessonKey } from '../../lesson/pages.js';
import { parseSize } from '../../lesson/url.js';

export const DEFAULT_SCENES = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../../lesson/scenes.json');
// Set by the grader for every render, so a scene file must not: the image size is the file's
// `size`, the panel is hidden and the language fixed so every render is the same.
const RESERVED = ['size', 'ui', 'lang'];

/** Checks a parsed scene file; returns { size, pages: { phong: [{ name, points, params, note (text or { es, en }) }] } }. */
export function validateScenes(data, file = '<scenes>') {
  const fail = (where, what) => {
    throw new Error(`scenes: ${file}: ${where}: ${what}`);
  };
  if (!data || typeof data !== 'object') fail('top level', 'must be an object { "size": "256x256", "pages": { ... } }');
  try {
    parseSize(data.size);
  } catch {
    fail('size', 'must be WIDTHxHEIGHT, e.g. "256x256"');
  }
  const keys = LESSONS.map(lessonKey);
  const pages = {};
  for (const [page, scenes] of Object.entries(data.pages ?? {})) {
    if (!keys.includes(page)) fail(`pages.${page}`, `unknown page (known: ${keys.join(', ')})`);
    if (!Array.isArray(scenes)) fail(`pages.${page}`, 'must be a list of scenes');
    const names = new Set();
    pages[page] = scenes.map((scene, i) => {
      const where = `pages.${page}[${i}]`;
      if (!/^[\w.-]+$/.test(scene?.name ?? '')) fail(where, 'needs a "name" of letters, digits, . _ - (it names the image files)');
      if (names.has(scene.name)) fail(where, `duplicate scene name "${scene.name}"`);
      names.add(scene.name);
      if (!(Number.isFinite(scene.points) && scene.points > 0)) fail(where, '"points" must be a number above 0');
      const params = {};
      for (const [key, value] of Object.entries(scene.params ?? {})) {
        if (RESERVED.includes(key)) fail(where, `"${key}" is set by the grader; remove it`);
        if (!KEYS[key]) fail(where, `unknown parameter "${key}" (known: ${Object.keys(KEYS).join(', ')})`);
        try {
          validate(key, KEYS[key].parse(String(value)));
        } catch (err) {
          fail(where, err.message);
        }
        params[key] = String(value);
      }
      // A note says what the scene checks: one text, or { es, en } for the pages students read.
      const note =
        scene.note && typeof scene.note === 'object'
          ? { es: String(scene.note.es ?? ''), en: String(scene.note.en ?? '') }
          : String(scene.note ?? '');
      return { name: scene.name, points: scene.points, params, note };
    });
  }
  if (Object.keys(pages).length === 0) fail('pages', 'no scenes at all');
  return { size: data.size, pages };
}

/** Reads and merges scene files (the first sets the size; later ones may only add scenes). */
export function loadScenes(files = [DEFAULT_SCENES]) {
  let merged = null;
  for (const file of files) {
    let data;
    try {
      data = JSON.parse(fs.readFileSync(file, 'utf8'));
    } catch (err) {
      throw new Error(`scenes: cannot read scene file ${file}: ${err.message}`, { cause: err });
    }
    const scenes = validateScenes(data, file);
    if (!merged) {
      merged = scenes;
      continue;
    }
    if (scenes.size !== merged.size) {
      throw new Error(`scenes: ${file} has size ${scenes.size} but ${files[0]} has ${merged.size}; use one size`);
    }
    for (const [page, list] of Object.entries(scenes.pages)) {
      const have = new Set((merged.pages[page] ?? []).map((s) => s.name));
      const clash = list.find((s) => have.has(s.name));
      if (clash) throw new Error(`scenes: ${file}: scene ${page}/${clash.name} is already defined by an earlier file; rename it`);
      merged.pages[page] = [...(merged.pages[page] ?? []), ...list];
    }
  }
  return merged;
}
