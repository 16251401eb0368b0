// A rewrite of GLSL ES 3.00 shaders that puts a rounding call around every intermediate value,
// for the fp16 emulation (mediump emulated as fp16). The shader is read by
// @shaderfrog/glsl-parser (parseGlsl, as the inspector reads it), whose tree already holds
// the specification's precedences (GLSL ES 3.00, section 5.1) and statements (chapter 6); this
// walks that tree and re-emits the text, one statement a line, comments dropped, preprocessor
// lines kept as they are. Pure, no DOM.

import * as parser from '@shaderfrog/glsl-parser';
import { parseGlsl } from '../../js/glsl-parse.js';
import { typeText, qualifierText, directive, header } from './glsl-spelling.js';

const FLOAT_TYPES = new Set(['float', 'vec2', 'vec3', 'vec4', 'mat2', 'mat3', 'mat4']);
const ROUNDED_OPS = new Set(['+', '-', '*', '/']);
const READ_ROUNDED = new Set(['uniform', 'varying', 'in']);

const isFloatLiteral = (text) => !/^0[xX]/.test(text) && /[.eEfF]/.test(text) && !/[uU]$/.test(text);
/**
 * The shader with hooks.round(code) around every value the rewrite rounds: the result of each
 * + - * /, of each call to a name in hooks.calls, each read of a float uniform or varying (or
 * 'in') and each element read from an array; float literals go through hooks.literal(text).
 * Inside constant expressions (global initialisers, int/bool constants) nothing is wrapped, so
 * they stay constant. Local float constants lose 'const' (their value is rounded at run time).
 * Throws an Error naming hooks.name and the line it could not read.
 * @param {string} source
 * @param {{ name: string, round: (code: string) => string, literal: (text: string) => string, calls: Set<string> }} hooks
 */
export function rewriteRounding(source, hooks) {
  const ast = parseGlsl(parser, source, { name: hooks.name, hint: 'fix the shader before emulating its precision' });
  let constant = false; // inside a constant expression: literals rounded, no calls added
  const readRounded = new Set(); // uniforms and varyings: rounded where they are read

  const fail = (node, what) => {
    throw new Error(`${hooks.name}: line ${node?.location?.start?.line ?? '?'}: ${what}; rewrite it with the constructs the lessons use`);
  };
  const round = (code) => (constant ? code : hooks.round(code));
  const same = (code) => ({ code, raw: code });

  // ---- expressions: each returns { code, raw }; raw is the unrounded text, for l-values ----
  function expression(node) {
    switch (node.type) {
      case 'float_constant':
        return { code: isFloatLiteral(node.token) ? hooks.literal(node.token) : node.token, raw: node.token };
      case 'int_constant':
      case 'uint_constant':
      case 'bool_constant':
        return same(node.token);
      case 'identifier':
        return { code: readRounded.has(node.identifier) ? round(node.identifier) : node.identifier, raw: node.identifier };
      case 'group': {
        const e = expression(node.expression);
        return { code: `(${e.code})`, raw: `(${e.raw})` };
      }
      case 'function_call':
        return call(node);
      case 'postfix':
        return postfix(node);
      case 'unary': {
        const op = node.operator.literal;
        const e = expression(node.expression);
        // ++x and --x write their operand: it is an l-value, never rounded.
        return op === '++' || op === '--' ? same(`${op}${e.raw}`) : { code: `${op}${e.code}`, raw: `${op}${e.raw}` };
      }
      case 'binary': {
        const op = node.operator.literal;
        const [left, right] = [expression(node.left), expression(node.right)];
        if (op === ',') return { code: `${left.code}, ${right.code}`, raw: `${left.raw}, ${right.raw}` };
        const text = `${left.code} ${op} ${right.code}`;
        return { code: ROUNDED_OPS.has(op) ? round(text) : text, raw: `${left.raw} ${op} ${right.raw}` };
      }
      case 'ternary':
        return same(`${expression(node.expression).code} ? ${expression(node.left).code} : ${expression(node.right).code}`);
      case 'assignment': {
        const op = node.operator.literal;
        const [left, right] = [expression(node.left), expression(node.right)];
        return same(`${left.raw} = ${op === '=' ? right.code : round(`${left.raw} ${op.slice(0, -1)} (${right.code})`)}`);
      }
      default:
        return fail(node, `a ${node.type.replace(/_/g, ' ')} is not rewritten`);
    }
  }

  function call(node) {
    const callee = node.identifier;
    // A constructor names a type (vec3, float[2]); a function call names a function.
    if (callee.type !== 'type_specifier' && callee.type !== 'identifier') fail(node, 'a method call (such as .length()) is not rewritten');
    const name = callee.type === 'type_specifier' ? typeText(callee, (e) => expression(e).code) : callee.identifier;
    const args = (node.args ?? [])
      .filter((a) => a.type !== 'literal' && !(a.type === 'keyword' && a.token === 'void'))
      .map((a) => expression(a).code);
    const text = `${name}(${args.join(', ')})`;
    return { code: hooks.calls.has(name) ? round(text) : text, raw: text };
  }

  // The tree nests a chain like a[i].x++ as postfix(a, postfix([i], postfix(.x, ++))).
  const chain = (p) => (p.type === 'postfix' ? [...chain(p.expression), ...chain(p.postfix)] : [p]);

  function postfix(node) {
    let e = expression(node.expression);
    for (const step of chain(node.postfix)) {
      if (step.type === 'quantifier') {
        const raw = `${e.raw}[${expression(step.expression).code}]`;
        e = { code: round(raw), raw };
      } else if (step.type === 'field_selection') {
        if (step.selection.type !== 'identifier') fail(node, 'a method call is not rewritten');
        e = { code: `${e.code}.${step.selection.identifier}`, raw: `${e.raw}.${step.selection.identifier}` };
      } else if (step.literal === '++' || step.literal === '--') e = same(`${e.raw}${step.literal}`);
      else fail(node, 'this postfix expression is not rewritten');
    }
    return e;
  }

  // ---- declarations and statements ----
  function declaration(list, { global }) {
    if (list.type !== 'declarator_list') fail(list, `a ${list.type.replace(/_/g, ' ')} is not rewritten`);
    const qualifiers = (list.specified_type.qualifiers ?? []).map(qualifierText);
    const type = typeText(list.specified_type.specifier, (e) => expression(e).code);
    // `x;` alone reads as a declaration of type x with no names: it is an expression statement.
    if (list.declarations.length === 0 && qualifiers.length === 0 && list.specified_type.specifier.specifier.type === 'type_name')
      return `${expression({ type: 'identifier', identifier: type }).code};`;
    const isConst = qualifiers.includes('const');
    // A local float constant is rounded like any value; int/bool constants may size arrays.
    const keepConst = global || !FLOAT_TYPES.has(type);
    const kept = qualifiers.filter((q) => q !== 'const' || keepConst);
    const declarators = list.declarations.map((d) => {
      let text = d.identifier.identifier;
      for (const q of d.quantifier ?? []) text += `[${q.expression ? expression(q.expression).code : ''}]`;
      if (global && qualifiers.some((q) => READ_ROUNDED.has(q)) && FLOAT_TYPES.has(type) && !text.includes('[')) readRounded.add(text);
      if (d.initializer) {
        constant = global || (isConst && keepConst);
        text += ` = ${expression(d.initializer).code}`;
        constant = false;
      }
      return text;
    });
    return `${[...kept, type].join(' ')} ${declarators.join(', ')};`;
  }

  function statement(node) {
    switch (node.type) {
      case 'preprocessor':
        return `\n${directive(node)}\n`;
      case 'compound_statement':
        return `{\n${node.statements.map(statement).join('\n')}\n}`;
      case 'expression_statement':
        return node.expression ? `${expression(node.expression).code};` : ';';
      case 'declaration_statement':
        return declaration(node.declaration, { global: false });
      case 'if_statement': {
        const text = `if (${expression(node.condition).code}) ${statement(node.body)}`;
        const otherwise = [node.else ?? []].flat().find((n) => n.type !== 'keyword');
        return otherwise ? `${text} else ${statement(otherwise)}` : text;
      }
      case 'for_statement': {
        const init = !node.init
          ? ';'
          : node.init.type === 'declarator_list'
            ? declaration(node.init, { global: false })
            : `${expression(node.init).code};`;
        if (node.condition?.type === 'condition_expression') fail(node, 'a declaration as a loop condition is not rewritten');
        const test = node.condition ? expression(node.condition).code : '';
        const step = node.operation ? expression(node.operation).code : '';
        return `for (${init} ${test}; ${step}) ${statement(node.body)}`;
      }
      case 'while_statement':
        if (node.condition.type === 'condition_expression') fail(node, 'a declaration as a loop condition is not rewritten');
        return `while (${expression(node.condition).code}) ${statement(node.body)}`;
      case 'do_statement':
        return `do ${statement(node.body)} while (${expression(node.expression).code});`;
      case 'return_statement':
        return `return${node.expression ? ` ${expression(node.expression).code}` : ''};`;
      case 'break_statement':
      case 'continue_statement':
      case 'discard_statement':
        return `${node.type.replace('_statement', '')};`;
      default:
        return fail(node, `a ${node.type.replace(/_/g, ' ')} is not rewritten`);
    }
  }

  // ---- the translation unit: preprocessor lines, declarations, function definitions ----
  const out = ast.program.map((node) => {
    if (node.type === 'preprocessor') return directive(node);
    if (node.type === 'function') return `${header(node.prototype)} ${statement(node.body)}`;
    if (node.type !== 'declaration_statement') return fail(node, `a ${node.type.replace(/_/g, ' ')} is not rewritten`);
    const d = node.declaration;
    if (d.type === 'function_prototype') return `${header(d)};`;
    // precision, struct and interface block declarations hold no value to round: kept as written.
    if (d.type !== 'declarator_list' || d.specified_type.specifier.specifier.type === 'struct') return parser.generate(node).trim();
    return declaration(d, { global: true });
  });
  return `${out.join('\n')}\n`;
}
