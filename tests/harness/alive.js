// Whether a process is still running: signal 0 checks that it exists without touching it (kill(2)).
export const alive = (pid) => {
  try {
    process.kill(pid, 0);
    return true;
  } catch {
    return false;
  }
};
