// Which files of node_modules the kit must ship: the modules the pages actually reach, found by
// following import statements from the entry modules through the pages' import map. Computed,
// not listed, so a new addon imported by js/ (or a three.js upgrade that splits a file) is
// shipped without anyone updating a list.
import fs from 'node:fs';
import path from 'node:path';

// Static imports and re-exports (`import x from '...'`, `import '...'`, `export * from '...'`)
// and dynamic imports of a literal string. Comments are dropped first so an example in a comment
// is not followed; string contents that look like imports are rare enough in these libraries
// that a missing file is reported rather than guessed.
const IMPORT = /(?:^|[;\s}])(?:import|export)\s*(?:[\w*{}\s,$]+?\s*from\s*)?['"]([^'"\n]+)['"]/g;
const DYNAMIC = /\bimport\s*\(\s*['"]([^'"\n]+)['"]\s*\)/g;
const BLOCK_COMMENT = /\/\*[\s\S]*?\*\//g;
const LINE_COMMENT = /(^|[^:'"\\])\/\/.*$/gm;

/** Module specifiers imported by a module's source text. */
export function importSpecifiers(source) {
  const code = source.replace(BLOCK_COMMENT, '').replace(LINE_COMMENT, '$1');
  const found = new Set();
  for (const m of code.matchAll(IMPORT)) found.add(m[1]);
  for (const m of code.matchAll(DYNAMIC)) found.add(m[1]);
  return [...found];
}

/** The import map of an HTML page ({ imports }), or { imports: {} } when it has none. */
export function importMapOf(html) {
  const m = /<script\b[^>]*type\s*=\s*["']importmap["'][^>]*>([\s\S]*?)<\/script>/i.exec(html);
  return m ? JSON.parse(m[1]) : { imports: {} };
}

/** The inline module scripts of an HTML page (their text). */
export function inlineModules(html) {
  return [...html.matchAll(/<script\b([^>]*)>([\s\S]*?)<\/script>/gi)]
    .filter((m) => /type\s*=\s*["']module["']/i.test(m[1]) && !/\bsrc\s*=/i.test(m[1]))
    .map((m) => m[2]);
}

/**
 * A resolver that maps specifiers as a browser does with `importMap`, whose relative targets
 * resolve against `mapBase`: resolve(specifier, fromFile) -> absolute path, or throws naming
 * the module and the specifier.
 */
export function browserResolver(importMap, mapBase) {
  const imports = importMap.imports ?? {};
  return (specifier, fromFile) => {
    if (/^\.{0,2}\//.test(specifier)) return path.resolve(path.dirname(fromFile), specifier);
    if (imports[specifier]) return path.resolve(mapBase, imports[specifier]);
    const prefix = Object.keys(imports)
      .filter((k) => k.endsWith('/') && specifier.startsWith(k))
      .sort((a, b) => b.length - a.length)[0];
    if (prefix) return path.resolve(mapBase, imports[prefix] + specifier.slice(prefix.length));
    throw new Error(
      `closure: ${fromFile} imports '${specifier}', which the page's import map does not map; ` +
        'add it to the import map or import it by a relative path',
    );
  };
}

// The file a package's main entry ("exports" '.') names for Node's `import`.
function nodeEntry(pkg) {
  let target = pkg.exports?.['.'] ?? pkg.exports;
  for (const condition of ['node', 'import', 'default']) {
    if (target && typeof target === 'object' && condition in target) target = target[condition];
  }
  if (target && typeof target === 'object') target = target.default;
  return typeof target === 'string' ? target : (pkg.module ?? pkg.main ?? 'index.js');
}

/**
 * A resolver that follows Node for modules run by Node (the hand-in CLI): relative paths, node:
 * built-ins (skipped: null) and packages in `root`/node_modules by their main entry.
 */
export function nodeResolver(root) {
  return (specifier, fromFile) => {
    if (/^\.{0,2}\//.test(specifier)) return path.resolve(path.dirname(fromFile), specifier);
    if (specifier.startsWith('node:') || !/^[@\w]/.test(specifier) || BUILTINS.has(specifier)) return null;
    const dir = path.join(root, 'node_modules', specifier);
    const pkgFile = path.join(dir, 'package.json');
    if (!fs.existsSync(pkgFile))
      throw new Error(`closure: ${fromFile} imports '${specifier}', not installed in ${root}/node_modules; run npm install`);
    return path.resolve(dir, nodeEntry(JSON.parse(fs.readFileSync(pkgFile, 'utf8'))));
  };
}
const BUILTINS = new Set(['fs', 'path', 'url', 'os', 'util', 'module', 'worker_threads', 'crypto', 'process', 'zlib']);

/**
 * Every file reached from `entries` ([{ file, source? }], absolute paths; `source` for inline
 * modules, whose `file` is then the page) through their imports, resolved by
 * `resolve(specifier, fromFile)`. Returns absolute paths, sorted, without inline entries.
 */
export function importClosure(entries, resolve) {
  const seen = new Set();
  const queue = entries.map((e) => ({ file: e.file, source: e.source, inline: e.source !== undefined }));
  while (queue.length) {
    const { file, source, inline } = queue.shift();
    if (!inline) {
      if (seen.has(file)) continue;
      seen.add(file);
    }
    let text = source;
    if (text === undefined) {
      try {
        text = fs.readFileSync(file, 'utf8');
      } catch {
        throw new Error(`closure: ${file} is imported but does not exist; run npm install (or fix the import)`);
      }
    }
    for (const spec of importSpecifiers(text)) {
      const target = resolve(spec, file);
      if (target && !seen.has(target)) queue.push({ file: target });
    }
  }
  return [...seen].sort();
}
