// The candidates of one step of the explain-away search (grow.js): which sets, one entry more
// than the set so far (or two: an output mistake with another), are drawn. Ranked by how close
// each set's predicted render comes to the student's (the members' changes added, an output
// mistake's pixel map applied; nothing drawn), the BEAM closest; and, because changes that overlap
// predict badly, BEAM more: the entries failing just the scenes the set's render still differs on
// (`byScenes`), and, where a step stalls still, the entries whose change points the way the
// student's renders still differ (aligned).
import { compareImages } from '../../lesson/metric.js';
import { canCombine } from '../mistakes/catalogue.js';
import { predictedDistance, mapOf } from './likeness.js';
import { STRIDE, changedPixels } from './prediction.js';

export const MAX_SET = 4;
export const BEAM = 3;
export const IMPROVE = 0.7;
// A change whose best multiple takes away less than 1 % of what still differs (cos² < 0.01,
// least squares) points no way worth a drawing.
const MIN_COS = 0.1;

/**
 * candidates({ set: [entry], images (the set's renders), open: [{ entry, images, fails }] (the
 * entries that may join), reference, student, names }) -> [{ s, add: [entry], predicted }], the
 * ones to draw, the predicted first.
 */
export function candidates({ set, images, open, reference, student, names }) {
  // Each entry added alone; an output mistake (pixelMap) also with any other entry at once, its
  // render mapped: members that alone each move away from the student's can together come close.
  // Only the BEAM closest predicted are drawn, so a candidate's sum stops once it is past the
  // BEAM-th closest summed before it: it cannot be among them (those that can are summed whole).
  const beam = [];
  const rank = (predict, per) => {
    const above = beam.length < BEAM ? Infinity : beam[BEAM - 1];
    const predicted = predict({ above, per });
    if (predicted / per <= above) beam.splice(0, BEAM, ...[...beam, predicted / per].sort((a, b) => a - b).slice(0, BEAM));
    return predicted;
  };
  const alone = open.map((s) => {
    const table = mapOf(s, reference);
    const predicted = rank(
      (limit) =>
        table
          ? predictedDistance(images, null, reference, student, names, table, limit)
          : predictedDistance(images, s.images, reference, student, names, null, limit),
      1,
    );
    return { s, add: [s.entry], predicted };
  });
  const pairs =
    set.length + 2 > MAX_SET
      ? []
      : open
          .filter((g) => mapOf(g, reference))
          .flatMap((g) =>
            open
              .filter((e) => !mapOf(e, reference) && canCombine([...set, e.entry, g.entry]))
              .map((e) => ({
                s: e,
                add: [e.entry, g.entry],
                predicted: rank(
                  (limit) => predictedDistance(images, e.images, reference, student, names, mapOf(g, reference), limit),
                  IMPROVE,
                ),
              })),
          );
  // A pair ranks as if IMPROVE further off: it must predict closer than one entry alone by as
  // much as a step must come closer (an entry the other hides adds nothing to name).
  const key = (c) => c.predicted / (c.add.length > 1 ? IMPROVE : 1);
  // An entry drawing the images of one ranked before it (a look-alike) is predicted the same, and
  // drawn it adds nothing refine does not draw in its place: the next is drawn instead.
  const byPrediction = distinct(
    [...alone, ...pairs].sort((a, b) => key(a) - key(b)),
    names,
    BEAM,
  );
  // Changes that overlap (a mirror and a per-vertex reflection) predict badly; so the entries
  // failing just the scenes the set's render still differs on are drawn too, the fewest first.
  const left = new Set(names.filter((n) => !compareImages(images[n], student[n]).pass));
  const byScenes = set.length
    ? open
        .filter(
          (s) => s.fails?.size && [...s.fails].every((n) => left.has(n)) && !byPrediction.some((c) => c.add.length === 1 && c.s === s),
        )
        .sort((a, b) => Math.abs(a.fails.size - left.size) - Math.abs(b.fails.size - left.size))
        .slice(0, BEAM)
        .map((s) => ({ s, add: [s.entry], byScenes: true }))
    : [];
  return [...byPrediction, ...byScenes];
}

/**
 * aligned({ images, open, reference, student, names, skip: Set, count }) -> [{ s, add: [entry] }]:
 * the `count` entries (not in `skip`, nor output mistakes, which map exactly) whose change to the
 * solution points most the way the student's renders still differ from the set's (cosine over
 * the sampled channels; above MIN_COS). A change that overlaps the set's (the normal changed twice, a factor
 * scaling what the set already scales) is mispredicted by adding it, often far off, yet points
 * the right way: its size is what the overlap changes, its direction less.
 */
export function aligned({ images, open, reference, student, names, skip, count }) {
  // What still differs, squared, is the same for every entry; an entry's change is zero but where
  // its render differs from the solution's, so the sums over it are taken there only.
  let xx = 0;
  for (const n of names) {
    const [a, x] = [images[n].data, student[n].data];
    const { width, height } = reference[n];
    for (let y = 0; y < height; y += STRIDE)
      for (let xi = 0; xi < width; xi += STRIDE) {
        const i = (y * width + xi) * 4;
        for (let c = 0; c < 3; c++) xx += (x[i + c] - a[i + c]) ** 2;
      }
  }
  const scored = open
    .filter((s) => !skip.has(s) && !mapOf(s, reference))
    .map((s) => {
      let dot = 0;
      let ee = 0;
      for (const n of names) {
        const [e, r, a, x] = [s.images[n].data, reference[n].data, images[n].data, student[n].data];
        const { width, height } = reference[n];
        for (const i of changedPixels(e, r, width, height))
          for (let c = 0; c < 3; c++) {
            const change = e[i + c] - r[i + c];
            dot += change * (x[i + c] - a[i + c]);
            ee += change * change;
          }
      }
      return { s, cos: ee && xx ? dot / Math.sqrt(ee * xx) : 0 };
    })
    .filter((c) => c.cos > MIN_COS)
    .sort((a, b) => b.cos - a.cos);
  // An entry drawing the images of one chosen before it (a look-alike) points no new way.
  return distinct(
    scored.map(({ s }) => ({ s, add: [s.entry] })),
    names,
    count,
  );
}

// The first `count` of `ranked`, an entry added alone left out where its own renders are those of
// one taken before it (within the grading metric, on every scene).
function distinct(ranked, names, count) {
  const alike = (a, b) => names.every((n) => compareImages(a.images[n], b.images[n]).pass);
  const taken = [];
  for (const c of ranked) {
    if (taken.length === count) break;
    if (c.add.length === 1 && taken.some((t) => t.add.length === 1 && alike(t.s, c.s))) continue;
    taken.push(c);
  }
  return taken;
}
