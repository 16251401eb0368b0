// Rebuilds everything in data/ from registry packages: `npm run data`.
// Each step lives in tools/data/ and reports what it wrote and from where;
// the last step turns those reports into CREDITS.md in data/. Downloads are
// cached in .cache/build-data/, so reruns are fast and give identical files.
import { buildEarthColor } from './data/earth-color.js';
import { buildEarthNormal } from './data/earth-normal.js';
import { buildCubeMap } from './data/cube-map.js';
import { buildUvGrid } from './data/uv-grid.js';
import { buildMeshes } from './data/meshes.js';
import { writeCredits } from './data/credits.js';

async function main() {
  const results = {
    earth: await buildEarthColor(),
    normal: await buildEarthNormal(),
    cube: await buildCubeMap(),
    uvgrid: await buildUvGrid(),
    meshes: await buildMeshes(),
  };
  writeCredits(results);
  console.log('build-data: done');
}

main().catch((err) => {
  console.error(err.name === 'StepError' ? err.message : err);
  if (err.cause && process.env.DEBUG) console.error(err.cause);
  process.exitCode = 1;
});
