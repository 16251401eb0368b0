// One lesson page of one hand-in: the student's shaders drawn by a render worker
// (drawHandin) for every scene, each image compared with the solution's
// (compareImages), the page's score, and what the page reported, as data:
// lab.shaderErrors' { stage, line, message } at the student's own lines, never text matched.
import fs from 'node:fs';
import path from 'node:path';
import { lessonKey } from '../../lesson/pages.js';
import { compareImages, diffImage } from '../../lesson/metric.js';
import { decodePng, encodePng } from '../../infra/png.js';
import { compiles, describeShaderError } from '../../lesson/capture.js';
import { pageScore } from './score.js';
import { drawHandin, handinJob } from './render.js';

/**
 * An HTML text holding only the two shader tags, each tag's text beginning at the line where
 * the student's begins (`tagLines`): lab.setShaders counts lab.shaderErrors' lines in it, so the
 * errors come at the student's lines and the student's file itself never enters the page.
 */
export function lineMap({ vertex, fragment }) {
  const lines = Array.from({ length: Math.max(vertex, fragment) }, () => '');
  lines[vertex - 1] += '<script type="x-shader/x-vertex" id="vertexShader">';
  lines[fragment - 1] += '<script type="x-shader/x-fragment" id="fragmentShader">';
  return lines.join('\n');
}

const addNew = (list, items) => {
  for (const item of items) if (!list.includes(item)) list.push(item);
};

/**
 * gradePage({ worker, page, prepared, scenes, references, out, id, kitUrl, composedFile, diagnose }) ->
 * { problem, compileErrors (text), shaderErrors, otherErrors, lintWarnings, scenes, score, trouble,
 * diagnosis }. `prepared` is the opened hand-in's page; `trouble` says a step failed twice (an
 * endless loop, a crash): that page wants a look by hand. `diagnose({ scenes, images, job })`, given
 * the scene results, the student's decoded renders and the render job that drew them, resolves to the page's `diagnosis`
 * (the grader's createDiagnosis); the images are not kept.
 */
export async function gradePage({ worker, page, prepared, scenes, references, out, id, kitUrl, composedFile, diagnose }) {
  const result = {
    problem: prepared.problem ?? '',
    compileErrors: [],
    shaderErrors: [],
    otherErrors: [],
    lintWarnings: [],
    scenes: [],
    score: 0,
    trouble: '',
    diagnosis: null,
  };
  result.scenes = scenes.map((scene) => ({
    name: scene.name,
    points: scene.points,
    note: scene.note,
    pass: false,
    result: '',
    trouble: false,
    offShare: null,
    meanDiff: null,
    images: { reference: references[scene.name].file },
  }));
  if (prepared.problem) {
    for (const entry of result.scenes) entry.result = `not graded: ${prepared.problem}`;
    return result;
  }
  const job = handinJob({
    page,
    kitUrl,
    shaders: prepared.shaders,
    html: lineMap(prepared.tagLines),
    composedFile,
    lineDelta: prepared.lineDelta,
  });
  const rendered = await drawHandin(worker, job, scenes);
  const { compile } = rendered;
  if (compile) {
    result.shaderErrors = compile.shaderErrors;
    result.compileErrors = compile.shaderErrors.map((e) => describeShaderError(e, prepared.text));
    // A page that says it did not compile yet lists no shader error: its messages say what.
    if (!compiles(compile) && !compile.shaderErrors.length) result.compileErrors.push(...compile.errors);
    result.lintWarnings = [...compile.warnings];
    addNew(result.otherErrors, [...compile.pageErrors, ...(compiles(compile) ? compile.errors : [])]);
  }
  result.trouble = rendered.trouble ?? (compile?.failure ? `not graded: ${compile.failure} — check this hand-in by hand` : '');
  const verb = result.trouble.startsWith('timed out') ? 'timed out' : 'failed';
  const images = {};
  for (const [i, entry] of result.scenes.entries()) {
    const got = rendered.scenes[i];
    if (compile && !compiles(compile)) entry.result = 'shader does not compile';
    else if (got?.trouble || (compile?.failure && i === 0)) Object.assign(entry, { result: got?.trouble ?? result.trouble, trouble: true });
    else if (!got) entry.result = `skipped: an earlier scene of this page ${verb} twice`;
    else if (!got.png) entry.result = got.failure ?? 'no image';
    else images[entry.name] = compare(entry, got, references[entry.name].image, path.join(out, 'images', id, lessonKey(page)));
    if (got?.pageErrors) addNew(result.otherErrors, got.pageErrors);
  }
  result.score = pageScore(result.scenes);
  if (diagnose && compile && compiles(compile) && !result.trouble)
    result.diagnosis = await diagnose({ scenes: result.scenes, images, job });
  return result;
}

// The scene's images on disk and its verdict; returns the student's image, decoded.
function compare(entry, got, reference, dir) {
  const image = decodePng(got.png);
  const comparison = compareImages(reference, image);
  entry.images.student = path.join(dir, `${entry.name}.png`);
  fs.mkdirSync(dir, { recursive: true });
  fs.writeFileSync(entry.images.student, got.png);
  if (comparison.diffs) {
    entry.images.diff = path.join(dir, `${entry.name}.diff.png`);
    fs.writeFileSync(entry.images.diff, encodePng(diffImage(reference, comparison.diffs)));
  }
  Object.assign(entry, { pass: comparison.pass, offShare: comparison.offShare, meanDiff: comparison.meanDiff });
  entry.result = comparison.pass ? 'pass' : comparison.reason;
  return image;
}
