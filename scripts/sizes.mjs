// The house's sizes (ours; `make sizes`): the longest source files and functions of src/
// (Rust) and www/ (the page's JavaScript), against the limits a newcomer can read: files of
// about 600 lines, functions of about 80 (tests and tables aside). A report, not a test.
//
//   node scripts/sizes.mjs [--top N]
//
// Rust functions are measured from their `fn` line to the brace that closes them (code after
// a `#[cfg(test)]` line is left out); JavaScript functions, methods and arrow functions with
// the TypeScript parser (a nested function also counts inside the one around it).
import { readFileSync, readdirSync } from 'node:fs';
import { join, relative } from 'node:path';
import { fileURLToPath } from 'node:url';
import ts from 'typescript';

const root = fileURLToPath(new URL('..', import.meta.url));
const top = Number(process.argv[process.argv.indexOf('--top') + 1]) || 8;

const walk = (dir, ext, skip = []) => readdirSync(dir, { withFileTypes: true }).flatMap((e) => {
  const p = join(dir, e.name);
  if (skip.some((s) => p.endsWith(s))) return [];
  if (e.isDirectory()) return walk(p, ext, skip);
  return e.name.endsWith(ext) ? [p] : [];
});

// [lines, where, name] of every Rust function outside test modules.
function rustFunctions(file) {
  const lines = readFileSync(file, 'utf8').split('\n');
  const end = lines.findIndex((l) => /^\s*#\[cfg\(test\)\]/.test(l));
  const body = end < 0 ? lines : lines.slice(0, end);
  const out = [];
  body.forEach((l, i) => {
    const m = /^\s*(?:pub(?:\([a-z]+\))?\s+)?(?:const\s+)?(?:async\s+)?(?:unsafe\s+)?fn\s+(\w+)/.exec(l);
    if (!m) return;
    let depth = 0;
    let opened = false;
    for (let j = i; j < body.length; j++) {
      if (!opened && body[j].trimEnd().endsWith(';')) return; // a declaration without a body
      for (const ch of body[j]) {
        if (ch === '{') { depth += 1; opened = true; } else if (ch === '}') depth -= 1;
      }
      if (opened && depth === 0) { out.push([j - i + 1, `${relative(root, file)}:${i + 1}`, m[1]]); return; }
    }
  });
  return out;
}

// [lines, where, name] of every JavaScript function, method and arrow function.
function jsFunctions(file) {
  const sf = ts.createSourceFile(file, readFileSync(file, 'utf8'), ts.ScriptTarget.Latest, true);
  const out = [];
  const visit = (n) => {
    if (ts.isFunctionDeclaration(n) || ts.isFunctionExpression(n) || ts.isArrowFunction(n) || ts.isMethodDeclaration(n)) {
      const a = sf.getLineAndCharacterOfPosition(n.getStart()).line;
      const b = sf.getLineAndCharacterOfPosition(n.getEnd()).line;
      const named = n.name ?? (n.parent && 'name' in n.parent ? n.parent.name : null);
      out.push([b - a + 1, `${relative(root, file)}:${a + 1}`, named ? named.getText() : '(anonymous)']);
    }
    ts.forEachChild(n, visit);
  };
  visit(sf);
  return out;
}

const lineCount = (f) => readFileSync(f, 'utf8').split('\n').length - 1;
const rust = walk(join(root, 'src'), '.rs');
const js = walk(join(root, 'www'), '.js', ['www/pkg']);
const show = (title, rows) => {
  console.log(title);
  for (const [n, where, name] of rows.sort((x, y) => y[0] - x[0]).slice(0, top)) console.log(`  ${String(n).padStart(5)}  ${where}${name ? `  ${name}` : ''}`);
};
show('Longest files (lines):', [...rust, ...js].map((f) => [lineCount(f), relative(root, f), '']));
show('Longest Rust functions (lines):', rust.flatMap(rustFunctions));
show('Longest JavaScript functions (lines):', js.flatMap(jsFunctions));
