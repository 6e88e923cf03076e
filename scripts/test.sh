#!/usr/bin/env bash
# Runs every test: the C++ suite (GoogleTest under CTest), a short fuzz run of
# the scenario loader under AddressSanitizer and UndefinedBehaviorSanitizer,
# and the Python suite (pytest) against the installed package.
#
#   bash scripts/test.sh
#
# TERRACLEAN_FUZZ_SECONDS (default 20) bounds the fuzz run.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)

# One build serves the wheel and the C++ tests: what is tested is what is installed.
export TERRACLEAN_BUILD_DIR=build/test
export TERRACLEAN_CMAKE_DEFINES="-Ccmake.define.TERRACLEAN_BUILD_TESTS=ON"
bash scripts/setup.sh

echo "==> C++ tests (CTest)"
ctest --test-dir "$TERRACLEAN_BUILD_DIR" --output-on-failure -j "$jobs"

echo "==> fuzzing the scenario loader with ASan + UBSan"
cmake -S . -B build/sanitize -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DTERRACLEAN_SANITIZE=address,undefined -DTERRACLEAN_BUILD_FUZZERS=ON \
  -DTERRACLEAN_BUILD_TESTS=OFF -DTERRACLEAN_BUILD_PYTHON=OFF >/dev/null
cmake --build build/sanitize --target fuzz_scenario_loader -j "$jobs"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  build/sanitize/fuzz/fuzz_scenario_loader --seconds "${TERRACLEAN_FUZZ_SECONDS:-20}" examples/*.json

echo "==> Python tests (pytest)"
.venv/bin/python -m pytest
