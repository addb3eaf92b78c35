#!/usr/bin/env bash
# Installs what building and testing need, skipping whatever is already there.
# Safe to run again: a warm machine passes through in a few seconds.
set -euo pipefail
cd "$(dirname "$0")/.."

WASM_BINDGEN_VERSION=0.2.130   # must equal the wasm-bindgen crate pinned in crates/ch24_wasm
WASM_PACK_VERSION=0.15.1
GECKODRIVER_VERSION=0.37.0
MDBOOK_VERSION=0.5.4           # builds book/, the chapter as an author's mdBook

say() { printf '\033[1m[setup %3d s]\033[0m %s\n' "$SECONDS" "$*"; }
apt_install() {
  export DEBIAN_FRONTEND=noninteractive
  [ -n "${APT_UPDATED:-}" ] || { apt-get update -qq; APT_UPDATED=1; }
  apt-get install -y -qq "$@" >/dev/null
}

# The machine's own Rust toolchain (rustup) is a prerequisite; everything else is installed here.
command -v cargo >/dev/null && command -v rustup >/dev/null || {
  echo "[setup] cargo and rustup are needed (https://rustup.rs); install them, then run this again" >&2
  exit 1; }
command -v cc >/dev/null || { say "installing a C toolchain (apt)"; apt_install build-essential pkg-config; }
command -v node >/dev/null && command -v npm >/dev/null || { say "installing Node.js and npm (apt)"; apt_install nodejs npm; }

if ! command -v chromium >/dev/null || ! command -v chromedriver >/dev/null; then
  say "installing Chromium and ChromeDriver (apt)"
  apt_install chromium chromium-driver
fi

# The other two engines readers use: Firefox (geckodriver) and WebKit (WebKitGTK's driver and
# MiniBrowser, which need an X display: Xvfb).
if ! command -v firefox-esr >/dev/null || ! command -v WebKitWebDriver >/dev/null || ! command -v xvfb-run >/dev/null; then
  say "installing Firefox ESR, WebKitGTK's WebDriver and Xvfb (apt)"
  apt_install firefox-esr webkit2gtk-driver xvfb xauth
fi

# pdftotext and pdftoppm: the print test reads the PDF Chromium renders of the page.
command -v pdftotext >/dev/null && command -v pdftoppm >/dev/null || { say "installing poppler-utils (apt)"; apt_install poppler-utils; }

if ! rustup target list --installed | grep -qx wasm32-unknown-unknown; then
  say "adding the wasm32-unknown-unknown target"
  rustup target add wasm32-unknown-unknown
fi

rustup component list --installed | grep -q '^clippy' || rustup component add clippy
rustup component list --installed | grep -q '^rustfmt' || rustup component add rustfmt

if [ "$(wasm-bindgen --version 2>/dev/null)" != "wasm-bindgen $WASM_BINDGEN_VERSION" ]; then
  say "installing wasm-bindgen-cli $WASM_BINDGEN_VERSION"
  # Not --locked: its lockfile pins a crate that has since been yanked.
  cargo install -q wasm-bindgen-cli --version "$WASM_BINDGEN_VERSION"
fi

if [ "$(wasm-pack --version 2>/dev/null)" != "wasm-pack $WASM_PACK_VERSION" ]; then
  say "installing wasm-pack $WASM_PACK_VERSION"
  cargo install -q wasm-pack --version "$WASM_PACK_VERSION" --locked
fi

if [ "$(geckodriver --version 2>/dev/null | head -n1 | cut -d' ' -f2)" != "$GECKODRIVER_VERSION" ]; then
  say "installing geckodriver $GECKODRIVER_VERSION"
  # From crates.io: npm's geckodriver downloads a prebuilt binary, which this machine cannot.
  cargo install -q geckodriver --version "$GECKODRIVER_VERSION" --locked
fi

if [ "$(mdbook --version 2>/dev/null)" != "mdbook v$MDBOOK_VERSION" ]; then
  say "installing mdbook $MDBOOK_VERSION"
  # Only `mdbook build` is used: no serve or watch (their web server and file watcher).
  cargo install -q mdbook --version "$MDBOOK_VERSION" --locked --no-default-features --features search
fi

if [ -f package.json ] && { [ ! -d node_modules ] || [ package-lock.json -nt node_modules/.package-lock.json ]; }; then
  say "installing npm packages"
  if [ -f package-lock.json ]; then npm ci --no-audit --no-fund --loglevel=error; else npm install --no-audit --no-fund --loglevel=error; fi
fi
say "toolchain ready"
