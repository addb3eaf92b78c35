// The README and docs/*.md stay readable guides: the README at most 350 lines, no table cell
// over 300 characters, and every relative link (and #anchor, as GitHub slugs headings) lands.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync, readFileSync, readdirSync, statSync } from 'node:fs';
import { dirname, join, relative } from 'node:path';
import { fileURLToPath } from 'node:url';

const ROOT = fileURLToPath(new URL('../..', import.meta.url));
const DOCS = [
  'README.md',
  ...readdirSync(join(ROOT, 'docs')).filter((f) => f.endsWith('.md')).sort().map((f) => `docs/${f}`),
];
const read = (path) => readFileSync(join(ROOT, path), 'utf8');

/** The lines of a Markdown text outside fenced code blocks, with their 1-based numbers. */
function prose(text) {
  const out = [];
  let fenced = false;
  text.split('\n').forEach((line, i) => {
    if (/^\s*(```|~~~)/.test(line)) fenced = !fenced;
    else if (!fenced) out.push({ line, n: i + 1 });
  });
  return out;
}

/** A table row's cells: split on the pipes that are not escaped. */
function cells(row) {
  return row.trim().replace(/^\|/, '').replace(/(?<!\\)\|$/, '').split(/(?<!\\)\|/).map((c) => c.trim());
}

/** GitHub's anchor for a heading: links to their text, lower case, punctuation dropped, spaces to hyphens. */
function slug(heading) {
  return heading
    .replace(/^#+\s*/, '')
    .replace(/\[([^\]]*)\]\([^)]*\)/g, '$1')
    .trim()
    .toLowerCase()
    .replace(/[^\p{L}\p{M}\p{N}\p{Pc} -]/gu, '')
    .replace(/ /g, '-');
}

/** Every anchor a document defines, duplicates numbered as GitHub numbers them. */
function anchors(text) {
  const seen = new Map();
  const out = new Set();
  for (const { line } of prose(text)) {
    if (!/^#{1,6}\s/.test(line)) continue;
    const base = slug(line);
    const k = seen.get(base) ?? 0;
    seen.set(base, k + 1);
    out.add(k === 0 ? base : `${base}-${k}`);
  }
  return out;
}

/** The targets of a document's Markdown links, code spans left out. */
function links(text) {
  const out = [];
  for (const { line, n } of prose(text)) {
    const bare = line.replace(/`[^`]*`/g, '');
    for (const m of bare.matchAll(/\]\(([^)\s]+)\)/g)) out.push({ target: m[1], n });
  }
  return out;
}

test('the slugs are GitHub\'s', () => {
  assert.equal(slug('### `<frontier-chaser>`'), 'frontier-chaser');
  assert.equal(slug('## Large graphs: the sparse factor'), 'large-graphs-the-sparse-factor');
  assert.equal(slug('## Where exploration fails, and the remedies'), 'where-exploration-fails-and-the-remedies');
  assert.deepEqual([...anchors('# A\n## B\n## B\n```\n# not a heading\n```\n')], ['a', 'b', 'b-1']);
  assert.deepEqual(cells('| `a \\| b` | c |'), ['`a \\| b`', 'c']);
});

test('the README is a guide of at most 350 lines', () => {
  const lines = read('README.md').split('\n');
  const count = lines.at(-1) === '' ? lines.length - 1 : lines.length;
  assert.ok(count <= 350, `README.md has ${count} lines`);
});

test('no table cell in the README or docs/ is over 300 characters', () => {
  const long = [];
  for (const doc of DOCS) {
    for (const { line, n } of prose(read(doc))) {
      if (!line.trimStart().startsWith('|')) continue;
      for (const cell of cells(line)) {
        const length = [...cell].length;
        if (length > 300) long.push(`${doc}:${n}: ${length} characters: ${cell.slice(0, 60)}…`);
      }
    }
  }
  assert.deepEqual(long, []);
});

test('every relative link in the README and docs/ lands on a file and heading that exist', () => {
  const broken = [];
  for (const doc of DOCS) {
    for (const { target, n } of links(read(doc))) {
      if (/^[a-z][a-z0-9+.-]*:/i.test(target)) continue; // https:, mailto: …
      const [path, anchor] = target.split('#');
      const file = path === '' ? join(ROOT, doc) : join(ROOT, dirname(doc), decodeURIComponent(path));
      const where = `${doc}:${n}: ${target}`;
      if (!existsSync(file)) {
        broken.push(`${where}: no such file`);
        continue;
      }
      if (anchor === undefined) continue;
      if (!statSync(file).isFile() || !file.endsWith('.md')) {
        broken.push(`${where}: an anchor into ${relative(ROOT, file)}, which is not a Markdown file`);
      } else if (!anchors(readFileSync(file, 'utf8')).has(anchor)) {
        broken.push(`${where}: ${relative(ROOT, file)} has no heading #${anchor}`);
      }
    }
  }
  assert.deepEqual(broken, []);
});
