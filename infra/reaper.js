// The browsers' undertaker: every browser (and Xvfb) this Node process starts is killed when the
// process ends, however it ends. A 'exit' handler runs on process.exit() and a normal end, but not
// when Node is killed (SIGKILL, the terminal closed, the machine out of memory), and a browser
// started detached (puppeteer does, for Chromium and Firefox alike) keeps running then, with
// every child it forked. So a small watcher is started beside Node, in a process group of its own
// (a Ctrl-C in the terminal must not kill it before Node), reading the process groups to kill from
// a pipe: the kernel closes the pipe when Node dies, by any cause, and the watcher then kills what
// is still registered. A browser closed normally is struck off first, so a recycled process id
// is never killed.
import { spawn } from 'node:child_process';

// The watcher: '+pid' registers a process group (and the process, for a child that is not a
// group leader), '-pid' strikes it off; at the end of its input, it kills what is left.
const WATCHER = `
const groups = new Set();
let text = '';
process.stdin.setEncoding('utf8');
process.stdin.on('data', (chunk) => {
  text += chunk;
  const lines = text.split('\\n');
  text = lines.pop();
  for (const line of lines) (line[0] === '+' ? groups.add(line.slice(1)) : groups.delete(line.slice(1)));
});
process.stdin.on('close', () => {
  for (const pid of groups) for (const target of [-pid, Number(pid)]) try { process.kill(target, 'SIGKILL'); } catch {}
  process.exit(0);
});
`;

let watcher = null;

function start() {
  if (watcher) return watcher;
  watcher = spawn(process.execPath, ['-e', WATCHER], { detached: true, stdio: ['pipe', 'ignore', 'ignore'] });
  watcher.on('error', () => {
    watcher = null; // nothing to watch with: the 'exit' handlers still cover a normal end
  });
  // Neither the watcher nor its pipe keeps Node running.
  watcher.unref();
  watcher.stdin.on('error', () => {});
  watcher.stdin.unref?.();
  return watcher;
}

/** The pid of the watcher (tests check that it goes too, once Node has gone). */
export const watcherPid = () => watcher?.pid ?? null;

/**
 * Kills `child` (a ChildProcess) and its process group when this process ends, whichever way;
 * strikes it off when it exits on its own, after killing what is left of its group (a GPU
 * process hung on a shader outlives its browser).
 */
export function reapWithProcess(child) {
  const pid = child?.pid;
  if (!pid) return;
  start()?.stdin.write(`+${pid}\n`);
  const forget = () => {
    try {
      process.kill(-pid, 'SIGKILL');
    } catch {
      // ESRCH: the group has gone, or the child led none
    }
    watcher?.stdin.write(`-${pid}\n`);
  };
  if (child.exitCode !== null || child.signalCode !== null) forget();
  else child.once('exit', forget);
}
