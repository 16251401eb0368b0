// An outside folder for --against, built from what the instructor names: public repositories
// (cloned with git, at one commit) and downloads already on disk (an earlier year's Moodle
// "Download all submissions" zip, a folder of pages collected by hand), each in a folder of its
// own, and a manifest (MANIFEST), which records where each came from (its address, its label, the commit)
// so a match names it and a readme that cites it is recognised (citeKeys).
// The folder holds other people's code: it stays on the instructor's machine, never in the
// repository (.gitignore lists the default one).
import fs from 'node:fs';
import path from 'node:path';
import { execFileSync } from 'node:child_process';
import { MANIFEST } from './outside-corpus.js';
import { normalizeAddress } from './citation.js';

/** Whether `source` is fetched with git: an address git clones, or a local repository. */
export function isGitSource(source) {
  if (/^(https?|git|ssh):\/\//i.test(source) || /^[\w.-]+@[\w.-]+:/.test(source)) return true;
  return fs.existsSync(path.join(source, '.git'));
}

const folderName = (text) =>
  text
    .replace(/[^\w.-]+/g, '-')
    .replace(/^-+|-+$/g, '')
    .slice(0, 100) || 'source';

function git(args, cwd) {
  try {
    return execFileSync('git', args, { cwd, encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] }).trim();
  } catch (err) {
    const why = String(err.stderr ?? err.message)
      .trim()
      .split('\n')
      .pop();
    throw new Error(`fetch: git ${args[0]} failed (${why}); check the address and that git is installed`, { cause: err });
  }
}

function originOf(repo) {
  try {
    return git(['remote', 'get-url', 'origin'], repo) || null;
  } catch {
    return null;
  }
}

/**
 * Adds each of `sources` (git addresses or local repositories, zips, folders) to the folder
 * `out` under `label` (default: the repository's address, or the file's name), replacing an
 * earlier copy of the same source. Returns the manifest's entries added: [{ folder, source,
 * label, commit (git only), added (ISO date) }].
 */
export function fetchOutside({ out, sources, label = null, now = new Date() }) {
  out = path.resolve(out);
  fs.mkdirSync(out, { recursive: true });
  const manifestFile = path.join(out, MANIFEST);
  const manifest = fs.existsSync(manifestFile) ? JSON.parse(fs.readFileSync(manifestFile, 'utf8')) : { sources: [] };
  const added = [];
  for (const source of sources) {
    const gitSource = isGitSource(source);
    const local = fs.existsSync(source);
    if (!gitSource && !local) throw new Error(`fetch: ${source} is neither a git address nor a file or folder here`);
    // A local clone is named by the address it was cloned from, when it has one.
    const remote = gitSource && local ? originOf(source) : null;
    const address = gitSource && !local ? source : remote;
    const shown = address ? normalizeAddress(address) : path.basename(path.resolve(source));
    const folder = folderName(shown);
    const target = path.join(out, folder);
    fs.rmSync(target, { recursive: true, force: true });
    const entry = { folder, source: address ?? path.resolve(source), label: label ?? shown };
    if (gitSource) {
      git(['clone', '--depth', '1', '--quiet', local ? path.resolve(source) : source, target], out);
      entry.commit = git(['rev-parse', 'HEAD'], target);
    } else if (fs.statSync(source).isDirectory()) {
      fs.cpSync(source, target, { recursive: true, filter: (from) => path.basename(from) !== '.git' });
    } else {
      fs.mkdirSync(target);
      fs.copyFileSync(source, path.join(target, path.basename(source)));
    }
    entry.added = now.toISOString();
    manifest.sources = [...manifest.sources.filter((s) => s.folder !== folder), entry];
    added.push(entry);
  }
  fs.writeFileSync(manifestFile, `${JSON.stringify(manifest, null, 2)}\n`);
  return added;
}
