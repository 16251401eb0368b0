// The grading worksheet's column names, as Moodle translates them. Moodle's importer
// (mod/assign/feedback/offline/importgradeslib.php, init()) finds its columns by these exact
// strings in the site's language: get_string('gradenoun') (core; 'grade' before 4.1),
// get_string('recordid', 'assign'), get_string('lastmodifiedgrade', 'assign'), and each
// feedback plugin's editor field, for the comments plugin get_string('pluginname',
// 'assignfeedback_comments') (mod/assign/feedback/comments/locallib.php, get_editor_fields()).
// The worksheet also has get_string('maxgrade', 'assign') (or 'scale') and, for group
// assignments, get_string('submissionteam', 'assign') (mod/assign/gradingtable.php).
//
// English: mod/assign/lang/en/assign.php (note 'hiddenuser' = 'Participant ' with its space,
// 'maxgrade' = 'Maximum Grade'), lang/en/moodle.php, mod/assign/feedback/comments/lang/en/.
// Spanish: Moodle's own language pack is not in moodle/moodle; these are the 'es' pack (AMOS
// export, version 4.4) as the projectestac/odissea repository ships it in html/langpacks/es/:
// assign.php, moodle.php ('gradenoun', 'fullname'), assignfeedback_comments.php, langconfig.php ('decsep'
// = ','). The es_mx pack words some strings differently and is not supported.

export const WORKSHEET_LANGUAGES = {
  en: {
    identifier: 'Identifier',
    participant: 'Participant', // get_string('hiddenuser', 'assign'), trailing space trimmed
    fullname: 'Full name',
    grade: 'Grade',
    maxGrade: 'Maximum Grade',
    scale: 'Scale',
    modified: 'Last modified (grade)',
    group: 'Group',
    defaultGroup: 'Default group',
    comments: 'Feedback comments',
    decimalSeparator: '.',
  },
  es: {
    identifier: 'Identificador',
    participant: 'Participante',
    fullname: 'Nombre completo',
    grade: 'Calificación',
    maxGrade: 'Calificación máxima',
    scale: 'Escala',
    modified: 'Última modificación (calificación)',
    group: 'Grupo',
    defaultGroup: 'Grupo predeterminado',
    comments: 'Comentarios de retroalimentación',
    decimalSeparator: ',',
  },
};

/** The columns Moodle's importer cannot do without (importgradeslib.php returns false without them). */
export const REQUIRED_COLUMNS = ['identifier', 'grade', 'modified'];
