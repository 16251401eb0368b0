// From the hand-in files given to the grader to hand-ins ready to render: what each zip holds,
// which entry is which lesson page, and the composed pages (the pristine kit page with ONLY the
// text of the student's shader tags), so no student JavaScript ever runs. Each file is listed,
// read and opened here once per grading; what the rest of a grading needs of it (the composed
// pages, the student's shaders at their lines) is kept on the hand-in.
import crypto from 'node:crypto';
import fs from 'node:fs';
import path from 'node:path';
import { LESSONS, SHADER_IDS } from '../../lesson/pages.js';
import { HANDIN_PATTERN, README_PATTERN } from '../../lesson/naming.js';
import { findShaderTags, replaceShaders, shaderSources, unsafeShaderText } from '../../lesson/shader-tags.js';
import { outsideChanges, describeChanges } from '../../lesson/line-diff.js';
import { parseReadme } from '../../lesson/readme.js';
import { readKitPages } from '../kit/pages.js';
import { listZip, readEntry, looksLikeZip, ArchiveError, LIMITS } from './archive.js';
import { listHandins } from './handin-files.js';

const basename = (name) => name.split(/[\\/]/).pop();

function decode(bytes) {
  return new TextDecoder('utf-8').decode(bytes).replace(/^\uFEFF/, '');
}

// Whether a zip's files look like several hand-ins rather than one (a course platform's download
// of every submission): zips inside it, or files only in two or more top-level folders.
function severalHandins(names) {
  const tops = new Set(names.filter((n) => n.includes('/')).map((n) => n.split('/')[0]));
  return names.some((n) => /\.zip$/i.test(n)) || (tops.size >= 2 && names.every((n) => n.includes('/')));
}

/**
 * One lesson page of a hand-in: { problem } or { composed, changes, lineDelta, warning, shaders:
 * { vertex, fragment } (the student's shader text), tagLines: { vertex, fragment } (the line of
 * the student's file where each text begins), text (the student's file, to quote errors from),
 * asGiven (its shaders are the kit's, but for whitespace: the page was not done) }.
 */
// Whitespace aside: re-indenting the kit's shaders is not doing the page.
const sameText = (a, b) => a.replace(/\s+/g, ' ').trim() === b.replace(/\s+/g, ' ').trim();

function preparePage(page, text, kitPage) {
  const tags = findShaderTags(text);
  const sources = {};
  for (const tag of tags) if (tag.id && !(tag.id in sources)) sources[tag.id] = tag;
  if (tags.length === 0) return { problem: `${page}: no shader script tags` };
  const missing = SHADER_IDS.filter((id) => !sources[id]);
  if (missing.length) return { problem: `${page}: no shader tag with id="${missing.join('", "')}"` };
  for (const id of SHADER_IDS) {
    const unsafe = unsafeShaderText(sources[id].text);
    if (unsafe) return { problem: `${page}: shader ${id} ${unsafe}` };
  }
  const composed = replaceShaders(kitPage, Object.fromEntries(SHADER_IDS.map((id) => [id, sources[id].text])));
  // Errors are reported at the composed page's lines; the student's file may have its shaders
  // elsewhere (lines added above them, a longer vertex shader than the kit's...).
  const composedTags = Object.fromEntries(findShaderTags(composed).map((t) => [t.id, t.line]));
  const lineDelta = {
    vertex: sources.vertexShader.line - composedTags.vertexShader,
    fragment: sources.fragmentShader.line - composedTags.fragmentShader,
  };
  const changes = outsideChanges(kitPage, text);
  const warning = changes.length ? `${page}: changes outside the shaders ignored (${describeChanges(changes)})` : '';
  const shaders = { vertex: sources.vertexShader.text, fragment: sources.fragmentShader.text };
  const tagLines = { vertex: sources.vertexShader.line, fragment: sources.fragmentShader.line };
  const given = shaderSources(kitPage);
  const asGiven = SHADER_IDS.every((id) => sameText(sources[id].text, given[id] ?? ''));
  return { composed, changes, lineDelta, warning, shaders, tagLines, text, asGiven };
}

/**
 * Opens one hand-in file. Returns { file, digest (SHA-256 of its bytes, null when too large to
 * read), group, rejected (reason or ''), warnings, pages:
 * { 'phong.html': { problem } | { composed, lineDelta, changes } }, readme: { text, fields } | null }.
 * Never rejects for a bad hand-in: a refusal is a `rejected` reason for the grades row. A zip
 * that may hold several hand-ins (over the limits, no lesson page, zips or several folders in
 * it) also gets `bundle` (not enumerable): { bytes, listing } as read here (null where the limits
 * stopped), so an adapter that unpacks such downloads (course/moodle/) need not read it again.
 */
export async function openHandin(file, kitPages, limits = LIMITS) {
  const result = { file, digest: null, group: null, rejected: '', warnings: [], pages: {}, readme: null };
  const bundle = (bytes, listing) => Object.defineProperty(result, 'bundle', { value: { bytes, listing }, configurable: true });
  const nameMatch = HANDIN_PATTERN.exec(path.basename(file));
  if (nameMatch) result.group = Number(nameMatch[1]);
  else result.warnings.push(`file name ${path.basename(file)} is not VID_practica03_GrupoNN.zip`);
  try {
    const size = fs.statSync(file).size;
    if (size > limits.maxArchiveBytes) {
      bundle(null, null);
      throw new ArchiveError(`file is ${size} bytes, more than the ${limits.maxArchiveBytes} allowed`, { limit: true });
    }
    const bytes = new Uint8Array(fs.readFileSync(file));
    result.digest = crypto.createHash('sha256').update(bytes).digest('hex');
    if (!looksLikeZip(bytes)) throw new ArchiveError('not a zip file');
    // listZip leaves out directories and macOS Finder metadata (__MACOSX/, ._*, .DS_Store).
    const listing = await listZip(bytes, limits).catch((err) => {
      if (err instanceof ArchiveError && err.limit) bundle(bytes, null);
      throw err;
    });
    const { entries: files, skipped } = listing;
    for (const s of skipped) result.warnings.push(`${s.name} skipped: ${s.why}`);
    if (files.length === 0) throw new ArchiveError('empty zip (no files in it)');
    const several = severalHandins(files.map((e) => e.name));
    if (several) bundle(bytes, listing);
    let anyPage = false;
    for (const page of LESSONS) {
      const candidates = files.filter((e) => basename(e.name).toLowerCase() === page.toLowerCase());
      if (candidates.length === 0) {
        result.pages[page] = { problem: `${page} missing` };
        continue;
      }
      anyPage = true;
      if (candidates.length > 1) {
        result.pages[page] = {
          problem: `${page}: ${candidates.length} candidate pages (${candidates.map((c) => c.name).join(', ')}); hand in one`,
        };
        continue;
      }
      const [entry] = candidates;
      if (basename(entry.name) !== page) result.warnings.push(`${entry.name} taken as ${page} (the name's case differs)`);
      const prepared = preparePage(page, decode(await readEntry(entry)), kitPages[page]);
      if (prepared.warning) result.warnings.push(prepared.warning);
      result.pages[page] = prepared;
    }
    if (!anyPage) bundle(bytes, listing);
    if (!anyPage && several) {
      throw new ArchiveError(
        'several hand-ins in one zip, not one hand-in: npm run grade unpacks Moodle\'s "Download all submissions" zip; unzip any other and grade the hand-ins inside',
      );
    }
    if (!anyPage) throw new ArchiveError(`no lesson pages in the zip (expected ${LESSONS.join(', ')})`);
    const readme = files
      .filter((e) => README_PATTERN.test(basename(e.name)))
      .sort((a, b) => a.name.split('/').length - b.name.split('/').length)[0];
    if (readme) {
      const text = decode(await readEntry(readme));
      result.readme = { name: readme.name, text, fields: parseReadme(text) };
      const readmeGroup = result.readme.fields.group;
      if (result.group === null && readmeGroup !== null) result.group = readmeGroup;
      else if (readmeGroup !== null && readmeGroup !== result.group)
        result.warnings.push(`readme says group ${readmeGroup}, file name says ${result.group}`);
    } else {
      result.warnings.push('no readme (README.md with authors, hours, design decisions and sources)');
    }
  } catch (err) {
    if (!(err instanceof ArchiveError)) throw err;
    result.rejected = err.message;
  }
  return result;
}

/** Opens each of `files` once, in order; an opening that crashes (a grader bug) is kept as the hand-in's `crashed`. */
export async function openHandins(files, kitPages) {
  const handins = [];
  for (const file of files) {
    handins.push(
      await openHandin(file, kitPages).catch((err) => ({
        file,
        group: null,
        rejected: '',
        warnings: [],
        pages: {},
        readme: null,
        crashed: err.message.split('\n')[0],
      })),
    );
  }
  return handins;
}

/** The kit pages of `root`, read once, and every hand-in `inputs` names, opened once: { pages, handins }. */
export async function openInputs(inputs, root) {
  const pages = readKitPages(root);
  return { pages, handins: await openHandins(listHandins(inputs), pages.kit) };
}

/**
 * The student's shaders of each lesson page that composed, at the lines of their own file:
 * { page: { vertexShader: { text, firstLine }, fragmentShader: ... } } (course/similarity/ compares them).
 */
export function studentSources(handin) {
  const sources = {};
  for (const page of LESSONS) {
    const prepared = handin.pages[page];
    if (!prepared?.composed) continue;
    sources[page] = {
      vertexShader: { text: prepared.shaders.vertex, firstLine: prepared.tagLines.vertex },
      fragmentShader: { text: prepared.shaders.fragment, firstLine: prepared.tagLines.fragment },
    };
  }
  return sources;
}
