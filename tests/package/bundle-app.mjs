// An author's one-page app that takes the widgets as an npm dependency, bundled by Vite:
//   1. `npm pack` the package that scripts/build.sh assembled (target/npm/package);
//   2. a fresh project in target/bundle-app/ installs the tarball (it has no dependencies,
//      so no registry is asked) and imports it from its one module, main.js;
//   3. Vite (the project's own devDependency) builds it into target/bundle-app/dist/.
// The page is the chapter page (web/index.html) with its module script replaced, so the
// same digest checks run on it (tests/engines/page.test.mjs with CH24_SITE).
import { execFileSync } from 'node:child_process';
import { cpSync, mkdirSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

const ROOT = fileURLToPath(new URL('../..', import.meta.url));
const NPM = `${ROOT}target/npm`;
const APP = `${ROOT}target/bundle-app`;
const run = (cmd, args, cwd) => execFileSync(cmd, args, { cwd, encoding: 'utf8', stdio: ['ignore', 'pipe', 'inherit'] });

for (const f of readdirSync(NPM)) if (f.endsWith('.tgz')) rmSync(`${NPM}/${f}`);
const [{ filename }] = JSON.parse(run('npm', ['pack', '--json', '--pack-destination', NPM, `${NPM}/package`], ROOT));
const { name } = JSON.parse(readFileSync(`${NPM}/package/package.json`, 'utf8'));

rmSync(APP, { recursive: true, force: true });
mkdirSync(APP, { recursive: true });
writeFileSync(`${APP}/package.json`, `${JSON.stringify({ name: 'chapter-24-app', private: true, type: 'module' }, null, 2)}\n`);
run('npm', ['install', '--no-audit', '--no-fund', '--offline', '--loglevel=error', `${NPM}/${filename}`], APP);

const page = readFileSync(`${ROOT}web/index.html`, 'utf8');
const script = '<script type="module" src="widgets/index.js"></script>';
if (!page.includes(script)) throw new Error(`web/index.html no longer loads the widgets with ${script}`);
writeFileSync(`${APP}/index.html`, page.replace(script, '<script type="module" src="./main.js"></script>'));
writeFileSync(`${APP}/main.js`, `import '${name}';\n`);
for (const f of ['page.css', 'favicon.svg']) cpSync(`${ROOT}web/${f}`, `${APP}/${f}`);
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
const assets = readdirSync(`${APP}/dist/assets`);
if (!assets.some((f) => f.endsWith('.wasm'))) throw new Error(`the bundle has no wasm asset: ${assets.join(', ')}`);
console.log(`[bundle-app] ${filename} bundled by Vite into target/bundle-app/dist (${assets.length} assets)`);
