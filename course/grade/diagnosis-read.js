// What the pages people read (the report, the feedback pages, the worksheet's comment) take from
// a page's diagnosis (the grader's createDiagnosis): read through here only, so a change in what a
// diagnosis holds is one edit here.

/**
 * A graded page's diagnosis as the readers use it, or null when there is none (the page passes,
 * does not compile, or was not compared): { failing: scene names, matches: [[{ id, name: { es, en },
 * what: { es, en } }]] (each match one mistake or several made together, closest first; [] when
 * no known mistake matches), inspect: the inspector's URL keys of the first match that names
 * one (null otherwise) }.
 */
export function readDiagnosis(page) {
  const d = page?.diagnosis;
  if (!d) return null;
  const matches = d.matches ?? [];
  const inspect = matches.flat().find((m) => m.inspect)?.inspect ?? null;
  return { failing: d.scenes ?? [], matches, inspect };
}

/** Every mistake a diagnosis names, once each, in the order named: [{ id, name, what }]. */
export function namedMistakes(page) {
  const seen = new Map();
  for (const m of readDiagnosis(page)?.matches.flat() ?? []) if (!seen.has(m.id)) seen.set(m.id, m);
  return [...seen.values()];
}
