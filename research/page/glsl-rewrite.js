// A rewrite of GLSL ES 3.00 shaders that puts a rounding call around every intermediate value,
// for research/page/fp16-emulation.js (mediump emulated as fp16). A small recursive-descent parser
// over research/page/glsl-tokens.js's tokens, following the grammar and precedences of the GLSL ES 3.00
// specification (section 5.1 operators, chapter 6 statements, section 9 grammar) for what shaders
// like the lessons' use: declarations, functions, if/for/while/do, return, expressions with
// calls, constructors, swizzles, indexing, ?: and assignments. Comments are dropped and the text
// is re-emitted; preprocessor lines are kept as they are. Pure, no DOM.

import { tokenize, TYPES } from './glsl-tokens.js';

const FLOAT_TYPES = new Set(['float', 'vec2', 'vec3', 'vec4', 'mat2', 'mat3', 'mat4']);
const QUALIFIERS = new Set([
  'const',
  'highp',
  'mediump',
  'lowp',
  'in',
  'out',
  'inout',
  'uniform',
  'varying',
  'flat',
  'smooth',
  'invariant',
  'precise',
]);
const ASSIGN = new Set(['=', '+=', '-=', '*=', '/=', '%=', '<<=', '>>=', '&=', '^=', '|=']);
const BINARY = {
  '||': 1,
  '^^': 2,
  '&&': 3,
  '|': 4,
  '^': 5,
  '&': 6,
  '==': 7,
  '!=': 7,
  '<': 8,
  '>': 8,
  '<=': 8,
  '>=': 8,
  '<<': 9,
  '>>': 9,
  '+': 10,
  '-': 10,
  '*': 11,
  '/': 11,
  '%': 11,
};
const ROUNDED_OPS = new Set(['+', '-', '*', '/']);

const isFloatLiteral = (t) => t.type === 'number' && !/^0[xX]/.test(t.text) && /[.eEfF]/.test(t.text) && !/[uU]$/.test(t.text);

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
  const tokens = tokenize(source);
  let i = 0;
  let constant = false; // inside a constant expression: literals rounded, no calls added
  const readRounded = new Set(); // uniforms and varyings: rounded where they are read

  const peek = (k = 0) => tokens[i + k] ?? { type: 'eof', text: '' };
  const fail = (what) => {
    throw new Error(`${hooks.name}: line ${peek().line}: ${what} (near '${peek().text}')`);
  };
  const next = () => tokens[i++] ?? fail('unexpected end of the shader');
  const expect = (text) => (peek().text === text ? next() : fail(`expected '${text}'`));
  const round = (code) => (constant ? code : hooks.round(code));
  const isTypeAt = (k) => TYPES.has(peek(k).text) || (peek(k).type === 'id' && peek(k + 1).type === 'id');

  // ---- expressions: each returns { code, raw }; raw is the unrounded text, for l-values ----
  function primary() {
    const t = peek();
    if (t.type !== 'number' && t.text !== '(' && t.type !== 'id' && !TYPES.has(t.text)) fail('expected an expression');
    next();
    if (t.type === 'number') return { code: isFloatLiteral(t) ? hooks.literal(t.text) : t.text, raw: t.text };
    if (t.text === '(') {
      const e = expression();
      expect(')');
      return { code: `(${e.code})`, raw: `(${e.raw})` };
    }
    let name = t.text;
    if (TYPES.has(name) && peek().text === '[') {
      // An array constructor, float[2](...): its size is an integer constant.
      next();
      name += `[${expression().code}]`;
      expect(']');
    }
    if (peek().text === '(') {
      next();
      const args = [];
      while (peek().text !== ')') {
        if (peek().text === 'void') next();
        else args.push(assignment().code);
        if (peek().text === ',') next();
      }
      next();
      const call = `${name}(${args.join(', ')})`;
      return { code: hooks.calls.has(name) ? round(call) : call, raw: call };
    }
    return { code: readRounded.has(name) ? round(name) : name, raw: name };
  }

  function postfix() {
    let e = primary();
    for (;;) {
      if (peek().text === '[') {
        next();
        const index = expression();
        expect(']');
        const raw = `${e.raw}[${index.code}]`;
        e = { code: round(raw), raw };
      } else if (peek().text === '.') {
        next();
        const field = next().text;
        e = { code: `${e.code}.${field}`, raw: `${e.raw}.${field}` };
      } else if (peek().text === '++' || peek().text === '--') {
        const op = next().text;
        e = { code: `${e.raw}${op}`, raw: `${e.raw}${op}` };
      } else return e;
    }
  }

  function unary() {
    if (['-', '+', '!', '~'].includes(peek().text)) {
      const op = next().text;
      const e = unary();
      return { code: `${op}${e.code}`, raw: `${op}${e.raw}` };
    }
    if (peek().text === '++' || peek().text === '--') {
      const op = next().text;
      const e = unary();
      return { code: `${op}${e.raw}`, raw: `${op}${e.raw}` };
    }
    return postfix();
  }

  function binary(minPrecedence) {
    let left = unary();
    while (BINARY[peek().text] >= minPrecedence) {
      const op = next().text;
      const right = binary(BINARY[op] + 1);
      const text = `${left.code} ${op} ${right.code}`;
      left = { code: ROUNDED_OPS.has(op) ? round(text) : text, raw: `${left.raw} ${op} ${right.raw}` };
    }
    return left;
  }

  function conditional() {
    const test = binary(1);
    if (peek().text !== '?') return test;
    next();
    const a = expression();
    expect(':');
    const b = assignment();
    const text = `${test.code} ? ${a.code} : ${b.code}`;
    return { code: text, raw: text };
  }

  function assignment() {
    const left = conditional();
    if (!ASSIGN.has(peek().text)) return left;
    const op = next().text;
    const right = assignment();
    const value = op === '=' ? right.code : round(`${left.raw} ${op.slice(0, -1)} (${right.code})`);
    const text = `${left.raw} = ${value}`;
    return { code: text, raw: text };
  }

  function expression() {
    const parts = [assignment()];
    while (peek().text === ',') {
      next();
      parts.push(assignment());
    }
    return { code: parts.map((p) => p.code).join(', '), raw: parts.map((p) => p.raw).join(', ') };
  }

  // ---- declarations and statements ----
  function declaration({ global }) {
    const qualifiers = [];
    while (QUALIFIERS.has(peek().text)) qualifiers.push(next().text);
    const type = next().text;
    const isConst = qualifiers.includes('const');
    // A local float constant is rounded like any value; int/bool constants may size arrays.
    const keepConst = global || !FLOAT_TYPES.has(type);
    const kept = qualifiers.filter((q) => q !== 'const' || keepConst);
    const declarators = [];
    while (peek().text !== ';') {
      let text = next().text;
      if (peek().text === '[') {
        next();
        text += `[${peek().text === ']' ? '' : expression().code}]`;
        expect(']');
      }
      if (
        global &&
        (qualifiers.includes('uniform') || qualifiers.includes('varying') || qualifiers.includes('in')) &&
        FLOAT_TYPES.has(type) &&
        !text.includes('[')
      )
        readRounded.add(text);
      if (peek().text === '=') {
        next();
        constant = global || (isConst && keepConst);
        text += ` = ${assignment().code}`;
        constant = false;
      }
      declarators.push(text);
      if (peek().text === ',') next();
    }
    next();
    return `${[...kept, type].join(' ')} ${declarators.join(', ')};`;
  }

  function statement() {
    const t = peek();
    if (t.type === 'pp') return `\n${next().text}\n`;
    if (t.text === '{') return block();
    if (t.text === ';') return next().text;
    if (t.text === 'if') {
      next();
      expect('(');
      const test = expression().code;
      expect(')');
      let text = `if (${test}) ${statement()}`;
      if (peek().text === 'else') {
        next();
        text += ` else ${statement()}`;
      }
      return text;
    }
    if (t.text === 'for') {
      next();
      expect('(');
      const init =
        peek().text === ';' ? next().text : isDeclaration() ? declaration({ global: false }) : `${expression().code}${expect(';').text}`;
      const test = peek().text === ';' ? '' : expression().code;
      expect(';');
      const step = peek().text === ')' ? '' : expression().code;
      expect(')');
      return `for (${init} ${test}; ${step}) ${statement()}`;
    }
    if (t.text === 'while') {
      next();
      expect('(');
      const test = expression().code;
      expect(')');
      return `while (${test}) ${statement()}`;
    }
    if (t.text === 'do') {
      next();
      const body = statement();
      expect('while');
      expect('(');
      const test = expression().code;
      expect(')');
      expect(';');
      return `do ${body} while (${test});`;
    }
    if (t.text === 'return') {
      next();
      const value = peek().text === ';' ? '' : ` ${expression().code}`;
      expect(';');
      return `return${value};`;
    }
    if (['break', 'continue', 'discard'].includes(t.text)) {
      next();
      expect(';');
      return `${t.text};`;
    }
    if (isDeclaration()) return declaration({ global: false });
    const e = expression().code;
    expect(';');
    return `${e};`;
  }

  // A declaration starts with qualifiers, or a type followed by a name (not by '(': a constructor).
  function isDeclaration() {
    let k = 0;
    while (QUALIFIERS.has(peek(k).text)) k++;
    if (k > 0) return true;
    return isTypeAt(k) && peek(k + 1).type === 'id';
  }

  function block() {
    expect('{');
    const body = [];
    while (peek().text !== '}') body.push(statement());
    next();
    return `{\n${body.join('\n')}\n}`;
  }

  // ---- the translation unit: preprocessor lines, declarations, function definitions ----
  const out = [];
  while (i < tokens.length) {
    const t = peek();
    if (t.type === 'pp') {
      out.push(next().text);
      continue;
    }
    if (t.text === 'precision' || t.text === 'struct') {
      // Verbatim up to the ';' that ends it (a struct's body is between braces).
      const start = i;
      let depth = 0;
      while (!(peek().text === ';' && depth === 0)) {
        if (peek().type === 'eof') fail('unterminated declaration');
        if (peek().text === '{') depth++;
        if (peek().text === '}') depth--;
        next();
      }
      next();
      out.push(
        `${tokens
          .slice(start, i)
          .map((x) => x.text)
          .join(' ')}`,
      );
      continue;
    }
    // A function definition: [qualifiers] type name ( params ) { body }
    let k = 0;
    while (QUALIFIERS.has(peek(k).text)) k++;
    if (peek(k + 1).type === 'id' && peek(k + 2).text === '(') {
      const start = i;
      while (peek().text !== ')') next();
      next();
      const header = tokens
        .slice(start, i)
        .map((x) => x.text)
        .join(' ')
        .replace(/ \( /, '(')
        .replace(/ \)$/, ')');
      if (peek().text === ';') {
        next();
        out.push(`${header};`);
      } else out.push(`${header} ${block()}`);
      continue;
    }
    out.push(declaration({ global: true }));
  }
  return `${out.join('\n')}\n`;
}
