// Judging one setup's drawings of one lesson as the kit's self-check judges a student's: each
// render compared with the reference under the limits of that renderer (a row of the calibration
// table), and each wrong candidate named from the kit's signatures. No browser: the drawing run
// and its replay from a run's renders judge alike.
import { MAX_OFF_SHARE, MAX_MEAN_DIFF } from '../../lesson/metric.js';
import { compareFor } from '../../lesson/metric-across.js';
import { checkedScene } from '../../lesson/signature.js';
import { nameCandidate } from './calibration-naming.js';

/**
 * The rows of one setup's drawings of one lesson (`drawn`: [{ candidate, scene, image }]) against
 * the `references` (by "key/scene") under `limits` (limitsFor), and, with the page's kit
 * `signatures`, what the self-check names each wrong candidate: { rows, named } (calibrate's).
 */
export function judgeDrawn({ setup, key, drawn, references, limits, signatures = null }) {
  const judged = { maxOffShare: MAX_OFF_SHARE, maxMeanDiff: MAX_MEAN_DIFF, ...limits };
  const rows = [];
  const checked = new Map(); // candidate -> [{ name, pass, cells }], what the self-check names from
  for (const { candidate, scene, image } of drawn) {
    const reference = references[`${key}/${scene.name}`];
    const c = compareFor(reference, image, limits);
    rows.push({
      engine: setup,
      page: key,
      scene: scene.name,
      candidate: candidate.name,
      correct: candidate.correct,
      meant: candidate.fails.includes(scene.name),
      offShare: c.offShare,
      meanDiff: c.meanDiff,
      limits: judged,
      pass: c.pass,
    });
    if (signatures && !candidate.correct) {
      if (!checked.has(candidate)) checked.set(candidate, []);
      checked.get(candidate).push(checkedScene(scene.name, c.pass, reference, image));
    }
  }
  const named = [...checked].map(([candidate, results]) =>
    nameCandidate({ engine: setup, page: key, candidate, results, signatures, limits }),
  );
  return { rows, named };
}
