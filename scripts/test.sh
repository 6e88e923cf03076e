#!/usr/bin/env bash
# Runs every test: the C++ suite (GoogleTest under CTest), short fuzz runs of
# the scenario loader, the plan reader, the planner and the robot link's frame
# decoder under AddressSanitizer
# and UndefinedBehaviorSanitizer, and the Python suite (pytest) against the
# installed package.
#
#   bash scripts/test.sh
#
# TERRACLEAN_FUZZ_SECONDS (default 20) bounds each fuzz run.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)
# Each step's header says how long the run has taken so far.
elapsed() { printf '%dm%02ds' $((SECONDS / 60)) $((SECONDS % 60)); }

# One build serves the wheel and the C++ tests: what is tested is what is
# installed. It is the demo's build too (scripts/setup.sh's default), so
# that after `scripts/demo.sh` only the tests are left to compile: turning
# the tests on changes no compile flag of the core.
export TERRACLEAN_BUILD_DIR=build/release
export TERRACLEAN_CMAKE_DEFINES="-Ccmake.define.TERRACLEAN_BUILD_TESTS=ON"
bash scripts/setup.sh

echo "==> [$(elapsed)] C++ tests (CTest)"
ctest --test-dir "$TERRACLEAN_BUILD_DIR" --output-on-failure -j "$jobs"

echo "==> [$(elapsed)] fuzzing the scenario loader, the plan reader, the planner and the frame decoder with ASan + UBSan"
# -O1 with line tables, as fuzzing builds usually are: half the compile time
# of -O2 -g, and stack traces still name the line.
cmake -S . -B build/sanitize -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
  -DTERRACLEAN_SANITIZE=address,undefined -DTERRACLEAN_BUILD_FUZZERS=ON \
  -DTERRACLEAN_BUILD_TESTS=OFF -DTERRACLEAN_BUILD_PYTHON=OFF >/dev/null
cmake --build build/sanitize --target fuzz_scenario_loader fuzz_plan_loader fuzz_planner fuzz_frame_decoder -j "$jobs"
seconds=${TERRACLEAN_FUZZ_SECONDS:-20}
plan_seeds=build/sanitize/plan-seeds
mkdir -p "$plan_seeds"
for example in examples/*.json; do
  # Impossible examples exit 1 and still write their plan.
  .venv/bin/terraclean plan "$example" -q -o "$plan_seeds/$(basename "$example")" || [ $? -eq 1 ]
done
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# The four run side by side, each for `seconds` of wall time; each run's
# output goes to its own log, shown when it fails.
fuzz_logs=build/sanitize/fuzz-logs
mkdir -p "$fuzz_logs"
fuzz() {
  local target=$1
  shift
  build/sanitize/fuzz/"$target" --seconds "$seconds" "$@" >"$fuzz_logs/$target.log" 2>&1 ||
    { echo "$target failed:" >&2; cat "$fuzz_logs/$target.log" >&2; return 1; }
  echo "$target: $(tail -n 1 "$fuzz_logs/$target.log")"
}
fuzzers=()
fuzz fuzz_scenario_loader examples/*.json & fuzzers+=($!)
fuzz fuzz_plan_loader "$plan_seeds"/*.json & fuzzers+=($!)
fuzz fuzz_planner examples/*.json & fuzzers+=($!)
fuzz fuzz_frame_decoder fuzz/corpus/frames/*.bin & fuzzers+=($!)
fuzz_failed=0
for fuzzer in "${fuzzers[@]}"; do
  wait "$fuzzer" || fuzz_failed=1
done
((fuzz_failed == 0)) || exit 1

echo "==> [$(elapsed)] Python tests (pytest, on every core)"
.venv/bin/python -m pytest -n auto
echo "==> [$(elapsed)] every test passed"
