#!/usr/bin/env bash
# Mutation testing of the core's chapter modules with cargo-mutants: every
# mutant of these files is built and the crate's tests run against it; a
# mutant the tests do not fail "survives". Not part of CI (hours on two cores).
#
#   bash scripts/mutants.sh                 # every chapter module
#   bash scripts/mutants.sh --iterate       # skip the mutants an earlier run already caught
#   MUTANTS_OUT=/tmp/m bash scripts/mutants.sh -f crates/ch24_explore/src/detour/belief.rs
#
# The scores per module, and the survivors judged equivalent, are in docs/testing.md.
set -euo pipefail
cd "$(dirname "$0")/.."

CARGO_MUTANTS_VERSION=27.1.0
if ! cargo mutants --version 2>/dev/null | grep -q "$CARGO_MUTANTS_VERSION"; then
  cargo install cargo-mutants --locked --version "$CARGO_MUTANTS_VERSION"
fi

src=crates/ch24_explore/src
modules=(
  explore/planning/info_gain.rs
  explore/planning/frontier.rs
  explore/planning/nav_field.rs
  explore/planning/utility.rs
  explore/run/decision.rs
  detour/belief.rs
  detour/candidates.rs
  dopt/information.rs
  dopt/optimality.rs
)
files=()
if [[ " $* " != *" -f "* ]]; then
  for m in "${modules[@]}"; do files+=(-f "$src/$m"); done
fi

out=${MUTANTS_OUT:-target/mutants}
mkdir -p "$out"
# Property tests draw from the suite's fixed seed, so a mutant is caught or not on every run alike.
PROPTEST_RNG_SEED=24 cargo mutants -p ch24_explore --test-package ch24_explore \
  --output "$out" --jobs "${MUTANTS_JOBS:-2}" "${files[@]}" "$@" || true

# The score per file: caught / (caught + missed); timeouts count as caught, unviable mutants not at all.
python3 - "$out/mutants.out/outcomes.json" <<'PY'
import collections, json, sys
outcomes = json.load(open(sys.argv[1]))["outcomes"]
per = collections.defaultdict(collections.Counter)
for o in outcomes:
    scen = o["scenario"]
    if not isinstance(scen, dict) or "Mutant" not in scen:
        continue
    per[scen["Mutant"]["file"]][o["summary"]] += 1
print("| module | caught | missed | timeout | unviable | score |")
print("| --- | --- | --- | --- | --- | --- |")
for f in sorted(per):
    c = per[f]
    caught, missed, timeout = c["CaughtMutant"], c["MissedMutant"], c["Timeout"]
    viable = caught + missed + timeout
    score = 100.0 * (caught + timeout) / viable if viable else float("nan")
    print(f"| `{f.removeprefix('crates/ch24_explore/src/')}` | {caught} | {missed} | {timeout} | {c['Unviable']} | {score:.0f} % |")
PY
