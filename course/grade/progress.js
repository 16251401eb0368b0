// What `npm run grade` says while it works (the grade CLI): hand-ins done of the total and the
// time left, estimated from the hand-ins graded so far (the references, drawn first, are left
// out: they are no hand-in's cost). One line rewritten in place on a terminal, plain lines
// otherwise (a log file, CI).

const clock = (s) => (s >= 90 ? `${Math.floor(s / 60)} min ${String(Math.round(s % 60)).padStart(2, '0')} s` : `${Math.round(s)} s`);

/**
 * progressReporter({ tty, write, now }) -> { update(event), secondsPerHandin() }.
 * update takes grade()'s onProgress events ({ done, total, reused, file, total100 }); the first
 * one comes once the references are drawn and starts the clock; `reused`, the hand-ins an earlier
 * run of the same grading finished, count as done and not in the time per hand-in.
 */
export function progressReporter({ tty = false, write, now = () => Date.now() }) {
  let started = null;
  let done = 0;
  let reused = 0;
  return {
    update(event) {
      if (started === null) [started, reused] = [now(), event.reused ?? 0];
      done = event.done - reused;
      const spent = (now() - started) / 1000;
      const last = event.file
        ? `, last ${event.file.split(/[\\/]/).pop()}: ${event.total100}`
        : reused
          ? `, ${reused} reused from the run cut before`
          : '';
      const left = done > 0 && event.done < event.total ? `, about ${clock((spent / done) * (event.total - event.done))} left` : '';
      const line = `grading: ${event.done}/${event.total} hand-ins${last}${left}`;
      write(tty ? `\r\x1b[K${line}` : `${line}\n`);
    },
    /** Seconds per hand-in so far (null before the first is done). */
    secondsPerHandin() {
      return done > 0 ? (now() - started) / 1000 / done : null;
    },
  };
}
