// Reads the golden digest files that `cargo test` and the wasm tests check.
import { readFileSync } from 'node:fs';

export function golden(file) {
  const text = readFileSync(new URL(`../golden/${file}`, import.meta.url), 'utf8');
  return text
    .split('\n')
    .map((l) => l.trim())
    .filter((l) => l && !l.startsWith('#'))
    .map((l) => {
      const at = l.search(/\s\S+$/);
      return { name: l.slice(0, at).trim(), digest: l.slice(at).trim() };
    });
}

/** The value of `key=` in a golden name such as `explore/policy=utility/seed=1`. */
export function field(name, key) {
  const part = name.split('/').find((p) => p.startsWith(`${key}=`));
  if (!part) throw new Error(`${name} has no ${key}=`);
  return part.slice(key.length + 1);
}
