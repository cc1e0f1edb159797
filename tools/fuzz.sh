#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz, in the "sanitize" preset's tree build-san: clang
# with the address and undefined-behaviour sanitizers) and runs each for SECONDS (default 60),
# seeded from the repository's own diagrams, cases and expressions. Prints each target's
# execution count; exits non-zero on a finding, which libFuzzer saves as
# build-san/findings/<target>/crash-*.
#   tools/fuzz.sh [SECONDS] [TARGET...]     TARGET: json, expression, case (default: all)
#   tools/fuzz.sh --runs N [TARGET...]      the long run: N executions each instead of a time
# Needs Debian's clang and libclang-rt-14-dev (apt-get install -y clang libclang-rt-14-dev).
set -euo pipefail
cd "$(dirname "$0")/.."
limit=(-max_total_time="${1:-60}")
what="in ${1:-60} s"
if [ "${1:-}" = --runs ]; then
  if ! [[ "${2:-}" =~ ^[1-9][0-9]*$ ]]; then
    echo "tools/fuzz.sh: --runs '${2:-}': the number of executions must be a positive integer" >&2
    exit 2
  fi
  limit=(-runs="$2")
  what="of $2 asked"
  shift
fi
shift || true
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=(json expression case)

cmake --preset sanitize >/dev/null
cmake --build build-san -j2 --target "${targets[@]/#/fuzz_}"

# Seeds: every JSON file of diagrams/ and cases/, and every expression written in them.
seeds=build-san/seeds
rm -rf "$seeds" && mkdir -p "$seeds/json" "$seeds/expression"
find diagrams cases -name '*.json' -print0 | xargs -0 -I{} sh -c 'cp "$1" "$2/$(echo "$1" | tr / _)"' _ {} "$seeds/json"
python3 - "$seeds/expression" <<'PY'
import glob, json, sys
n = 0
def walk(x):
    global n
    if isinstance(x, dict):
        for k, v in x.items():
            if isinstance(v, str) and k in ("expr", "value", "stop", "signal", "while", "to", "from", "initial"):
                open(f"{sys.argv[1]}/{n}", "w").write(v)
                n += 1
            walk(v)
    elif isinstance(x, list):
        for v in x:
            walk(v)
for f in glob.glob("diagrams/**/*.json", recursive=True) + glob.glob("cases/**/*.json", recursive=True):
    walk(json.load(open(f)))
PY

status=0
for t in "${targets[@]}"; do
  seed=$seeds/json
  [ "$t" = expression ] && seed=$seeds/expression
  mkdir -p "build-san/corpus/$t" "build-san/findings/$t"
  log=build-san/fuzz_$t.log
  # -timeout: an input taking 10 s is a hang, itself a finding; -rss_limit_mb likewise for memory.
  if ! "build-san/tests/fuzz/fuzz_$t" "${limit[@]}" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
        -artifact_prefix="build-san/findings/$t/" "build-san/corpus/$t" "$seed" >"$log" 2>&1; then
    status=1
    echo "fuzz_$t: FINDING, see $log and build-san/findings/$t/"
  fi
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
  echo "fuzz_$t: $runs executions $what"
done
exit $status
