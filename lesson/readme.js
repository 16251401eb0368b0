// The hand-in readme (handout, section 6): the authors, the hours each spent, the design
// decisions the handout left open and the sources consulted. The hand-in page writes it from its
// form, the hand-in CLI checks a file written by hand in the same shape, and the grader reads it
// back for its report, so the three share this one format.
//
// Messages for the student come in Spanish and English ({ es, en }): the course is in Spanish.

const MAX_HOURS = 500; // per author; more is a typo (minutes, or a missing decimal separator)

const SECTIONS = {
  authors: { title: 'Autores · Authors', match: /autor|author/i },
  decisions: { title: 'Decisiones de diseño · Design decisions', match: /decisi|design/i },
  sources: { title: 'Fuentes consultadas · Sources consulted', match: /fuente|source/i },
};

/** "10,5" or "10.5 h" -> 10.5; anything else -> NaN. */
export function parseHours(value) {
  const text = String(value ?? '')
    .trim()
    .replace(/\s*h(oras?|ours?)?$/i, '')
    .replace(',', '.');
  return /^\d+(\.\d+)?$/.test(text) ? Number(text) : NaN;
}

/** What is missing or wrong in the fields, as [{ es, en }]; empty when the readme can be written. */
export function readmeProblems({ group, authors = [], decisions = '', sources = '' }) {
  const problems = [];
  if (!/^\d{1,3}$/.test(String(group ?? '').trim()) || Number(group) < 1) {
    problems.push({ es: 'Falta el número de grupo (un número, p. ej. 7).', en: 'The group number is missing (a number, e.g. 7).' });
  }
  const named = authors.filter((a) => String(a.name ?? '').trim() || String(a.hours ?? '').trim());
  if (named.length === 0) problems.push({ es: 'Falta al menos un autor.', en: 'At least one author is needed.' });
  named.forEach((author, i) => {
    const who = String(author.name ?? '').trim();
    if (!who) problems.push({ es: `Autor ${i + 1}: falta el nombre.`, en: `Author ${i + 1}: the name is missing.` });
    const hours = parseHours(author.hours);
    if (!(hours > 0 && hours <= MAX_HOURS)) {
      const label = who || String(i + 1);
      problems.push({
        es: `Autor ${label}: las horas dedicadas deben ser un número entre 0 y ${MAX_HOURS} (p. ej. 12,5).`,
        en: `Author ${label}: hours spent must be a number between 0 and ${MAX_HOURS} (e.g. 12.5).`,
      });
    }
  });
  if (!String(decisions).trim()) {
    problems.push({
      es: 'Faltan las decisiones de diseño (si no tomasteis ninguna, escribid «Ninguna» y por qué).',
      en: 'Design decisions are missing (if you took none, write "None" and why).',
    });
  }
  if (!String(sources).trim()) {
    problems.push({
      es: 'Faltan las fuentes consultadas (si solo usasteis el guion y la API, escribidlo).',
      en: 'Sources consulted are missing (if you used only the handout and the API docs, say so).',
    });
  }
  return problems;
}

/** The readme text (Markdown). Call readmeProblems first: this does not check. */
export function formatReadme({ group, authors, decisions, sources }) {
  const n = String(Number(group)).padStart(2, '0');
  const list = authors
    .filter((a) => String(a.name ?? '').trim())
    .map((a) => `- ${String(a.name).trim().replace(/\s+/g, ' ')}: ${parseHours(a.hours)} h`);
  return [
    `# VID práctica 03 — Grupo ${n}`,
    '',
    `## ${SECTIONS.authors.title}`,
    '',
    ...list,
    '',
    `## ${SECTIONS.decisions.title}`,
    '',
    String(decisions).trim(),
    '',
    `## ${SECTIONS.sources.title}`,
    '',
    String(sources).trim(),
    '',
  ].join('\n');
}

/**
 * Reads a readme back into { group, authors: [{ name, hours }], decisions, sources }. Tolerant:
 * a readme written by hand may lack sections, which then come back empty (null group).
 */
export function parseReadme(text) {
  const lines = String(text ?? '')
    .replace(/\r\n?/g, '\n')
    .split('\n');
  const fields = { group: null, authors: [], decisions: '', sources: '' };
  const title = lines.find((l) => /^#\s/.test(l)) ?? '';
  const group = /grupo|group/i.test(title) ? /(\d{1,3})\s*$/.exec(title.trim()) : null;
  if (group) fields.group = Number(group[1]);
  let section = null;
  const body = { decisions: [], sources: [] };
  for (const line of lines) {
    const heading = /^#{2,}\s+(.*)$/.exec(line);
    if (heading) {
      section = Object.keys(SECTIONS).find((k) => SECTIONS[k].match.test(heading[1])) ?? null;
      continue;
    }
    if (section === 'authors') {
      const m = /^\s*[-*]\s+(.+?)\s*:\s*(\S+(?:\s*h(?:oras?|ours?)?)?)\s*$/i.exec(line);
      if (m) fields.authors.push({ name: m[1], hours: parseHours(m[2]) });
    } else if (section) {
      body[section].push(line);
    }
  }
  fields.decisions = body.decisions.join('\n').trim();
  fields.sources = body.sources.join('\n').trim();
  return fields;
}

/** Problems of a readme written by hand, in the same words as the form's. */
export function readmeTextProblems(text, group) {
  const fields = parseReadme(text);
  return readmeProblems({ ...fields, group: group ?? fields.group });
}
