// Ships the widgets without their whole-line comments: the sources in widgets/ keep the
// documentation, the reader's browser downloads only the code. Usage (from build.sh):
//   node scripts/strip-comments.mjs dist/widgets
//
// Only lines that are nothing but a comment go: `// …` lines and `/** … */` (or `/* … */`)
// blocks that start a line. A comment after code stays, and so does anything inside a
// template literal or string that spans lines (refused below, as none is expected).
import { readFileSync, readdirSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';

export function stripComments(source, name = 'source') {
  const out = [];
  let inBlock = false;
  let inTemplate = false;
  for (const line of source.split('\n')) {
    if (inBlock) {
      if (line.includes('*/')) {
        if (line.trim().endsWith('*/')) inBlock = false;
        else throw new Error(`${name}: code after a comment block on "${line.trim()}"`);
      }
      continue;
    }
    const t = line.trim();
    if (!inTemplate && t.startsWith('//')) continue;
    if (!inTemplate && t.startsWith('/*')) {
      if (!t.includes('*/')) inBlock = true;
      else if (!t.endsWith('*/')) throw new Error(`${name}: code after a comment on "${t}"`);
      continue;
    }
    // A line with an odd number of backticks opens or closes a multi-line template.
    if ((line.split('`').length - 1) % 2 === 1) inTemplate = !inTemplate;
    out.push(line);
  }
  return out.join('\n');
}

if (process.argv[2]) {
  const dir = process.argv[2];
  for (const f of readdirSync(dir, { recursive: true }).filter((f) => f.endsWith('.js'))) {
    const path = join(dir, f);
    writeFileSync(path, stripComments(readFileSync(path, 'utf8'), path));
  }
}
