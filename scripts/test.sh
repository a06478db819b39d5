#!/usr/bin/env bash
# Sets up, builds and runs every test: the Release suite with the validation
# layer on, the Python module's pytest suite in the project's environment,
# the Vulkan tests again under synchronization validation, the
# whole suite under ASan/UBSan, and each loader's fuzz target for a bounded
# time on its seed corpus. `.ci/run` calls this.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh

export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-$(mktemp -d)}
export VK_DRIVER_FILES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json
JOBS=$(nproc)
# The tree setup.sh just built (it honours PTVK_BUILD_DIR the same way).
BUILD_DIR=${PTVK_BUILD_DIR:-build}

# ctest, then every test it skipped with the reason (its summary names
# them without one), whether or not a test failed.
run_ctest() {
  local junit rc=0
  junit=$(mktemp --suffix=.xml)
  ctest --output-on-failure -j "$JOBS" --output-junit "$junit" "$@" || rc=$?
  /usr/bin/python3 scripts/list_skipped.py "$junit" || true
  rm -f "$junit"
  return $rc
}

echo "== Release tests (validation layer on)"
run_ctest --test-dir "$BUILD_DIR"

echo "== Python module tests (pytest, validation layer on)"
PTVK_BIN="$(realpath "$BUILD_DIR")/ptvk" PTVK_VALIDATION=1 "${PTVK_VENV:-.venv}/bin/python" -m pytest -q -p no:cacheprovider python/tests

echo "== Vulkan tests under synchronization validation"
# Every test labelled vulkan (tests/CMakeLists.txt): the device unit tests,
# the render, context and bench CLI tests, the stress suite and the explorer.
PTVK_SYNC_VALIDATION=1 run_ctest --test-dir "$BUILD_DIR" -L vulkan

echo "== ASan/UBSan build and tests"
EXTRA=()
[ "${CI:-}" = "true" ] && EXTRA+=(-DPTVK_WERROR=ON)
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=Debug -DPTVK_SANITIZE=ON "${EXTRA[@]}" > /dev/null
cmake --build build-asan
# Leak checking is left to the fuzz run: the Vulkan loader and Mesa keep
# process-lifetime allocations that LeakSanitizer reports.
# The whole stress suite (every case and its mutant, about 45 s in Release)
# outlasts a test's 10 minutes under ASan; its runner, error model and
# mutants get one group of cases there instead.
ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  run_ctest --test-dir build-asan -LE stress
ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  build-asan/ptvk stress --validate --filter sliver

echo "== Fuzz targets (bounded)"
cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPTVK_FUZZ=ON \
  -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_C_COMPILER=clang-14 > /dev/null
cmake --build build-fuzz
FUZZ_SECONDS=${PTVK_FUZZ_SECONDS:-15}
# Each target works on a copy of its seed corpus under build-fuzz/work/; a
# crash, leak or timeout prints libFuzzer's whole report and leaves the
# input that caused it in build-fuzz/artifacts/NAME/, whose path is printed.
for f in build-fuzz/fuzz_*; do
  name=$(basename "$f"); corpus=tests/fuzz/corpus/${name#fuzz_}
  work=build-fuzz/work/$name; artifacts=build-fuzz/artifacts/$name
  rm -rf "$work"; mkdir -p "$work" "$artifacts"
  cp -r "$corpus"/. "$work"/ 2>/dev/null || true
  echo "-- $name (${FUZZ_SECONDS}s)"
  log=build-fuzz/work/$name.log
  if "$f" -max_total_time="$FUZZ_SECONDS" -rss_limit_mb=2048 -max_len=65536 -timeout=10 \
       -artifact_prefix="$artifacts/" "$work" > "$log" 2>&1; then
    tail -n 2 "$log"
  else
    cat "$log"
    echo "FUZZ FAILURE in $name: the input is kept in $(pwd)/$artifacts/:"
    ls -l "$artifacts"
    exit 1
  fi
done
echo "all tests passed"
