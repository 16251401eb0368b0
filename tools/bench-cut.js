#!/usr/bin/env node
// npm run bench:cut [-- --handins N] [--jobs J] [--scenes FILE] [--cuts 1,3]: a class of N hand-ins (default 30)
// graded uncut, then cut with SIGINT and SIGKILL at about a third and two thirds and started again;
// prints, per cut, the time and CPU seconds of the run started again against the uncut one's, the hand-ins reused,
// the processes of the run left 5 s after the cut and whether the outputs match the uncut run's
// byte for byte (benchCut).
// Exit codes: 0 measured and every check held, 1 a check failed or the grader could not run, 2 bad arguments.
import os from 'node:os';
import { parseArgs } from 'node:util';
import { benchCut, cutTable, CUTS } from '../research/bench/cut.js';

const USAGE = `usage: npm run bench:cut -- [--handins N (default 30)] [--jobs J (default 2)] [--scenes FILE] [--cuts I,J (of 1-${CUTS.length}, default all)]`;
let values;
try {
  ({ values } = parseArgs({
    options: {
      handins: { type: 'string', default: '30' },
      jobs: { type: 'string', default: '2' },
      scenes: { type: 'string' },
      cuts: { type: 'string', default: CUTS.map((_, i) => i + 1).join(',') },
      help: { type: 'boolean', short: 'h' },
    },
  }));
} catch (err) {
  console.error(`bench-cut: ${err.message}\n${USAGE}`);
  process.exit(2);
}
const [count, jobs] = [Number(values.handins), Number(values.jobs)];
const cases = values.cuts.split(',').map((i) => CUTS[Number(i) - 1]);
if (values.help || !(Number.isInteger(count) && count >= 3) || !(Number.isInteger(jobs) && jobs >= 1) || cases.includes(undefined)) {
  console.error(
    values.help ? USAGE : `bench-cut: --handins must be a whole number >= 3, --jobs >= 1, --cuts numbers of 1-${CUTS.length}\n${USAGE}`,
  );
  process.exit(values.help ? 0 : 2);
}
try {
  const load = os.loadavg()[0];
  const rows = await benchCut({
    count,
    jobs,
    scenes: values.scenes,
    cases,
    work: os.tmpdir(),
    onLine: (r) =>
      console.error(
        `${r.name}: ${r.seconds.toFixed(1)} s, ${r.cpu.toFixed(1)} CPU s${r.kept ? `; outputs not as uncut kept in ${r.kept}` : ''}`,
      ),
  });
  console.log(
    `${cutTable(rows)}\n\n${count} hand-ins, --jobs ${jobs}, load average ${load.toFixed(1)} before, ${os.loadavg()[0].toFixed(1)} after`,
  );
  const failed = rows.filter((r) => r.left.length || r.previousShown || !r.identical || r.code !== 0);
  if (failed.length) throw new Error(`bench-cut: checks failed for ${failed.map((r) => r.name).join('; ')}`);
} catch (err) {
  console.error(err.message);
  process.exit(1);
}
