// What a student reads of their grading (the feedback page, and the comment Moodle's worksheet
// carries), in Spanish (the course's language) and English; `npm run grade -- --lang es|en` picks one.

export const LANGS = ['es', 'en'];

const STRINGS = {
  es: {
    title: 'Práctica 03 — corrección automática',
    total: (t) => `Nota automática: ${t} / 100`,
    totalNote: 'Cada escena se compara con la imagen de la solución; la escena cuenta si como mucho el 0,1 % de los píxeles difiere en más de 8/255. El profesor revisa y puede ajustar la nota.',
    page: (page, score, got, of) => `${page}: ${score} / 100 (${got} de ${of} puntos)`,
    failing: 'Fallan',
    pixelsOff: (pct) => `${pct} de píxeles distintos`,
    trouble: 'se colgó o falló dos veces; lo revisa el profesor',
    skipped: 'sin probar',
    notCompiled: 'No compila',
    compileAt: (stage, line) => `${stage === 'vertex' ? 'vertex' : 'fragment'} shader, línea ${line}`,
    seeFeedback: 'los errores están en la hoja de retroalimentación',
    seeBelow: 'los errores están más abajo',
    more: (n) => `y ${n} más`,
    rejected: (why) => `No se pudo corregir la entrega: ${why}. El profesor la revisará a mano.`,
    several: (n) => `Hay ${n} entregas para este participante; el profesor decide cuál corregir.`,
    warnings: 'Avisos',
    scene: 'Escena',
    points: 'Puntos',
    result: 'Resultado',
    pass: 'Bien',
    fail: 'Mal',
    reference: 'Referencia (solución)',
    student: 'Tu imagen',
    difference: 'Diferencia',
    noImage: 'sin imagen',
    compileErrors: 'Errores de compilación (en las líneas de tu archivo)',
    authors: 'Autores',
    generated: (date) => `Generado el ${date}.`,
  },
  en: {
    title: 'Práctica 03 — automatic grading',
    total: (t) => `Automatic grade: ${t} / 100`,
    totalNote: 'Each scene is compared with the solution\'s image; a scene counts when at most 0.1% of its pixels differ by more than 8/255. The instructor reviews and may adjust the grade.',
    page: (page, score, got, of) => `${page}: ${score} / 100 (${got} of ${of} points)`,
    failing: 'Failing',
    pixelsOff: (pct) => `${pct} of pixels off`,
    trouble: 'hung or failed twice; the instructor looks at it',
    skipped: 'not tried',
    notCompiled: 'Does not compile',
    compileAt: (stage, line) => `${stage === 'vertex' ? 'vertex' : 'fragment'} shader, line ${line}`,
    seeFeedback: 'the errors are in the feedback page',
    seeBelow: 'the errors are below',
    more: (n) => `and ${n} more`,
    rejected: (why) => `The hand-in could not be graded: ${why}. The instructor will look at it by hand.`,
    several: (n) => `There are ${n} hand-ins for this participant; the instructor decides which one to grade.`,
    warnings: 'Warnings',
    scene: 'Scene',
    points: 'Points',
    result: 'Result',
    pass: 'Pass',
    fail: 'Fail',
    reference: 'Reference (solution)',
    student: 'Your render',
    difference: 'Difference',
    noImage: 'no image',
    compileErrors: 'Compile errors (at the lines of your file)',
    authors: 'Authors',
    generated: (date) => `Generated on ${date}.`,
  },
};

/** The strings of one language; an unknown one is an error naming the known ones. */
export function strings(lang) {
  if (!STRINGS[lang]) throw new Error(`course/feedback/i18n.js: language must be one of ${LANGS.join(', ')}, got ${JSON.stringify(lang)}`);
  return STRINGS[lang];
}

/** A number as the language writes it: 83.3 -> "83,3" in Spanish. */
export function formatNumber(value, lang, digits) {
  const text = digits === undefined ? String(value) : value.toFixed(digits);
  return lang === 'es' ? text.replace('.', ',') : text;
}

/** A share (0.198) as a percentage ("19,8 %" / "19.8%"). */
export function formatPercent(share, lang) {
  const digits = share === 0 || share >= 0.1 ? 1 : share >= 0.01 ? 2 : 3;
  const number = formatNumber(100 * share, lang, digits);
  return lang === 'es' ? `${number} %` : `${number}%`;
}
