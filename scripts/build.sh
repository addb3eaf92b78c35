#!/usr/bin/env bash
# Builds the wasm module and assembles the chapter page into dist/:
#   dist/index.html, dist/*.css      the host page (from web/)
#   dist/widgets/                    the custom elements (from widgets/, whole-line comments removed)
#   dist/pkg/                        ch24_wasm compiled by wasm-pack (--target web), then wasm-opt -O3
# dist/ is self-contained: any static file server can serve it, offline.
set -euo pipefail
cd "$(dirname "$0")/.."
# --mode no-install: never let wasm-pack download tools (the machine is offline).
wasm-pack build crates/ch24_wasm --release --target web --mode no-install \
  --out-dir ../../dist/pkg --out-name ch24_wasm --no-pack >/dev/null 2>dist.build.log || {
  cat dist.build.log >&2; exit 1; }
rm -f dist.build.log dist/pkg/.gitignore
# Binaryen's optimizer, from npm (package.json pins it), where wasm-pack would download it:
# a tenth smaller a module, as fast (docs/performance.md), every digest the same (the e2e tests).
[ -x node_modules/.bin/wasm-opt ] || { echo "no node_modules/.bin/wasm-opt: run bash scripts/setup.sh (or npm ci)" >&2; exit 1; }
node_modules/.bin/wasm-opt -O3 dist/pkg/ch24_wasm_bg.wasm -o dist/pkg/ch24_wasm_bg.wasm
mkdir -p dist/widgets
cp -r web/. dist/
cp -r widgets/. dist/widgets/
# The sources keep their comments; the page ships the code (the budget counts what ships).
node scripts/strip-comments.mjs dist/widgets
# What an author's editor reads of the widgets (the manifest and VS Code's custom data).
node scripts/manifest.mjs
echo "[build] dist/ ready ($(du -sh dist | cut -f1))"
node scripts/package.mjs
