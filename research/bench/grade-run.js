// One run of `npm run grade` as the cut benchmark drives it: a process timed in wall-clock and CPU
// seconds, cut by a signal once its progress says enough hand-ins are finished, and the processes
// of the run still alive a few seconds after the cut. Those are found two ways: the descendants of
// the grader when it is cut, and every process whose environment carries the run's mark (a
// browser forked after the count, or re-parented once the grader died). Linux only (/proc).
import { spawn } from 'node:child_process';
import crypto from 'node:crypto';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { sampleTreeCpu } from './process-cpu.js';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const GRADE = path.join(ROOT, 'tools', 'grade.js');
const MARK = 'SHADER_LAB_RUN';

function readProc(pid, file) {
  try {
    return fs.readFileSync(`/proc/${pid}/${file}`);
  } catch {
    return null;
  }
}
const pids = () => fs.readdirSync('/proc').filter((name) => /^\d+$/.test(name));
/** Whether `pid` runs (a zombie has exited; only its parent has not read its status yet). */
export const alive = (pid) => {
  const stat = readProc(pid, 'stat')?.toString();
  return Boolean(stat) && stat.slice(stat.lastIndexOf(')') + 2, stat.lastIndexOf(')') + 3) !== 'Z';
};

/** Every live process below `root` (not itself). */
export function descendants(root) {
  const children = new Map();
  for (const pid of pids()) {
    const stat = readProc(pid, 'stat')?.toString();
    if (!stat) continue;
    const ppid = stat.slice(stat.lastIndexOf(')') + 2).split(' ')[1];
    if (!children.has(ppid)) children.set(ppid, []);
    children.get(ppid).push(pid);
  }
  const found = [];
  const walk = (pid) => (children.get(pid) ?? []).forEach((c) => (found.push(c), walk(c)));
  walk(String(root));
  return found.filter(alive);
}

/** Every live process whose environment holds MARK=`token`. */
export function marked(token) {
  const needle = Buffer.from(`${MARK}=${token}\0`);
  return pids().filter((pid) => readProc(pid, 'environ')?.includes(needle) && alive(pid));
}

/** `pid`'s command name, for the message naming a process left behind. */
const nameOf = (pid) => readProc(pid, 'comm')?.toString().trim() ?? '?';

/**
 * Runs `npm run grade` with `args` in `cwd`. `cut`: { done, signal } sends `signal` once the
 * progress says `done` hand-ins are finished. Resolves { code, signal, seconds, cpu (CPU seconds
 * of the grader and its browsers, which the machine's other work does not inflate), reused,
 * drawingsReused (the catalogue's drawings taken from the cut run's record), stdout, stderr,
 * left (processes of the run alive `settleMs` after the cut: [{ pid, name }]), outMissing }.
 */
export function runGrade(args, { cwd, cut = null, settleMs = 5000 }) {
  const token = crypto.randomUUID();
  const started = Date.now();
  const child = spawn(process.execPath, [GRADE, ...args], {
    cwd,
    env: { ...process.env, [MARK]: token },
    stdio: ['ignore', 'pipe', 'pipe'],
  });
  const cpu = sampleTreeCpu({ root: child.pid });
  let stderr = '';
  let stdout = '';
  let reused = null;
  let seen = [];
  let cutting = null;
  child.stdout.setEncoding('utf8');
  child.stdout.on('data', (text) => (stdout += text));
  // Its last line may come after 'exit': read to the end (a process of the run still holding the pipe is given 2 s).
  const read = new Promise((r) => (child.stdout.once('end', r), child.stdout.once('error', r)));
  child.stderr.setEncoding('utf8');
  child.stderr.on('data', (text) => {
    stderr += text;
    for (const [, done] of text.matchAll(/^grading: (\d+)\/\d+ hand-ins/gm)) {
      reused ??= Number(/reused from the run cut before/.test(text) ? done : 0);
      if (cut && !cutting && Number(done) >= cut.done) {
        seen = descendants(child.pid);
        cutting = Date.now();
        child.kill(cut.signal);
      }
    }
  });
  return new Promise((resolve) => {
    child.on('exit', async (code, signal) => {
      const seconds = (Date.now() - started) / 1000;
      const cpuSeconds = cpu.stop();
      await Promise.race([read, new Promise((r) => setTimeout(r, 2000))]);
      let left = [];
      if (cutting) {
        await new Promise((r) => setTimeout(r, Math.max(0, cutting + settleMs - Date.now())));
        left = [...new Set([...seen.filter(alive), ...marked(token)])].map((pid) => ({ pid, name: nameOf(pid) }));
      }
      resolve({
        code,
        signal,
        seconds,
        cpu: cpuSeconds,
        reused,
        drawingsReused: Number(/catalogue of mistakes: (\d+) drawings reused/.exec(stdout)?.[1] ?? 0),
        stdout,
        stderr,
        left,
        cutAt: cutting ? cutting - started : null,
        processes: seen.length,
      });
    });
  });
}
