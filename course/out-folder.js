// The output folder of a class's grading, which appears whole or not at all. The run writes into
// OUT.partial, beside OUT; when it starts grading, the previous run's OUT is moved aside to
// OUT.previous, and when every output is written OUT.partial is renamed OUT and OUT.previous
// removed. So OUT is only ever a finished run: cut at any point, it is either gone (the previous
// run waiting in OUT.previous, this one in OUT.partial) or still the previous run because this
// one had not begun grading. OUT.partial keeps what a cut run finished (the grader's resume
// records, in OUT.partial/.finished, and the images they name) for the same run started again.
import fs from 'node:fs';
import path from 'node:path';

const RECORDS = '.finished';
// What a cut run leaves that the next one reuses; everything else in OUT.partial is written anew.
const KEPT = new Set([RECORDS, 'images']);

/**
 * stageOutput(out, { fresh }) -> { dir, records, final(file), retirePrevious(), abandon(), publish() }.
 * `dir` is where the run writes (OUT.partial), `records` where the finished hand-ins are
 * recorded, final(file) the path a file of `dir` will have once published. `fresh` forgets
 * what a cut run finished. retirePrevious() moves the previous OUT aside; abandon(), for a run
 * that stops before that, removes `dir` unless a cut run's records are in it; publish() puts
 * `dir` in its place, without the records.
 */
export function stageOutput(out, { fresh = false } = {}) {
  out = path.resolve(out);
  const dir = `${out}.partial`;
  const previous = `${out}.previous`;
  if (fresh) fs.rmSync(dir, { recursive: true, force: true });
  fs.mkdirSync(dir, { recursive: true });
  for (const name of fs.readdirSync(dir)) if (!KEPT.has(name)) fs.rmSync(path.join(dir, name), { recursive: true, force: true });
  return {
    dir,
    records: path.join(dir, RECORDS),
    final(file) {
      const relative = path.relative(dir, file);
      return relative.startsWith('..') || path.isAbsolute(relative) ? file : path.join(out, relative);
    },
    retirePrevious() {
      if (!fs.existsSync(out)) return; // gone already: OUT.previous, if any, is the last finished run
      fs.rmSync(previous, { recursive: true, force: true });
      fs.renameSync(out, previous);
    },
    // A run stopped before it began grading (a damaged Moodle download): OUT is left as it was,
    // and OUT.partial goes unless it holds what a cut run finished, for the same run started again.
    abandon() {
      const records = path.join(dir, RECORDS);
      if (!fs.existsSync(records) || !fs.readdirSync(records).length) fs.rmSync(dir, { recursive: true, force: true });
    },
    publish() {
      fs.rmSync(path.join(dir, RECORDS), { recursive: true, force: true });
      fs.rmSync(out, { recursive: true, force: true });
      fs.renameSync(dir, out);
      fs.rmSync(previous, { recursive: true, force: true });
    },
  };
}
