// The rooms of the repository and the one direction their imports may point (README, "Rooms"):
// the lesson core (lesson/) <- the shipped layer (js/, handin/) <- infra/ <- course/ <- research/
// <- tools/, with tests/ on top. `npm test` runs this first, so an import that points up fails the suite
// with the name of the rule it breaks.
const SHIPPED = '^(lesson|js|handin)/';
const BUILTIN = ['core'];

/** `from` may import nothing under any of `rooms`. */
const below = (name, from, rooms, comment) => ({
  name,
  comment,
  severity: 'error',
  from: { path: from },
  to: { path: `^(${rooms.join('|')})/` },
});

module.exports = {
  forbidden: [
    {
      name: 'shipped-tree-is-closed',
      comment: 'The kit ships lesson/, js/, handin/, data/ and the pages: they may import only each other and the packages the kit ships.',
      severity: 'error',
      from: { path: SHIPPED },
      to: { pathNot: `${SHIPPED}|^node_modules/`, dependencyTypesNot: BUILTIN },
    },
    {
      name: 'lesson-core-is-pure',
      comment:
        'lesson/ says what a lesson page is (pages, shader tags, URL, capture, comparison, hand-in format) for every room: it imports only itself.',
      severity: 'error',
      from: { path: '^lesson/' },
      to: { pathNot: '^lesson/', dependencyTypesNot: BUILTIN },
    },
    {
      name: 'handin-is-the-students-page',
      comment: 'handin/ is the hand-in page and its CLI; what other rooms share with it lives in lesson/.',
      severity: 'error',
      from: { pathNot: '^(handin|tests)/' },
      to: { path: '^handin/' },
    },
    below(
      'infra-below-course',
      '^infra/',
      ['course', 'research', 'tools', 'tests'],
      'infra/ opens pages and serves files for every room above it.',
    ),
    below(
      'course-below-research',
      '^course/',
      ['research', 'tools', 'tests'],
      'The course room (kit, grader, Moodle) never depends on the research room or the CLIs.',
    ),
    below('research-below-tools', '^research/', ['tools', 'tests'], 'The research room is driven by the CLIs, never the reverse.'),
    below('tools-below-tests', '^tools/', ['tests'], 'Nothing imports the tests.'),
    below(
      'grader-knows-no-moodle',
      '^course/(grade|kit)/',
      ['course/moodle'],
      'The grader goes from hand-in files to results; the Moodle adapter sits at its edge.',
    ),
    {
      name: 'no-circular',
      comment: 'A cycle makes two modules one concern.',
      severity: 'error',
      from: {},
      to: { circular: true },
    },
    {
      name: 'not-to-unresolvable',
      comment:
        'An import that resolves to nothing fails at run time (an absolute path is a URL the static server answers, imported inside a page).',
      severity: 'error',
      from: {},
      to: { couldNotResolve: true, pathNot: '^/' },
    },
    {
      name: 'not-to-dev-dep',
      comment: 'What a command or page needs at run time is in dependencies (npm ci --omit=dev must be enough).',
      severity: 'error',
      from: { path: '^(js|handin|infra|course|research|tools)/' },
      to: { dependencyTypes: ['npm-dev'] },
    },
  ],
  options: {
    doNotFollow: { path: 'node_modules' },
    exclude: { path: '^(node_modules|dist|grading|tests/output|\\.cache)/' },
    enhancedResolveOptions: { exportsFields: ['exports'], conditionNames: ['import', 'require', 'node', 'default'] },
  },
};
