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

// A robustness golden name's part → the chaser's attribute ("on"/"off" → a boolean attribute).
const ROBUSTNESS_ATTRIBUTE = {
  window: 'windows', inflation: 'inflation', blacklist: 'blacklist', d_min: 'd-min', hysteresis: 'hysteresis', split: 'split-cells',
  localization: 'localization', w_g: 'w-g',
};
export const ROBUSTNESS_ATTRIBUTES = Object.values(ROBUSTNESS_ATTRIBUTE);

/** The <frontier-chaser> attributes of a golden name such as `robustness/…/window=on/blacklist=on`. */
export function robustnessAttributes(name) {
  return Object.fromEntries(name.split('/').map((p) => p.split('='))
    .filter(([k]) => k in ROBUSTNESS_ATTRIBUTE)
    .map(([k, v]) => [ROBUSTNESS_ATTRIBUTE[k], v === 'on' ? 'true' : v === 'off' ? 'false' : v]));
}
