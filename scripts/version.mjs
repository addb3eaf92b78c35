// The package's version: the wasm core crate's, read from its manifest, so that the package,
// the wasm inside it and the API record cannot disagree.
import { readFileSync } from 'node:fs';

/** The version in crates/ch24_wasm/Cargo.toml under the repository at `root` (a path ending in /). */
export function crateVersion(root) {
  const version = readFileSync(`${root}crates/ch24_wasm/Cargo.toml`, 'utf8').match(/^version\s*=\s*"([^"]+)"/m)?.[1];
  if (!version) throw new Error('no version in crates/ch24_wasm/Cargo.toml');
  return version;
}
