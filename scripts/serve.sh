#!/usr/bin/env bash
# Installs what is missing, builds the widgets and serves the chapter page.
# Usage: scripts/serve.sh [PORT]   (default 8024)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
exec node scripts/static-server.mjs dist "${1:-8024}"
