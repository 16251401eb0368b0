// Whose a compile error is: a program whose fragment shader holds the capture's mark is the
// inspector's copy, and its errors are the inspector's to show; every other program is the
// lesson's, and goes to the handler the page had (so lab.shaderErrors holds only the student's
// own errors, never the copy's).

import { MARK } from './glsl.js';

/** Routes `renderer`'s shader errors: the copy's to onCopyFailed(log), any other to the handler it had. */
export function routeCopyErrors(renderer, onCopyFailed) {
  const lessonHandler = renderer.debug.onShaderError;
  renderer.debug.onShaderError = (gl, program, vertexShader, fragmentShader) => {
    if (!gl.getShaderSource(fragmentShader)?.includes(MARK)) return lessonHandler?.(gl, program, vertexShader, fragmentShader);
    const logs = [vertexShader, fragmentShader]
      .filter((s) => !gl.getShaderParameter(s, gl.COMPILE_STATUS))
      .map((s) => gl.getShaderInfoLog(s));
    onCopyFailed((logs.join('\n') || gl.getProgramInfoLog(program)).trim());
    return undefined;
  };
}
