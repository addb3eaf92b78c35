#!/usr/bin/env bash
# Runs every test: installs what is missing, then
#   1. formatting, lints and docs (cargo fmt, clippy with the determinism guard, cargo doc);
#   2. native tests of the core and bindings, including the golden digests;
#   3. the bindings' tests compiled to wasm32, in Chromium, Firefox and WebKit (same golden digests);
#   4. the widgets' pure-JS unit tests (node --test);
#   5. end-to-end tests of the served page in Chromium (Playwright);
#   6. the page's seeded results in Firefox and WebKit (W3C WebDriver);
#   7. the npm package, installed into an author's app built by Vite, webpack, Rollup, esbuild
#      and no bundler (an import map), and the chapter as an mdBook (book/), each with the same
#      checks in Chromium (ChromeDriver).
# Prints each stage's time.
# Ends with one line "tests: N passed, M failed".
set -euo pipefail
cd "$(dirname "$0")/.."

# Property tests draw from a fixed seed, so a commit passes or fails the same way
# every time; the hunting command in docs/testing.md draws fresh worlds instead.
export PROPTEST_RNG_SEED="${PROPTEST_RNG_SEED:-24}"

log=$(mktemp -d)
started=$SECONDS
stage_started=$SECONDS
times=()
stage() {
  [ -z "${stage_name:-}" ] || times+=("$(printf '%5d s  %s' $(( SECONDS - stage_started )) "$stage_name")")
  stage_name=$1
  stage_started=$SECONDS
  printf '\n\033[1m== %s\033[0m\n' "$1"
}

stage "setup"
bash scripts/setup.sh

stage "format and lint"
cargo fmt --all -- --check
cargo clippy -q --workspace --all-targets -- -D warnings
# The API docs a Rust reader browses: every intra-doc link resolves.
RUSTDOCFLAGS="-D warnings" cargo doc -q --no-deps --workspace
# The widgets' TypeScript declarations must type-check.
npx tsc --noEmit --strict --lib es2022,dom widgets/index.d.ts
# The core must stay free of browser crates: the bindings are the only bridge.
if cargo tree -p ch24_explore -e normal | grep -E 'wasm-bindgen|js-sys|web-sys'; then
  echo "ch24_explore depends on a browser crate" >&2; exit 1
fi

stage "native tests"
cargo test --workspace 2>&1 | tee "$log/native.txt"
# cargo test writes the TypeScript declarations of the core's types: the committed ones must match.
if [ -n "$(git status --porcelain -- widgets/generated tests/unit/generated)" ]; then
  git status --porcelain -- widgets/generated tests/unit/generated >&2
  echo "widgets/generated/ or tests/unit/generated/ differs from what the core gives: commit what cargo test wrote" >&2
  exit 1
fi

# wasm-bindgen-test-runner (the cargo runner for wasm32) picks the browser from the driver
# named in its environment; WebKitGTK is not headless, so it gets a virtual display.
wasm_in() {
  env "$@" cargo test --target wasm32-unknown-unknown -p ch24_wasm 2>&1
}
stage "wasm tests in headless Chromium"
wasm_in CHROMEDRIVER="$(command -v chromedriver)" | tee "$log/wasm-chromium.txt"
stage "wasm tests in headless Firefox"
wasm_in GECKODRIVER="$(command -v geckodriver)" | tee "$log/wasm-firefox.txt"
# WebKitGTK 2.50.6's web process goes wrong now and then while it runs our page: a wrong
# disambiguation-detour batch (mean steps 6.07 against 6.13), a wrong reference digest in the
# wasm tests, a general-protection fault inside JavaScriptCore, a segfault in its in-place
# interpreter, and once a JavaScript object that had become undefined in wasm-bindgen's glue.
# Chromium and Firefox never did, with the same module. Both WebKit stages turn off two of
# JavaScriptCore's wasm mechanisms, with the engine's own options:
# * loop OSR entry (JSC_useWasmOSR=0), the jump of a long-running loop from the interpreter into
#   compiled code mid-run. WebKit fixed a bug there after 2.50 branched (PR 52960, October 2025:
#   the entry into BBQ code read the live floating-point registers' bytes as an integer and
#   loaded that number, converted), which would give wrong numbers in long single calls like
#   ours. With it on, 1 run of the page tests in 6 went wrong here; with it off, 1 in 22 (the
#   undefined object). The runs were no slower: functions still tier up, each at its next call.
# * the in-place interpreter (JSC_useWasmIPInt=0), whose local.get handler segfaulted once. The
#   module then starts in JSC's older interpreter and goes to the same compilers.
# With the module built with simd128, 1 run of the page tests in 25 went wrong: the allocator's own
# check (dlmalloc's `psize >= size + min_overhead`) found its heap corrupted in the detour batch.
# The wasm tests once hit "Out of bounds memory access" in the square-root test's long loop (the
# `core` binary), then passed 15 runs in a row on the same build.
# A run that still goes wrong fails: nothing is retried.
export JSC_useWasmIPInt=0 JSC_useWasmOSR=0
stage "wasm tests in WebKit (WebKitGTK, under Xvfb)"
xvfb-run -a env SAFARIDRIVER="$(command -v WebKitWebDriver)" cargo test --target wasm32-unknown-unknown -p ch24_wasm 2>&1 \
  | tee "$log/wasm-webkit.txt"

stage "widget unit tests"
node --test tests/unit/ 2>&1 | tee "$log/unit.txt"

stage "build the page and the native examples the page is compared with"
bash scripts/build.sh
node tests/book/build-book.mjs
cargo build -q --release -p ch24_explore --examples

stage "end-to-end tests in Chromium"
npx playwright test 2>&1 | tee "$log/e2e.txt"

stage "the page in Firefox (WebDriver)"
CH24_ENGINE=firefox node --test tests/engines/ 2>&1 | tee "$log/engine-firefox.txt"
stage "the page in WebKit (WebDriver, under Xvfb)"
CH24_ENGINE=webkit xvfb-run -a node --test tests/engines/ 2>&1 | tee "$log/engine-webkit.txt"
# The author's app under every bundler, and with none (an import map: an inline script, so
# served without the CSP, as a page with one would give it its hash).
for bundler in vite webpack rollup esbuild importmap; do
  stage "the npm package in an app built by $bundler, in Chromium (WebDriver)"
  node tests/package/bundle-app.mjs "$bundler"
  csp=on; [ "$bundler" != importmap ] || csp=off
  CH24_ENGINE=chromium CH24_SITE="target/bundle-$bundler/dist" CH24_CSP=$csp node --test tests/engines/ 2>&1 \
    | tee "$log/engine-bundle-$bundler.txt"
done
stage "the chapter as an mdBook, in Chromium (WebDriver)"
CH24_ENGINE=chromium CH24_SITE=target/book CH24_CSP=off node --test tests/engines/ 2>&1 | tee "$log/engine-book.txt"
stage "done"

cargo_passed() { grep -ho 'test result: ok\. [0-9]* passed' "$@" | awk '{s+=$4} END {print s+0}'; }
node_passed() { awk '/^# pass/ {s+=$3} END {print s+0}' "$@"; }
printf '\nstage times:\n'
printf '%s\n' "${times[@]}"
printf 'by engine: wasm tests Chromium %d, Firefox %d, WebKit %d; page tests Chromium %d, Firefox %d, WebKit %d; bundled apps Chromium %d; book Chromium %d\n' \
  "$(cargo_passed "$log/wasm-chromium.txt")" "$(cargo_passed "$log/wasm-firefox.txt")" "$(cargo_passed "$log/wasm-webkit.txt")" \
  "$(grep -Eo '^ *[0-9]+ passed' "$log/e2e.txt" | awk '{s+=$1} END {print s+0}')" \
  "$(node_passed "$log/engine-firefox.txt")" "$(node_passed "$log/engine-webkit.txt")" "$(node_passed "$log"/engine-bundle-*.txt)" "$(node_passed "$log/engine-book.txt")"
passed=$(( $(cargo_passed "$log/native.txt" "$log"/wasm-*.txt) \
  + $(node_passed "$log/unit.txt" "$log"/engine-*.txt) \
  + $(grep -Eo '^ *[0-9]+ passed' "$log/e2e.txt" | awk '{s+=$1} END {print s+0}') ))
printf '\nall stages green in %d s\n' $(( SECONDS - started ))
# set -e stopped at the first failing stage, so reaching here means none failed.
echo "tests: $passed passed, 0 failed"
