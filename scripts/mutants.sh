#!/usr/bin/env bash
# Mutation testing of the core's chapter modules with cargo-mutants: every
# mutant of these files is built and the crate's tests run against it; a
# mutant the tests do not fail "survives". Not part of CI (hours on two cores).
#
#   bash scripts/mutants.sh                 # every chapter module
#   bash scripts/mutants.sh --iterate       # skip the mutants an earlier run already caught
#   MUTANTS_PART=detour bash scripts/mutants.sh   # one part: explore, detour or dopt
#   MUTANTS_PART=explore MUTANTS_FILES=explore/planning/utility.rs bash scripts/mutants.sh
#   MUTANTS_OUT=/tmp/m bash scripts/mutants.sh
#
# The scores per module, and the survivors judged equivalent, are in docs/testing.md.
set -euo pipefail
cd "$(dirname "$0")/.."

CARGO_MUTANTS_VERSION=27.1.0
if ! cargo mutants --version 2>/dev/null | grep -q "$CARGO_MUTANTS_VERSION"; then
  cargo install cargo-mutants --locked --version "$CARGO_MUTANTS_VERSION"
fi

src=crates/ch24_explore/src
# Each module with the test binary of its part (and the crate's unit tests): building and
# running the other parts' tests and the examples for every mutant would triple the time.
groups=(
  "explore:explore/planning/info_gain.rs explore/planning/frontier.rs explore/planning/nav_field.rs explore/planning/utility.rs explore/run/decision.rs"
  "detour:detour/belief.rs detour/candidates.rs"
  "dopt:dopt/information.rs dopt/optimality.rs"
)
out=${MUTANTS_OUT:-target/mutants}
for group in "${groups[@]}"; do
  part=${group%%:*}
  if [ -n "${MUTANTS_PART:-}" ] && [ "$MUTANTS_PART" != "$part" ]; then continue; fi
  files=()
  for m in ${MUTANTS_FILES:-${group#*:}}; do files+=(-f "$src/$m"); done
  mkdir -p "$out/$part"
  # Property tests draw from the suite's fixed seed, so a mutant is caught or not on every run alike.
  PROPTEST_RNG_SEED=24 cargo mutants -p ch24_explore --test-package ch24_explore \
    --cargo-test-arg=--lib --cargo-test-arg="--test=$part" \
    --output "$out/$part" --jobs "${MUTANTS_JOBS:-2}" "${files[@]}" "$@" || true
done

# The score per file, from the lists cargo-mutants writes (one mutant per line, "file:line:col: …"):
# caught / (caught + missed + timeout); a timeout counts as caught, an unviable mutant not at all.
python3 - "$out" <<'PY'
import collections, glob, os, sys
per = collections.defaultdict(collections.Counter)
for kind in ("caught", "missed", "timeout", "unviable"):
    for path in glob.glob(os.path.join(sys.argv[1], "*", "mutants.out", kind + ".txt")):
        for line in open(path):
            if line.strip():
                per[line.split(":", 1)[0]][kind] += 1
print("| module | caught | missed | timeout | unviable | score |")
print("| --- | --- | --- | --- | --- | --- |")
for f in sorted(per):
    c = per[f]
    viable = c["caught"] + c["missed"] + c["timeout"]
    score = f"{100.0 * (c['caught'] + c['timeout']) / viable:.0f} %" if viable else "–"
    name = f.removeprefix("crates/ch24_explore/src/")
    print(f"| `{name}` | {c['caught']} | {c['missed']} | {c['timeout']} | {c['unviable']} | {score} |")
PY
