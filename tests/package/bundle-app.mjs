// An author's one-page app that takes the widgets as an npm dependency, built by one of the
// bundlers authors use (`node tests/package/bundle-app.mjs vite|webpack|rollup|esbuild|importmap`):
//   1. `npm pack` the package that scripts/build.sh assembled (target/npm/package);
//   2. a fresh project in target/bundle-<name>/ installs the tarball (it has no dependencies,
//      so no registry is asked) and imports it from its one module, main.js;
//   3. the bundler (this repository's pinned devDependency, as the author's own would be) builds
//      it into target/bundle-<name>/dist/, with the recipe the README gives for it.
// The page is the chapter page (web/index.html) with its module script replaced, so the same
// digest checks run on it (tests/engines/page.test.mjs with CH24_SITE).
//
// What each needs, beyond `import 'ch24-exploration-widgets'`:
//   vite      nothing (assetsInlineLimit: 0 and worker format 'es' only for a strict CSP);
//   webpack   nothing: it follows new URL(…, import.meta.url) and new Worker(new URL(…)) itself;
//   rollup    @rollup/plugin-node-resolve, the worker as a second input, and the COPY step;
//   esbuild   the worker as a second entry point, and the COPY step;
//   importmap no build: the package's files served as they are, an import map naming them.
// COPY: rollup and esbuild leave `new URL('./x.css', import.meta.url)` as written, so the
// package's stylesheets go beside the bundle and its wasm into ../pkg/ (where the widgets'
// modules look for them).
import { execFileSync } from 'node:child_process';
import { cpSync, mkdirSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { fileURLToPath, pathToFileURL } from 'node:url';

const BUNDLERS = ['vite', 'webpack', 'rollup', 'esbuild', 'importmap'];
const bundler = process.argv[2] ?? 'vite';
if (!BUNDLERS.includes(bundler)) throw new Error(`bundle-app: no bundler ${bundler} (one of ${BUNDLERS.join(', ')})`);

const ROOT = fileURLToPath(new URL('../..', import.meta.url));
const NPM = `${ROOT}target/npm`;
const APP = `${ROOT}target/bundle-${bundler}`;
const DIST = `${APP}/dist`;
const run = (cmd, args, cwd) => execFileSync(cmd, args, { cwd, encoding: 'utf8', stdio: ['ignore', 'pipe', 'inherit'] });
const tool = (name) => import(pathToFileURL(createRequire(`${ROOT}package.json`).resolve(name)).href);

for (const f of readdirSync(NPM)) if (f.endsWith('.tgz')) rmSync(`${NPM}/${f}`);
const [{ filename }] = JSON.parse(run('npm', ['pack', '--json', '--pack-destination', NPM, `${NPM}/package`], ROOT));
const { name } = JSON.parse(readFileSync(`${NPM}/package/package.json`, 'utf8'));
const PKG = `${APP}/node_modules/${name}`;

rmSync(APP, { recursive: true, force: true });
mkdirSync(APP, { recursive: true });
writeFileSync(`${APP}/package.json`, `${JSON.stringify({ name: 'chapter-24-app', private: true, type: 'module' }, null, 2)}\n`);
run('npm', ['install', '--no-audit', '--no-fund', '--offline', '--loglevel=error', `${NPM}/${filename}`], APP);

const page = readFileSync(`${ROOT}web/index.html`, 'utf8');
const script = '<script type="module" src="widgets/index.js"></script>';
if (!page.includes(script)) throw new Error(`web/index.html no longer loads the widgets with ${script}`);
/** The chapter page, loading `src` as its one module (after `head`, if given). */
const html = (src, head = '') => page.replace(script, `${head}<script type="module" src="${src}"></script>`);
writeFileSync(`${APP}/main.js`, `import '${name}';\n`);
const statics = (dir) => { for (const f of ['page.css', 'favicon.svg']) cpSync(`${ROOT}web/${f}`, `${dir}/${f}`); };

/** The COPY step of rollup and esbuild: stylesheets beside the bundle in `assets`, the wasm in ../pkg. */
function copyAssets(assets) {
  for (const f of readdirSync(`${PKG}/widgets`)) if (f.endsWith('.css')) cpSync(`${PKG}/widgets/${f}`, `${assets}/${f}`);
  cpSync(`${PKG}/pkg/ch24_wasm_bg.wasm`, `${assets}/../pkg/ch24_wasm_bg.wasm`);
}
const entries = { main: `${APP}/main.js`, 'core-worker': `${PKG}/widgets/core-worker.js` };

if (bundler === 'vite') {
  writeFileSync(`${APP}/index.html`, html('./main.js'));
  statics(APP);
  // Relative URLs, so the build can be served from any path; no inlined assets, because the
  // test server's CSP (scripts/static-server.mjs) has no data: in style-src.
  writeFileSync(`${APP}/vite.config.js`, `export default {
  base: './',
  logLevel: 'warn',
  build: { target: 'es2022', assetsInlineLimit: 0 },
  worker: { format: 'es' },
};
`);
  run('node', [`${ROOT}node_modules/vite/bin/vite.js`, 'build', '--config', `${APP}/vite.config.js`, APP], APP);
} else if (bundler === 'webpack') {
  const { default: webpack } = await tool('webpack');
  const stats = await new Promise((resolve, reject) => webpack({
    mode: 'production',
    context: APP,
    entry: './main.js',
    output: { path: `${DIST}/assets`, filename: 'main.js', publicPath: 'auto', clean: true },
    devtool: false,
    performance: { hints: false },
  }, (err, s) => (err ? reject(err) : resolve(s))));
  if (stats.hasErrors()) throw new Error(stats.toString({ all: false, errors: true }));
  writeFileSync(`${DIST}/index.html`, html('./assets/main.js'));
} else if (bundler === 'rollup') {
  const { rollup } = await tool('rollup');
  const { nodeResolve } = await tool('@rollup/plugin-node-resolve');
  const bundle = await rollup({ input: entries, plugins: [nodeResolve({ browser: true })], logLevel: 'warn' });
  await bundle.write({ dir: `${DIST}/assets`, format: 'es', entryFileNames: '[name].js', chunkFileNames: '[name]-[hash].js' });
  await bundle.close();
  copyAssets(`${DIST}/assets`);
  writeFileSync(`${DIST}/index.html`, html('./assets/main.js'));
} else if (bundler === 'esbuild') {
  const esbuild = await tool('esbuild');
  await esbuild.build({
    entryPoints: entries, bundle: true, splitting: true, format: 'esm', target: 'es2022', outdir: `${DIST}/assets`, logLevel: 'warning',
  });
  copyAssets(`${DIST}/assets`);
  writeFileSync(`${DIST}/index.html`, html('./assets/main.js'));
} else {
  // No bundler: the package's files as they are, under vendor/, and an import map that names
  // the package for the page's own module. (An inline import map is a script: under a CSP it
  // needs its hash in script-src.)
  mkdirSync(`${DIST}/vendor`, { recursive: true });
  cpSync(PKG, `${DIST}/vendor/${name}`, { recursive: true });
  cpSync(`${APP}/main.js`, `${DIST}/main.js`);
  const map = { imports: { [name]: `./vendor/${name}/widgets/index.js` } };
  writeFileSync(`${DIST}/index.html`, html('./main.js', `<script type="importmap">${JSON.stringify(map)}</script>\n`));
}
if (bundler !== 'vite') statics(DIST);

const files = readdirSync(DIST, { recursive: true }).map(String);
if (!files.some((f) => f.endsWith('.wasm'))) throw new Error(`the ${bundler} build has no wasm: ${files.join(', ')}`);
console.log(`[bundle-app] ${filename} built by ${bundler} into target/bundle-${bundler}/dist (${files.length} files)`);
