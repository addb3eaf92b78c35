// Builds book/ with mdBook into target/book/, as an author's book would carry the widgets:
// the built elements and the wasm core (dist/widgets, dist/pkg, from scripts/build.sh) go in
// the book's source as ch24/, and the chapter page loads ch24/widgets/index.js as a module.
// The source is assembled in target/book-src/ so that book/ holds only what an author writes.
import { execFileSync } from 'node:child_process';
import { cpSync, existsSync, rmSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

const ROOT = fileURLToPath(new URL('../..', import.meta.url));
const SRC = `${ROOT}target/book-src`;
const OUT = `${ROOT}target/book`;

if (!existsSync(`${ROOT}dist/widgets/index.js`)) throw new Error('dist/ is not built: run scripts/build.sh first');
rmSync(SRC, { recursive: true, force: true });
rmSync(OUT, { recursive: true, force: true });
cpSync(`${ROOT}book`, SRC, { recursive: true });
cpSync(`${ROOT}dist/widgets`, `${SRC}/src/ch24/widgets`, { recursive: true });
cpSync(`${ROOT}dist/pkg`, `${SRC}/src/ch24/pkg`, { recursive: true });
execFileSync('mdbook', ['build', SRC, '--dest-dir', OUT], { stdio: ['ignore', 'inherit', 'inherit'] });
console.log('[book] target/book built by mdBook');
