#!/usr/bin/env bash
# Runs every test: installs what is missing, then
#   1. formatting and lints (cargo fmt, clippy with the determinism guard);
#   2. native tests of the core and bindings, including the golden digests;
#   3. the bindings' tests compiled to wasm32, in headless Chromium (same golden digests);
#   4. the widgets' pure-JS unit tests (node --test);
#   5. end-to-end tests of the served page in Chromium (Playwright).
# Ends with one line "tests: N passed, M failed".
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh

# Property tests draw from a fixed seed, so a commit passes or fails the same way
# every time; the README's hunting command draws fresh worlds instead.
export PROPTEST_RNG_SEED="${PROPTEST_RNG_SEED:-24}"

log=$(mktemp -d)
stage() { printf '\n\033[1m== %s\033[0m\n' "$1"; }
started=$SECONDS

stage "format and lint"
cargo fmt --all -- --check
cargo clippy -q --workspace --all-targets -- -D warnings
# The widgets' TypeScript declarations must type-check.
npx tsc --noEmit --strict --lib es2022,dom widgets/index.d.ts
# The core must stay free of browser crates: the bindings are the only bridge.
if cargo tree -p ch24_explore -e normal | grep -E 'wasm-bindgen|js-sys|web-sys'; then
  echo "ch24_explore depends on a browser crate" >&2; exit 1
fi

stage "native tests"
cargo test --workspace 2>&1 | tee "$log/native.txt"

stage "wasm tests in headless Chromium"
wasm-pack test --headless --chrome --mode no-install crates/ch24_wasm 2>&1 | tee "$log/wasm.txt"

stage "widget unit tests"
node --test tests/unit/ 2>&1 | tee "$log/unit.txt"

stage "build the page and the native examples the page is compared with"
bash scripts/build.sh
cargo build -q --release -p ch24_explore --examples

stage "end-to-end tests in Chromium"
npx playwright test 2>&1 | tee "$log/e2e.txt"

passed=$(( $(grep -ho 'test result: ok\. [0-9]* passed' "$log/native.txt" "$log/wasm.txt" | awk '{s+=$4} END {print s+0}') \
  + $(awk '/^# pass/ {s+=$3} END {print s+0}' "$log/unit.txt") \
  + $(grep -Eo '^ *[0-9]+ passed' "$log/e2e.txt" | awk '{s+=$1} END {print s+0}') ))
printf '\nall stages green in %d s\n' $(( SECONDS - started ))
# set -e stopped at the first failing stage, so reaching here means none failed.
echo "tests: $passed passed, 0 failed"
