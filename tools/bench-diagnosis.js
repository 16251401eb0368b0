#!/usr/bin/env node
// npm run bench:diagnosis [-- --combos N] [--engine E] [--no-real]: the diagnosis measured on the catalogue's
// entries and sampled combinations (benchDiagnosis, in Chromium or Firefox) and, when present, on
// ../shared/real-handins (benchRealHandins); prints the tables (BENCH_CASES=FILE
// also writes the catalogue's cases there, as JSON).
import fs from 'node:fs';
import { benchDiagnosis, confusion } from '../research/bench/diagnosis.js';
import { benchRealHandins } from '../research/bench/real-handins.js';
import { thresholdTable, casesTable, confusionTable, realTable } from '../research/bench/diagnosis-tables.js';

const USAGE = 'usage: npm run bench:diagnosis [-- --combos N] [--engine chromium|firefox] [--no-real] [--no-catalogue]';
const args = process.argv.slice(2);
const at = args.indexOf('--combos');
const combos = at >= 0 ? Number(args[at + 1]) : 8;
const eat = args.indexOf('--engine');
const engine = eat >= 0 ? args[eat + 1] : 'chromium';
if (
  !Number.isInteger(combos) ||
  combos < 0 ||
  !['chromium', 'firefox'].includes(engine) ||
  args.some(
    (a, i) => a.startsWith('--') && !['--combos', '--engine', '--no-real', '--no-catalogue'].includes(a) && i !== at + 1 && i !== eat + 1,
  )
) {
  console.error(USAGE);
  process.exit(2);
}
try {
  if (!args.includes('--no-real')) {
    const real = await benchRealHandins();
    if (real)
      console.log(`${realTable(real.rows)}\n\n(graded in ${real.seconds.toFixed(0)} s; catalogue ${JSON.stringify(real.diagnosis)})\n`);
    else console.log('../shared/real-handins is absent: the real hand-ins are skipped.\n');
  }
  if (!args.includes('--no-catalogue')) {
    const onCase = (c) => console.error(`${c.page}: ${c.truth.join(' + ')} -> ${c.verdict} ${c.named.join(' + ')} (${c.judged})`);
    const { cases } = await benchDiagnosis({ combos, engine, onCase });
    if (process.env.BENCH_CASES) fs.writeFileSync(process.env.BENCH_CASES, JSON.stringify(cases));
    console.log(`${casesTable(cases)}\n\n${confusionTable(confusion(cases))}\n\n${thresholdTable(cases)}`);
  }
} catch (error) {
  console.error(`bench-diagnosis: ${error.message}`);
  process.exit(1);
}
