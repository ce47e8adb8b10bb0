#!/usr/bin/env bash
# The sanitizer step of CI (scripts/run-tests.sh calls it after the main
# ctest): in build-sanitize/ (clang, ASan + UBSan, UB fatal, leaks checked),
# the unit tests of the modules that read input, then every fuzz target for
# FUZZ_SECONDS (default 20). The deal.II-heavy modules' tests are not here:
# their build alone would exceed CI's budget (docs/verification.md).
# Environment: SANITIZE_BUILD_DIR, JOBS (build jobs, default nproc),
# FUZZ_SECONDS (0: no fuzzing).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${SANITIZE_BUILD_DIR:-$root/build-sanitize}
jobs=${JOBS:-$(nproc)}
fuzz_seconds=${FUZZ_SECONDS:-20}

# core: scenes (.prm, .json), binary checkpoint records; io: VTU writer and
# readers; circulation: state files and the 0D model; render_core: image
# comparison, colormaps, ticks (render_tests without OSMesa); http: the
# replay server's request reader.
unit_tests=(core_tests io_tests circulation_tests render_core_tests http_tests)

if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=clang++ \
    -DHEARTLOOP_FUZZ=ON -DHEARTLOOP_BUILD_BENCHMARKS=OFF >&2
fi
# One build of everything, for make to run its jobs across targets (the
# fuzz targets CI runs: scripts/fuzz.sh --list and its ci_targets).
build_targets=("${unit_tests[@]}")
[ "$fuzz_seconds" -gt 0 ] && build_targets+=(fuzz_scene_prm fuzz_scene_json fuzz_state_file fuzz_png
  fuzz_vtu_surface fuzz_gmsh_mesh fuzz_checkpoint_record fuzz_replay_events fuzz_http_request)
cmake --build "$build" -j "$jobs" --target "${build_targets[@]}" >&2

failed=()
for test in "${unit_tests[@]}"; do
  echo "sanitize: $test" >&2
  (cd "$root" &&
    ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    "$build/tests/$test" --gtest_brief=1) || failed+=("$test")
done
if [ "$fuzz_seconds" -gt 0 ]; then
  JOBS=$jobs "$root/scripts/fuzz.sh" --all "$fuzz_seconds" || failed+=(fuzzing)
fi
if [ ${#failed[@]} -gt 0 ]; then
  echo "sanitize: FAILED: ${failed[*]}" >&2
  exit 1
fi
echo "sanitize: ${unit_tests[*]} and the fuzz targets passed" >&2
