// What explainPage (course/grade/explain.js) is given, on made-up renders: the unit tests of the
// search draw each set from a table of their own and read back which sets it drew.
import { compareImages } from '../../lesson/metric.js';

/** A set of entries as the tables name it: their ids, sorted, joined by '+'. */
export const setKey = (set) =>
  set
    .map((m) => m.id)
    .sort()
    .join('+');

/**
 * explainWorld({ entries, scenes, reference, imagesOf(set) -> renders, student }) -> explainPage's
 * { reference, student, failing, singles, drawSet }, and `drawn`: the ids of each set drawSet drew.
 */
export function explainWorld({ entries, scenes, reference, imagesOf, student }) {
  const fails = (images) => new Set(scenes.filter((n) => !compareImages(reference[n], images[n]).pass));
  const singles = entries.map((entry) => ({ entry, images: imagesOf([entry]), fails: fails(imagesOf([entry])) }));
  const drawn = [];
  const drawSet = async (set) => {
    drawn.push(set.map((m) => m.id));
    return imagesOf(set);
  };
  return { reference, student, failing: fails(student), singles, drawSet, drawn };
}
