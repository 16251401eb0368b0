#!/usr/bin/env node
// npm run accuracy [-- --size 512x512 --out DIR --filter mipmap|bilinear --lod swiftshader|spec --texels page|files]
//
// Measures the default scenes of phong, normalMapping and envMapping against the float64
// reference (the accuracy README), prints the table, writes heatmaps and the JSON rows to
// tests/output/accuracy/. Exits 1 when a goal is missed (GOALS).

import path from 'node:path';
import { parseArgs } from 'node:util';
import { runAccuracy, DEFAULT_OUT } from '../research/accuracy/run.js';
import { formatReport } from '../research/accuracy/report.js';
import { GOALS } from '../research/accuracy/scenes.js';

const CHOICES = { filter: ['mipmap', 'bilinear'], lod: ['swiftshader', 'spec'], texels: ['page', 'files'] };

async function main() {
  const { values } = parseArgs({
    options: {
      size: { type: 'string', default: '512x512' },
      out: { type: 'string', default: DEFAULT_OUT },
      filter: { type: 'string', default: 'mipmap' },
      lod: { type: 'string', default: 'swiftshader' },
      texels: { type: 'string', default: 'page' },
    },
  });
  for (const [key, allowed] of Object.entries(CHOICES)) {
    if (!allowed.includes(values[key]))
      throw new Error(`accuracy/cli: --${key} must be one of ${allowed.join(', ')}, not '${values[key]}'`);
  }
  const outDir = path.resolve(values.out);
  const rows = await runAccuracy({ size: values.size, outDir, filter: values.filter, lod: values.lod, texels: values.texels });
  console.log(formatReport(rows));
  console.log(
    `\nheatmaps (0 LSB dark, 1 mid, >= 4 bright; legend strip at the bottom) and accuracy.json in ${path.relative(process.cwd(), outDir) || '.'}`,
  );

  const missed = [];
  for (const r of rows.filter((row) => row.scene === 'default')) {
    if (r.page === 'envMapping') {
      if (r.three.canvas.maxLsb > GOALS.maxLsb)
        missed.push(`envMapping/default: ${r.three.canvas.maxLsb} LSB from three's envMap material`);
    } else if (r.shader.maxLsb > GOALS.maxLsb || r.shader.meanLsb > GOALS.meanLsb) {
      missed.push(`${r.page}/default: max ${r.shader.maxLsb} LSB, mean ${r.shader.meanLsb.toFixed(4)} LSB`);
    }
  }
  if (missed.length) {
    console.log(`\ngoals missed (max ${GOALS.maxLsb} LSB, mean ${GOALS.meanLsb} LSB):\n  ${missed.join('\n  ')}`);
    process.exitCode = 1;
  }
}

main().catch((error) => {
  console.error(error.message);
  process.exitCode = 2;
});
