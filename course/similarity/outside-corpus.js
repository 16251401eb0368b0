// Pages from elsewhere, read for the comparison with them (matchOutside): folders and zips the
// instructor names with --against: earlier years' hand-ins (single hand-in zips, or Moodle's
// "Download all submissions" zip of a whole year, whose submission folders hold the hand-in
// zips), clones of public repositories (npm run outside writes them with the manifest, which
// names each folder's repository) and pages collected by hand. Every HTML file with shader
// script tags is one page; zips are read inside zips (a download holds hand-ins) through the
// grader's zip reader, under Moodle's download limits for the outermost and the hand-in limits
// for those inside.
// Nothing here runs or renders a page: only its shader tags' text is read.
import fs from 'node:fs';
import path from 'node:path';
import { LESSONS, SHADER_IDS } from '../../lesson/pages.js';
import { findShaderTags } from '../../lesson/shader-tags.js';
import { listZip, readEntry, looksLikeZip, ArchiveError, LIMITS } from '../grade/archive.js';
import { isFinderMetadata } from '../grade/zip-entry.js';
import { BULK_LIMITS } from '../moodle/bulk.js';

export const MANIFEST = 'outside.json';
const SKIP_DIRS = new Set(['.git', 'node_modules', '__MACOSX']);
const MAX_DEPTH = 12; // a repository's folders
const MAX_ZIP_DEPTH = 3; // a download, a submission's zip, a zip the student put in it
const STAGE_IDS = { vertex: 'vertexShader', fragment: 'fragmentShader' };

/** "LABEL=PATH" or "PATH" (labelled by its own name, e.g. 2024): { label, dir }. */
export function parseAgainst(spec) {
  const m = /^([^=]+)=(.+)$/.exec(spec);
  if (m && !fs.existsSync(spec)) return { label: m[1].trim(), dir: m[2] };
  return { label: path.basename(path.resolve(spec)).replace(/\.zip$/i, ''), dir: spec };
}

/**
 * A page's shaders in the shape the similarity comparison takes ({ vertexShader: { text, firstLine },
 * fragmentShader }), or null without both: the tags with the kit's ids, else each stage's tags
 * in document order, joined (a page that draws more than the lesson's mesh).
 */
export function pageShaders(html) {
  const tags = findShaderTags(html);
  const out = {};
  for (const [stage, id] of Object.entries(STAGE_IDS)) {
    const own = tags.filter((t) => t.id === id);
    const list = own.length ? own.slice(0, 1) : tags.filter((t) => t.stage === stage);
    if (list.length) out[id] = { text: list.map((t) => t.text).join('\n'), firstLine: list[0].line };
  }
  return SHADER_IDS.every((id) => out[id]) ? out : null;
}

// The lesson a file is by its name (case aside), or null.
const lessonByName = (name) => LESSONS.find((p) => p.toLowerCase() === name.toLowerCase()) ?? null;

function readManifest(dir) {
  const file = path.join(dir, MANIFEST);
  if (!fs.existsSync(file)) return new Map();
  let parsed;
  try {
    parsed = JSON.parse(fs.readFileSync(file, 'utf8'));
  } catch (err) {
    throw new Error(`outside-corpus: ${file} is not JSON (${err.message}); rebuild the folder with npm run outside`, { cause: err });
  }
  return new Map((parsed.sources ?? []).map((s) => [s.folder, s]));
}

/**
 * Reads every page `specs` names ([{ label, dir }], dir a folder or a zip). Resolves { pages:
 * [{ file (where it is, zips and entries joined by " › "), name, lesson (by name, or null),
 * label, source (the repository's address, or null), shaders }], skipped: [{ file, why }] }.
 */
export async function readOutside(specs) {
  const pages = [];
  const skipped = [];
  const decoder = new TextDecoder('utf-8');
  const addPage = (file, name, text, origin) => {
    const shaders = pageShaders(text.replace(/^\uFEFF/, ''));
    if (shaders) pages.push({ file, name, lesson: lessonByName(name), ...origin, shaders });
  };
  const readZip = async (bytes, file, origin, depth) => {
    if (!looksLikeZip(bytes)) return skipped.push({ file, why: 'not a zip file' });
    let listing;
    try {
      listing = await listZip(bytes, depth === 1 ? BULK_LIMITS : LIMITS);
    } catch (err) {
      if (!(err instanceof ArchiveError)) throw err;
      return skipped.push({ file, why: err.message });
    }
    for (const entry of listing.entries) {
      if (isFinderMetadata(entry.name)) continue;
      const name = entry.name.split('/').pop();
      const inner = `${file} › ${entry.name}`;
      if (!/\.(html?|zip)$/i.test(name)) continue;
      try {
        const content = await readEntry(entry);
        if (/\.zip$/i.test(name)) {
          if (depth < MAX_ZIP_DEPTH) await readZip(content, inner, origin, depth + 1);
          else skipped.push({ file: inner, why: `zip nested more than ${MAX_ZIP_DEPTH} deep` });
        } else addPage(inner, name, decoder.decode(content), origin);
      } catch (err) {
        if (!(err instanceof ArchiveError)) throw err;
        skipped.push({ file: inner, why: err.message });
      }
    }
  };
  const walk = async (dir, shown, origin, manifest, depth) => {
    for (const entry of fs.readdirSync(dir, { withFileTypes: true }).sort((a, b) => a.name.localeCompare(b.name))) {
      const full = path.join(dir, entry.name);
      const where = path.join(shown, entry.name);
      if (entry.isDirectory()) {
        if (SKIP_DIRS.has(entry.name) || depth >= MAX_DEPTH) continue;
        const listed = depth === 0 ? manifest.get(entry.name) : null;
        const own = listed ? { label: listed.label ?? origin.label, source: listed.source ?? null } : origin;
        await walk(full, where, own, manifest, depth + 1);
      } else if (entry.isFile() && /\.html?$/i.test(entry.name)) {
        addPage(where, entry.name, fs.readFileSync(full, 'utf8'), origin);
      } else if (entry.isFile() && /\.zip$/i.test(entry.name)) {
        await readZip(new Uint8Array(fs.readFileSync(full)), where, origin, 1);
      }
    }
  };
  for (const { label, dir } of specs) {
    const stat = fs.statSync(dir, { throwIfNoEntry: false });
    if (!stat) throw new Error(`outside-corpus: ${dir} does not exist; give --against folders or zips of pages from elsewhere`);
    const origin = { label, source: null };
    if (stat.isDirectory()) await walk(dir, path.basename(path.resolve(dir)), origin, readManifest(dir), 0);
    else await readZip(new Uint8Array(fs.readFileSync(dir)), path.basename(dir), origin, 1);
  }
  return { pages, skipped };
}
