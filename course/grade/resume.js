// What a cut grading run keeps, so that the same run started again grades only what it had not
// finished (the grader's README, "A run cut short"). Each hand-in finished is recorded: its
// results as the grader returned them (the report, the similarity page, the feedback and the
// worksheet are written from these alone) beside its images, under a key that holds all a grade
// depends on:
//   - the hand-in: its file's bytes and the name it is listed under (the group comes from it);
//   - the run: the lesson pages (the solution and the kit), the scenes as read, the references' bytes as drawn at the start of this run (so
//     a changed solution page, mesh, texture or browser draws other references), the time limit
//     and whether mistakes are named;
//   - the grader: the bytes of its code and of what it draws with (graderVersion below).
// A record is written whole (to a temporary name, then renamed), after its images, so a run cut
// while writing it finds the record missing and grades that hand-in again.
import crypto from 'node:crypto';
import fs from 'node:fs';
import path from 'node:path';
import v8 from 'node:v8';

// The code a grade comes from, relative to the repository: the lesson core and the layer every
// page loads, the browser driver, the grader, the catalogue of mistakes, the lock file (the
// three.js the pages draw with). The lesson pages, which the grader has read already, are the
// run's (runIdentity).
const GRADER_FILES = ['lesson', 'js', 'infra', 'course/grade', 'course/mistakes', 'course/kit', 'package-lock.json'];

const sha256 = () => crypto.createHash('sha256');

function addTree(hash, root, relative) {
  const full = path.join(root, relative);
  const stat = fs.statSync(full, { throwIfNoEntry: false });
  if (!stat) return;
  if (stat.isDirectory()) {
    for (const name of fs.readdirSync(full).sort()) addTree(hash, root, path.posix.join(relative, name));
  } else if (/\.(js|json|html|glsl)$/.test(relative) || relative === 'package-lock.json') {
    hash.update(`${relative}\0`).update(fs.readFileSync(full)).update('\0');
  }
}

/** The grader's version: a hash of the files under GRADER_FILES in `root`. */
export function graderVersion(root) {
  const hash = sha256();
  for (const relative of GRADER_FILES) addTree(hash, root, relative);
  return hash.digest('hex');
}

/** The identity of a run: the grader's version, the lesson pages, the scenes, the references' bytes and the options that change a grade. */
export function runIdentity({ version, pages, scenes, references, timeoutMs, diagnose }) {
  const hash = sha256().update(JSON.stringify({ version, pages, scenes, timeoutMs, diagnose }));
  for (const page of Object.keys(references).sort())
    for (const name of Object.keys(references[page]).sort()) hash.update(`${page}/${name}\0`).update(references[page][name].png);
  return hash.digest('hex');
}

/** The digest a hand-in is known by: its bytes (`digest`, from opening the hand-in) and the name it is listed under. */
const keyOf = (identity, handin, shown) =>
  handin.digest ? sha256().update(`${identity}\0${shown}\0${handin.digest}`).digest('hex').slice(0, 32) : null;

// The image files a result names, relative to `out` on the way to disk and back.
function rebaseImages(graded, map) {
  for (const page of Object.values(graded.pages ?? {}))
    for (const scene of page.scenes ?? []) for (const [k, file] of Object.entries(scene.images)) if (file) scene.images[k] = map(file);
}

/**
 * openRecords({ dir, out, identity }) -> { find(handin, shown), save(key, { graded, restarts }),
 * adopt(list) }. `dir` holds the records; `out` the images they name (out/images/<id>/...).
 * find() returns { key, record } (record null when the hand-in is not finished under this
 * identity). adopt([{ record, id }]) moves each reused record's images to the folder of the id it
 * gets in this run and removes every other hand-in's images, so nothing of a changed or removed
 * hand-in is left; it returns the records' results with their new ids and paths.
 */
export function openRecords({ dir, out, identity }) {
  fs.mkdirSync(dir, { recursive: true });
  const images = path.join(out, 'images');
  const recordFile = (key) => path.join(dir, `${key}.v8`);
  return {
    find(handin, shown) {
      const key = keyOf(identity, handin, shown);
      if (!key) return { key, record: null };
      let record = null;
      try {
        record = v8.deserialize(fs.readFileSync(recordFile(key)));
      } catch {
        // not finished, or a record of another format: graded again
      }
      return { key, record };
    },
    save(key, { graded, restarts }) {
      if (!key) return;
      const copy = structuredClone(graded);
      rebaseImages(copy, (file) => path.relative(out, file));
      const tmp = `${recordFile(key)}.${process.pid}.tmp`;
      fs.writeFileSync(tmp, v8.serialize({ id: graded.id, graded: copy, restarts }));
      fs.renameSync(tmp, recordFile(key));
    },
    adopt(list) {
      fs.mkdirSync(images, { recursive: true });
      const kept = new Set(['reference']);
      // Two steps, so an id given up by one record and taken by another is never overwritten.
      const moving = list.map(({ record, id }) => {
        const from = path.join(images, record.id);
        const aside = path.join(images, `.moving-${record.id}`);
        if (fs.existsSync(from)) fs.renameSync(from, aside);
        kept.add(id);
        return { aside, to: path.join(images, id), record, id };
      });
      for (const name of fs.readdirSync(images)) {
        if (!kept.has(name) && !name.startsWith('.moving-')) fs.rmSync(path.join(images, name), { recursive: true, force: true });
      }
      return moving.map(({ aside, to, record, id }) => {
        if (fs.existsSync(aside)) fs.renameSync(aside, to);
        const graded = { ...record.graded, id };
        rebaseImages(graded, (file) => {
          const parts = file.split(path.sep);
          if (parts[0] === 'images' && parts[1] === record.id) parts[1] = id;
          return path.join(out, ...parts);
        });
        return { graded, restarts: record.restarts };
      });
    },
  };
}

/**
 * reuseFinished({ records, out, identity, handins, ids, shownAs }) -> { graded, restartsOf, todo,
 * save(i, graded, restarts) }: grade()'s side of the records. `graded[i]` and `restartsOf[i]` are
 * filled for each hand-in an earlier run finished under `identity()` (called only with
 * `records`), `todo` lists the indices left to grade, and save() records one once graded. Without
 * `records`, everything is to grade and nothing is recorded.
 */
export function reuseFinished({ records, out, identity, handins, ids, shownAs }) {
  const graded = new Array(handins.length);
  const restartsOf = new Array(handins.length).fill(0);
  const store = records ? openRecords({ dir: records, out, identity: identity() }) : null;
  const found = handins.map((h) => store?.find(h, shownAs(h.file)) ?? { key: null, record: null });
  const reused = found.flatMap(({ record }, i) => (record ? [i] : []));
  const adopted = store?.adopt(reused.map((i) => ({ record: found[i].record, id: ids[i] }))) ?? [];
  reused.forEach((i, n) => ([graded[i], restartsOf[i]] = [adopted[n].graded, adopted[n].restarts]));
  return {
    graded,
    restartsOf,
    todo: handins.flatMap((_, i) => (found[i].record ? [] : [i])),
    save(i, result, restarts) {
      restartsOf[i] = restarts;
      // A crash may be this machine's, not the hand-in's: never recorded, so tried again next run.
      if (!result.rejected.startsWith('grader crashed')) store?.save(found[i].key, { graded: result, restarts });
    },
  };
}
