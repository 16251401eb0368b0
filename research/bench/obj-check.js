// What the OBJ check costs beside the parse it guards: checkObj and three.js's OBJLoader.parse
// on the same large text, in Node (no page: both are plain JavaScript over a string). Each side
// is timed best of three, one after the other, so load that comes and goes on a shared machine
// touches both alike; the figure is a ratio, printed as a row of the bench's table.
import { OBJLoader } from 'three/addons/loaders/OBJLoader.js';
import { checkObj } from '../../js/obj-check.js';

/**
 * A large valid OBJ: `vertices` vertex lines and `faces` triangles, every third corner a negative
 * (relative) index, the form the check reads in one pass and OBJLoader resolves per face.
 */
export function largeObj({ vertices = 100_000, faces = 200_000 } = {}) {
  const lines = [];
  for (let i = 0; i < vertices; i++) lines.push(`v ${i} ${i * 0.5} -${i}.25`);
  for (let i = 3; i < faces + 3; i++) lines.push(`f ${(i % (vertices - 2)) + 1} ${(i % (vertices - 2)) + 2} -1`);
  return lines.join('\n');
}

const best = (run, rounds) =>
  Math.min(
    ...Array.from({ length: rounds }, () => {
      const start = performance.now();
      run();
      return performance.now() - start;
    }),
  );

/** { faces, checkMs, parseMs, ratio }: checkObj against OBJLoader.parse on largeObj(), best of `rounds`. */
export function measureObjCheck({ rounds = 3 } = {}) {
  const text = largeObj();
  const { faces } = checkObj(text);
  const checkMs = best(() => checkObj(text), rounds);
  const parseMs = best(() => new OBJLoader().parse(text), rounds);
  return { faces, checkMs, parseMs, ratio: checkMs / parseMs };
}
