// Assembles the npm package from dist/ (which scripts/build.sh has just built) into
// target/npm/package/:
//   widgets/   the custom elements as the page ships them, with their declarations
//   pkg/       the wasm core and its glue, which loads it by `new URL(…, import.meta.url)`
//   package.json, README.md, CHANGELOG.md
// The version is the core crate's (crates/ch24_wasm/Cargo.toml), so the package and the
// wasm inside it cannot disagree. `npm pack target/npm/package` makes the tarball.
import { cpSync, mkdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { crateVersion } from './version.mjs';

const ROOT = fileURLToPath(new URL('..', import.meta.url));
const OUT = `${ROOT}target/npm/package`;

const version = crateVersion(ROOT);
const root = JSON.parse(readFileSync(`${ROOT}package.json`, 'utf8'));

rmSync(OUT, { recursive: true, force: true });
mkdirSync(OUT, { recursive: true });
cpSync(`${ROOT}dist/widgets`, `${OUT}/widgets`, { recursive: true });
for (const f of ['ch24_wasm.js', 'ch24_wasm_bg.wasm', 'ch24_wasm.d.ts', 'ch24_wasm_bg.wasm.d.ts']) {
  cpSync(`${ROOT}dist/pkg/${f}`, `${OUT}/pkg/${f}`);
}

const manifest = {
  name: root.name,
  version,
  description: root.description,
  license: root.license,
  type: 'module',
  exports: {
    '.': { types: './widgets/index.d.ts', default: './widgets/index.js' },
    './package.json': './package.json',
    './custom-elements.json': './widgets/custom-elements.json',
    './html-data.json': './widgets/html-data.json',
  },
  types: './widgets/index.d.ts',
  // The Custom Elements Manifest (scripts/manifest.mjs), for editors and component catalogues.
  customElements: './widgets/custom-elements.json',
  // Importing a widget's module defines its element: no bundler may drop it as unused.
  sideEffects: ['./widgets/*.js'],
  files: ['widgets/', 'pkg/'],
  keywords: ['robotics', 'exploration', 'active-slam', 'webassembly', 'custom-elements', 'textbook'],
};
writeFileSync(`${OUT}/package.json`, `${JSON.stringify(manifest, null, 2)}\n`);
writeFileSync(`${OUT}/README.md`, `# ${root.name}

\`\`\`
npm install ${root.name}
import '${root.name}';  // once, in any module of the page
<frontier-chaser seed="1" policy="utility" w-c="0.35"></frontier-chaser>
\`\`\`

${root.description}. The import defines \`<frontier-chaser>\`, \`<ablation-table>\`,
\`<stopping-curve>\`, \`<disambiguation-detour>\`, \`<d-optimality>\` and \`<reference-run>\`.

The widgets load their stylesheets, their Web Worker and the wasm core by
\`new URL(…, import.meta.url)\`, which Vite and webpack follow and emit as assets. Rollup and
esbuild leave those URLs as written: add \`widgets/core-worker.js\` as a second entry named
\`core-worker\`, and copy \`widgets/*.css\` beside the bundle and \`pkg/ch24_wasm_bg.wasm\` into its
\`../pkg/\`. Under a Content-Security-Policy without \`data:\` in \`style-src\`, tell the bundler not
to inline small assets (Vite: \`build.assetsInlineLimit: 0\`).

\`widgets/custom-elements.json\` is the Custom Elements Manifest (package.json's \`customElements\`
names it); VS Code completes the tags, attributes and values with
\`"html.customData": ["node_modules/${root.name}/widgets/html-data.json"]\`. CHANGELOG.md says
what each version changed; the versions follow semver over the elements' attributes and API.
`);
cpSync(`${ROOT}CHANGELOG.md`, `${OUT}/CHANGELOG.md`);
console.log(`[package] ${root.name}@${version} in target/npm/package`);
