// The URL a tool gives a page (window.labPlugins, infra/open-page.js) to load the research
// room's plugin: the accuracy / speed variants, strict math and lab.geometryPass()
// (research/page/plugin.js). Node code imports this; the page imports the plugin itself.
export const RESEARCH_PLUGIN = '/research/page/plugin.js';
