// A class's grading, top to bottom: the hand-in files in, and out of them grades.csv, report.html,
// the similarity page and the feedback, with Moodle's worksheet and feedback zip when the inputs
// are Moodle's. The grader proper (course/grade/) knows no Moodle; the Moodle adapter is loaded
// only when the inputs ask for it (a worksheet, a download of every submission, or a zip that may
// be one cut short). Everything is written into a folder beside `out` and put in its place at the
// end; a run cut short is taken up where it stopped by the same call (the grader's README,
// "A run cut short").
import path from 'node:path';
import { strings } from './feedback/i18n.js';
import { stageOutput } from './out-folder.js';

// Whether the inputs are Moodle's: a worksheet, a zip of several hand-ins, or a refused zip that
// may be a download cut short (then the adapter stops the run and says so).
async function needsMoodle(worksheet, handins) {
  if (worksheet || handins.some((h) => h.bundle)) return true;
  if (!handins.some((h) => h.rejected)) return false;
  const { damagedDownload } = await import('./moodle/damaged.js');
  return handins.some((h) => h.rejected && damagedDownload(h.file, h.rejected));
}

/**
 * gradeClass({ inputs, out, worksheet, lang, fresh, against, root, ...grade() options }) ->
 * grade()'s result plus `outputs`: { dir, grades, report, similarity, feedback, worksheet,
 * filled, kept, unmatched, notes, outside (a line on the pages from elsewhere, or null) } (the
 * paths as published). `fresh`: grade every hand-in again, even those a cut run had finished.
 * `against`: `--against` specs ([LABEL=]DIR|ZIP), pages from elsewhere read before any render and
 * compared in the report and the similarity page; `lang` goes to the report, the feedback and
 * the worksheet's comments.
 */
export async function gradeClass({
  inputs,
  out = 'grading',
  worksheet = null,
  lang = 'es',
  fresh = false,
  against = null,
  root,
  ...options
}) {
  strings(lang);
  // Loaded here, not above: the grader brings in puppeteer, which a usage message does not need.
  const [{ grade, relativeToCwd, REPO_ROOT }, { openInputs }, { writeFeedbackPages }, { writeSimilarity }] = await Promise.all([
    import('./grade/grade.js'),
    import('./grade/handins.js'),
    import('./feedback/write.js'),
    import('./similarity/write.js'),
  ]);
  root ??= REPO_ROOT;
  out = path.resolve(out);
  if (worksheet && path.resolve(worksheet) === path.join(out, 'worksheet.csv')) {
    throw new Error(`run: the worksheet ${worksheet} would be overwritten by the filled one; keep the download outside ${out}`);
  }
  // The worksheet first, so a wrong one fails in a second, not after the hand-ins are read.
  const adapter = worksheet ? await import('./moodle/roundtrip.js') : null;
  const sheet = adapter?.readSheet(worksheet) ?? null;
  // Pages from elsewhere, read before the renders so a wrong folder fails in a second; their
  // reader is loaded only then (it reads earlier years' Moodle downloads).
  const outsideCorpus = against?.length ? await import('./similarity/outside-corpus.js') : null;
  const corpus = outsideCorpus ? await outsideCorpus.readOutside(against.map(outsideCorpus.parseAgainst)) : null;
  const opened = await openInputs(inputs, root);
  const stage = stageOutput(out, { fresh });
  const moodle = (await needsMoodle(worksheet, opened.handins))
    ? await (adapter ?? (await import('./moodle/roundtrip.js'))).openMoodle({ opened, sheet, out: stage.dir, lang })
    : null;
  stage.retirePrevious();
  const result = await grade({
    ...options,
    root,
    lang,
    similar: (await import('./similarity/pairs.js')).similarPairs,
    against: corpus,
    opened: { pages: opened.pages, handins: moodle?.handins ?? opened.handins },
    out: stage.dir,
    records: stage.records,
    shownAs: (file) => relativeToCwd(stage.final(file)),
  });
  const edge = moodle?.after(result);
  const label = edge?.label ?? ((g) => path.basename(g.file));
  const similarity = writeSimilarity({ out: stage.dir, graded: result.graded, kit: result.kit, label, outside: result.outside });
  const filled = edge?.fill?.() ?? {
    worksheet: null,
    feedback: writeFeedbackPages({
      dir: path.join(stage.dir, 'feedback'),
      graded: result.graded,
      lang,
      people: (g) => [label(g)],
      scenes: result.scenes,
      ...(edge ? { name: edge.feedbackName } : {}),
    }),
    filled: 0,
    kept: 0,
    unmatched: [],
  };
  stage.publish();
  const outputs = {
    dir: out,
    grades: path.join(out, 'grades.csv'),
    report: path.join(out, 'report.html'),
    similarity: stage.final(similarity),
    notes: moodle?.notes ?? [],
    ...filled,
    feedback: stage.final(filled.feedback),
    worksheet: filled.worksheet && stage.final(filled.worksheet),
    outside: result.outside && (await import('./similarity/outside-html.js')).outsideSummary(result.outside),
  };
  return { ...result, outputs };
}
