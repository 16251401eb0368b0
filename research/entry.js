// How a tool opens a lesson page with the research room in it: the import-map entries its static
// server adds to every page it serves (infra/browser.js startLab's `imports`), which put the
// research entry (research/page/index.js) where the page imports js/index.js. The page's text,
// line for line, and the shipped layer stay as the student has them.
export const RESEARCH_ENTRY = { './js/index.js': '/research/page/index.js' };
