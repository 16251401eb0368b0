// Sets of mistakes that can stand in for each other on some pages and not on others (the grader's
// README, "Diagnosis"): by algebra, two sets change the same quantity in the same way and differ
// only in a term that another mistake of the page may hide. Unlike EQUIVALENT (the same images
// wherever its `with` is made), whether they draw alike depends on the rest of the page, so the
// diagnosis draws the other side in the set it found and names it too ("… or …") only when that
// drawing explains the student's page as well: derived by algebra, verified on the page itself.
import { LIT_PAGES, PREFIX } from './steps.js';

const on = (page, ids) => ids.map((id) => `${PREFIX[page]}-${id}`);

/**
 * [{ sets: [[id], [id]], why }]: each side of a pair may stand in for the other (on the same page).
 */
export const SWAPS = LIT_PAGES.flatMap((page) => [
  {
    // n·l = dot(n, toLight) = r (n·l̂) with l of length r; 1/r for 1/r² is r more too.
    sets: [on(page, ['l-not-normalised']), on(page, ['inverse-distance'])],
    why: 'both multiply the diffuse term by r; they differ only in h = normalize(l + v), which a page without its highlight does not show',
  },
  {
    // The same factor twice: r from l, r from 1/r, r² from no 1/r² (EQUIVALENT, beside m = roughness).
    sets: [on(page, ['l-not-normalised', 'inverse-distance']), on(page, ['no-inverse-square'])],
    why: 'r from l not normalised times r from 1/r is the r² of 1/r² left out; they differ only in h',
  },
  {
    // (reflect(-l, n)·(-v)) is v against l mirrored below the surface: at most cos(θl + θv) of the
    // elevations, so (·)^m is 0 but where light and eye both graze the surface, and n·l is small there.
    sets: [on(page, ['phong-lobe', 'v-reversed']), on(page, ['no-specular'])],
    why: "Phong's r·v with v reversed is the cosine between v and l mirrored below the surface: no highlight but at grazing angles",
  },
  {
    // With n·l left out, l enters only h: either sign wrong makes h = ±normalize(l - v), a
    // highlight where the surface faces between the light and the point opposite the eye.
    sets: [on(page, ['l-reversed', 'no-ndotl']), on(page, ['v-reversed', 'no-ndotl'])],
    why: 'with n·l left out, l is only in h, and l or v reversed both make h = ±normalize(l - v): a highlight where little of the surface faces',
  },
]);

/** The sets that may stand in for `ids` by one swap: [ids with one side of a SWAP replaced by the other]. */
export function swapsOf(ids) {
  const out = [];
  for (const { sets } of SWAPS)
    for (const [from, to] of [sets, [...sets].reverse()]) {
      if (!from.every((id) => ids.includes(id))) continue;
      const rest = ids.filter((id) => !from.includes(id));
      if (to.some((id) => rest.includes(id))) continue;
      out.push([...rest, ...to]);
    }
  return out;
}
