// What a student reads of their grading (the feedback page, and the comment Moodle's worksheet
// carries), in Spanish (the course's language) and English; `npm run grade -- --lang es|en` picks one.

export const LANGS = ['es', 'en'];

const STRINGS = {
  es: {
    title: 'Práctica 03 — corrección automática',
    total: (t) => `Nota automática: ${t} / 100`,
    totalNote:
      'Cada escena se compara con la imagen de la solución; la escena cuenta si como mucho el 0,1 % de los píxeles difiere en más de 8/255. El profesor revisa y puede ajustar la nota.',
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
    quote: (name) => `«${name}»`,
    either: ' o ',
    looksLike: (names) => `Parece un error conocido: ${names}`,
    looksLikeScene: (names) => `Coincide con ${names}`,
    noKnownMistake: 'No coincide con ningún error conocido del catálogo',
    asGiven: 'Sus shaders son los del kit, sin cambios: la página está por hacer',
    diagnosis: 'Diagnóstico',
    openScene: 'abrir en tu página',
    withInspector: (v) => `con el inspector en ${v}`,
    passingScenes: (n) => `${n} ${n === 1 ? 'escena que pasa' : 'escenas que pasan'}`,
    thisFile: 'esta página',
    whereToSave: (file) =>
      `Los enlaces «abrir en tu página» abren tu propia página de la práctica con los parámetros de la escena: guarda ${file} en la carpeta de tu kit (junto a phong.html), sirve la carpeta con python3 -m http.server 8000 y abre http://localhost:8000/${file}.`,
  },
  en: {
    title: 'Práctica 03 — automatic grading',
    total: (t) => `Automatic grade: ${t} / 100`,
    totalNote:
      "Each scene is compared with the solution's image; a scene counts when at most 0.1% of its pixels differ by more than 8/255. The instructor reviews and may adjust the grade.",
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
    quote: (name) => `“${name}”`,
    either: ' or ',
    looksLike: (names) => `Looks like a known mistake: ${names}`,
    looksLikeScene: (names) => `Matches ${names}`,
    noKnownMistake: 'No known mistake of the catalogue matches',
    asGiven: "Its shaders are the kit's, unchanged: the page is still to be done",
    diagnosis: 'Diagnosis',
    openScene: 'open on your page',
    withInspector: (v) => `with the inspector on ${v}`,
    passingScenes: (n) => `${n} passing ${n === 1 ? 'scene' : 'scenes'}`,
    thisFile: 'this page',
    whereToSave: (file) =>
      `The “open on your page” links open your own lesson page with the scene's parameters: save ${file} in your kit's folder (beside phong.html), serve the folder with python3 -m http.server 8000 and open http://localhost:8000/${file}.`,
  },
};

/** The strings of one language; an unknown one is an error naming the known ones. */
export function strings(lang) {
  if (!STRINGS[lang]) throw new Error(`i18n: language must be one of ${LANGS.join(', ')}, got ${JSON.stringify(lang)}`);
  return STRINGS[lang];
}

/**
 * The mistakes the grader's diagnosis names, in `lang`: `«a»`, `«a» + «b»` for a
 * pair, joined by "or" when several match alike.
 */
export function mistakeNames(diagnosis, lang) {
  const t = strings(lang);
  const names = diagnosis.matches.map((pair) => pair.map((m) => t.quote(m.name[lang])).join(' + ')).join(t.either);
  return diagnosis.partial && diagnosis.rest ? `${names}; ${diagnosis.rest.text[lang]}` : names;
}

/** What to check for each mistake a diagnosis names, once each, in `lang`. */
export function mistakeAdvice(diagnosis, lang) {
  const seen = new Map();
  for (const m of diagnosis.matches.flat()) seen.set(m.id, m.what[lang]);
  return [...seen.values()];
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
