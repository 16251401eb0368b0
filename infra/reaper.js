// The browsers' undertaker: every browser (and Xvfb) this Node process starts is killed when the
// process ends, however it ends, and the folders that die with it are removed. A 'exit' handler
// runs on process.exit() and a normal end, but not when Node is killed (SIGKILL, the terminal
// closed, the machine out of memory), and a browser started detached (puppeteer does, for
// Chromium and Firefox alike) keeps running then, with every child it forked; the throw-away
// profile puppeteer made for it, and a grading's work folder, would stay in the temporary folder
// for good. So a small watcher is started beside Node, in a process group of its own (a Ctrl-C
// in the terminal must not kill it before Node), reading what to kill and remove from a pipe:
// the kernel closes the pipe when Node dies, by any cause, and the watcher then kills what is
// still registered and removes the folders. A browser closed normally is struck off first, so a
// recycled process id is never killed.
import { spawn } from 'node:child_process';
import os from 'node:os';
import path from 'node:path';

// The watcher: '+pid' registers a process group (and the process, for a child that is not a
// group leader), '+@folder' a folder; '-pid' and '-@folder' strike them off. At the end of its
// input it kills what is left, then removes the folders (retried: a killed process may still
// hold a file for a moment).
const WATCHER = `
const fs = require('node:fs');
const groups = new Set();
const folders = new Set();
let text = '';
process.stdin.setEncoding('utf8');
process.stdin.on('data', (chunk) => {
  text += chunk;
  const lines = text.split('\\n');
  text = lines.pop();
  for (const line of lines) {
    const set = line[1] === '@' ? folders : groups;
    const name = line.slice(line[1] === '@' ? 2 : 1);
    line[0] === '+' ? set.add(name) : set.delete(name);
  }
});
process.stdin.on('close', () => {
  for (const pid of groups) for (const target of [-pid, Number(pid)]) try { process.kill(target, 'SIGKILL'); } catch {}
  for (const folder of folders) try { fs.rmSync(folder, { recursive: true, force: true, maxRetries: 5 }); } catch {}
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
 * Removes `folder` when this process ends without removing it (killed): a grading's work folder.
 * Returns forget(), for once the folder is removed as it should be.
 */
export function removeWithProcess(folder) {
  start()?.stdin.write(`+@${folder}\n`);
  return () => watcher?.stdin.write(`-@${folder}\n`);
}

/**
 * The throw-away profile puppeteer made for a browser it launched (`--user-data-dir=` for
 * Chromium, `--profile` for Firefox, in the temporary folder as puppeteer_dev_*_profile-*), or
 * null: a profile the caller gave is the caller's, never removed.
 */
export function throwAwayProfile(args = []) {
  const at = args.findIndex((a) => a === '--profile' || a === '-profile');
  const folder = at >= 0 ? args[at + 1] : args.find((a) => a.startsWith('--user-data-dir='))?.slice('--user-data-dir='.length);
  return folder && path.basename(folder).startsWith('puppeteer_dev_') && path.dirname(folder) === os.tmpdir() ? folder : null;
}

/**
 * Kills `child` (a ChildProcess) and its process group when this process ends, whichever way,
 * and removes its throw-away profile; strikes both off when it exits on its own, after killing
 * what is left of its group (a GPU process hung on a shader outlives its browser): puppeteer
 * removes the profile itself when the browser exits while Node runs.
 */
export function reapWithProcess(child) {
  const pid = child?.pid;
  if (!pid) return;
  const profile = throwAwayProfile(child.spawnargs);
  start()?.stdin.write(`+${pid}\n${profile ? `+@${profile}\n` : ''}`);
  const forget = () => {
    try {
      process.kill(-pid, 'SIGKILL');
    } catch {
      // ESRCH: the group has gone, or the child led none
    }
    watcher?.stdin.write(`-${pid}\n${profile ? `-@${profile}\n` : ''}`);
  };
  if (child.exitCode !== null || child.signalCode !== null) forget();
  else child.once('exit', forget);
}
