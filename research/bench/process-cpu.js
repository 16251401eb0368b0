// CPU seconds spent by this Node process and every process below it (the browsers, their GPU and
// renderer processes), sampled from /proc (proc(5): utime and stime, fields 14 and 15 of
// /proc/PID/stat, in clock ticks). Wall-clock time on a shared machine says as much about the
// other work on it as about the grader; CPU time says what the grading itself costs. Linux only.
// The renderers are not children Node waits for (Chromium's zygote forks them), so getrusage's
// children total misses them: hence the sampling, once a second (a read of /proc is cheap at
// that rate: bench RESULTS, "CPU sampling"). What a process spends after its last sample (at
// most `everyMs`) is missed.
import fs from 'node:fs';

const TICKS_PER_SECOND = 100; // USER_HZ, 100 on Linux (sysconf(_SC_CLK_TCK))

function readStat(pid) {
  try {
    const text = fs.readFileSync(`/proc/${pid}/stat`, 'utf8');
    const fields = text.slice(text.lastIndexOf(')') + 2).split(' '); // fields[0] is field 3, state
    return { ppid: Number(fields[1]), ticks: Number(fields[11]) + Number(fields[12]) };
  } catch {
    return null; // gone between listing and reading
  }
}

/** Starts sampling; read() is the CPU seconds the tree spent since the start, stop() too, and stops. */
export function sampleTreeCpu({ root = process.pid, everyMs = 1000 } = {}) {
  const seen = new Map(); // pid -> { first, last } ticks
  const sample = () => {
    const stats = new Map();
    for (const name of fs.readdirSync('/proc')) {
      if (!/^\d+$/.test(name)) continue;
      const stat = readStat(name);
      if (stat) stats.set(Number(name), stat);
    }
    const inTree = (pid) => {
      for (let p = pid, hops = 0; p > 1 && hops < 64; p = stats.get(p)?.ppid ?? 0, hops++) if (p === root) return true;
      return false;
    };
    for (const [pid, { ticks }] of stats) {
      if (!inTree(pid)) continue;
      const entry = seen.get(pid);
      if (entry) entry.last = Math.max(entry.last, ticks);
      else seen.set(pid, { first: 0, last: ticks });
    }
  };
  // Processes already there at the start count from their current ticks, new ones from zero.
  sample();
  for (const entry of seen.values()) entry.first = entry.last;
  const timer = setInterval(sample, everyMs);
  timer.unref();
  const read = () => {
    sample();
    let ticks = 0;
    for (const { first, last } of seen.values()) ticks += last - first;
    return ticks / TICKS_PER_SECOND;
  };
  return {
    read,
    stop() {
      clearInterval(timer);
      return read();
    },
  };
}
