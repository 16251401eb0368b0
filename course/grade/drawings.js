// The catalogue's drawings a cut grading run keeps (the grader's README, "A run cut short"): each
// entry of the catalogue of known mistakes, and each set of them, drawn on every scene of its page,
// is recorded as its PNGs the moment it is drawn, so the same run started again draws none of them
// again (bench RESULTS, "A grading run started again"). A drawing depends on
// what a finished hand-in's grade depends on, less the hand-in: the run's identity (the grader's
// version, the lesson pages, the scenes, the references' bytes, the options; runIdentity) and the
// entries drawn; a record is found only under that key, so a changed scene, reference or grader
// draws the catalogue again. Written whole (a temporary name, then renamed), so a cut while writing
// leaves no record, and that drawing is made again; a record that cannot be written (the disk
// full) is only a drawing made again next time, never a hand-in's failure.
import crypto from 'node:crypto';
import fs from 'node:fs';
import path from 'node:path';
import v8 from 'node:v8';

/**
 * openDrawings({ dir, identity }) -> { find(name, scenes) -> [png bytes by scene] | null,
 * save(name, scenes, pngs) }. `identity()` is the run's (called once, on first use); `name` names
 * the entries drawn (their ids); `scenes` the scene names in drawing order, which a record must
 * hold as they are.
 */
export function openDrawings({ dir, identity }) {
  let id = null;
  const fileOf = (name) => {
    id ??= identity();
    const key = crypto.createHash('sha256').update(`${id}\0drawing\0${name}`).digest('hex').slice(0, 32);
    return path.join(dir, `${key}.v8`);
  };
  return {
    find(name, scenes) {
      let record;
      try {
        record = v8.deserialize(fs.readFileSync(fileOf(name)));
      } catch {
        return null; // not drawn under this identity, or a record of another format
      }
      const same = record?.name === name && record.scenes?.length === scenes.length && record.scenes.every((s, i) => s === scenes[i]);
      return same && record.pngs?.length === scenes.length ? record.pngs.map((png) => Buffer.from(png)) : null;
    },
    save(name, scenes, pngs) {
      const file = fileOf(name);
      const tmp = `${file}.${process.pid}.tmp`;
      try {
        fs.mkdirSync(dir, { recursive: true });
        fs.writeFileSync(tmp, v8.serialize({ name, scenes, pngs: pngs.map((png) => Buffer.from(png)) }));
        fs.renameSync(tmp, file);
      } catch {
        fs.rmSync(tmp, { force: true });
      }
    },
  };
}
