// A grading scene's note (in the grading scenes' list: what the scene checks), in the reader's language:
// a note is { es, en }, or one text for every language (a hidden scene file may have either).

/** The note of a scene in `lang` ('es' or 'en'); '' when there is none. */
export function sceneNote(note, lang) {
  if (!note) return '';
  if (typeof note === 'string') return note;
  return String(note[lang] ?? note.en ?? note.es ?? '');
}
