// The inspector's errors as data: a code and its values beside the English message (which
// lab.inspect() returns, for tools), so the page says them in its own language, with a shader
// line given as the HTML file's line, as compile errors are (the layer's shader errors).

/** An Error whose `code` and `vars` say what went wrong; `message` is the English text. */
export const inspectorError = (code, vars, message, options) => Object.assign(new Error(message, options), { code, vars });

/** { code, vars } of an error made by inspectorError, else null. */
export const errorData = (error) => (error?.code ? { code: error.code, vars: error.vars ?? {} } : null);

/**
 * The text of an inspector error for the page: `data` ({ code, vars }) in the page's language
 * through `t`, its `line` (in the shader of its `stage`, the fragment's when none) through
 * `pageLine(stage, line)`; else `text` as it is.
 */
export function errorText({ data, text }, t, pageLine = (stage, line) => line) {
  if (!data) return text;
  const vars = { stage: 'fragment', ...data.vars };
  if (Number.isInteger(vars.line)) vars.line = pageLine(vars.stage, vars.line);
  return t(`inspectError_${data.code}${data.code === 'unreadable' && vars.line === undefined ? 'NoLine' : ''}`, vars);
}
