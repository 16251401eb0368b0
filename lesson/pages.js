// The pages of the course and which of them are lessons: the one list the hand-in page, the kit
// builder, the grader, the benchmarks and the tests read.

/** Every page of the kit, at the kit's root. */
export const PAGES = ['simpleTexture.html', 'phong.html', 'envMapping.html', 'normalMapping.html'];

/**
 * The pages a student completes (handout, sections 3 to 5) and hands in; simpleTexture.html is
 * the finished example (section 2), so it is neither handed in nor graded.
 */
export const LESSONS = ['phong.html', 'envMapping.html', 'normalMapping.html'];

/** The ids of the script tags holding the GLSL, the ones startLab reads by default. */
export const SHADER_IDS = ['vertexShader', 'fragmentShader'];

/** 'phong.html' -> 'phong': the key used in scene files, CSV columns and image folders. */
export function lessonKey(page) {
  return page.replace(/\.html$/, '');
}
