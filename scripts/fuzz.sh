#!/usr/bin/env bash
# The fuzz targets of tests/fuzz (libFuzzer, ASan + UBSan, clang), built in
# build-sanitize/ (never in build/) and run on their corpus.
#   scripts/fuzz.sh TARGET SECONDS   build fuzz_TARGET, fuzz it for SECONDS
#   scripts/fuzz.sh --all SECONDS    every target in turn (CI)
#   scripts/fuzz.sh --list           the targets
# The corpus grows in build-sanitize/fuzz/corpus/TARGET, seeded from the
# project's files (scenes/, tests/) and from the project's own writers; a
# crash is saved in build-sanitize/fuzz/artifacts/TARGET/ and the exit code
# is libFuzzer's (non-zero). Environment: SANITIZE_BUILD_DIR, JOBS (build
# jobs, default nproc), FUZZ_FLAGS (more libFuzzer flags, e.g. -jobs=2),
# NO_BUILD=1 (run what is built: several targets at once).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${SANITIZE_BUILD_DIR:-$root/build-sanitize}
jobs=${JOBS:-$(nproc)}

targets=(scene_prm scene_json state_file png vtu_surface gmsh_mesh checkpoint_record replay_events
  http_request)
# --all (CI): every target. gmsh_mesh forks a child per input (the mesh is
# read in a child process: libgmsh 4.8's reader crashes on malformed .msh
# files, docs/verification.md), slow and blind to coverage inside the child:
# it checks that no crash gets out.
ci_targets=("${targets[@]}")

usage() {
  sed -n '2,12p' "$0" | sed 's/^# \{0,1\}//'
}

# The project's files that seed each target (the targets add their own).
seeds_of() {
  case $1 in
    scene_prm) ls "$root"/scenes/*.prm "$root"/tests/cli/data/*.prm ;;
    scene_json) ls "$root"/tests/cli/data/{bad,duplicate_key,short,unknown_entry}.json ;;
    state_file) ls "$root"/tests/cli/data/*state*.json ;;
    png) ls "$root"/tests/cli/data/*.png
         find "$root"/tests/visual/baselines -name '*.png' -size -20k ;;
    gmsh_mesh) ls "$root"/tests/cli/data/*.msh ;;
    replay_events) ls "$root"/tests/cli/data/replay_*.json "$root"/tests/visual/replay_script.json ;;
    *) ;;
  esac
}

configure() {
  if [ ! -f "$build/CMakeCache.txt" ]; then
    cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=clang++ \
      -DHEARTLOOP_FUZZ=ON -DHEARTLOOP_BUILD_BENCHMARKS=OFF >&2
  fi
}

run_target() {
  local target=$1 seconds=$2
  local corpus=$build/fuzz/corpus/$target artifacts=$build/fuzz/artifacts/$target
  local log=$build/fuzz/logs/$target.log
  mkdir -p "$corpus" "$artifacts" "$(dirname "$log")"
  local seed
  for seed in $(seeds_of "$target"); do
    cp "$seed" "$corpus/"
  done
  # Writing seeds is not under test (MPI's leaks at exit are no finding).
  ASAN_OPTIONS=detect_leaks=0 OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 \
    HEARTLOOP_FUZZ_WRITE_SEEDS=$corpus "$build/tests/fuzz/fuzz_$target"
  echo "fuzz: $target for $seconds s ($(ls "$corpus" | wc -l) inputs in the corpus)" >&2
  # VTK has no frame pointers: its leak stacks (and so lsan.supp) need the
  # slow unwinder.
  local asan=detect_leaks=1 leaks=1
  [ "$target" = vtu_surface ] && asan=$asan:fast_unwind_on_malloc=0
  # OpenMPI's allocations at MPI_Init, many in plugins it has unloaded by
  # exit ("<unknown module>": no name for lsan.supp to match): no leak
  # checks for the one target that starts MPI.
  [ "$target" = gmsh_mesh ] && asan=detect_leaks=0 leaks=0
  # VTK 9.1 allocates the size a compressed block's header declares
  # (docs/verification.md: known, not ours): in fork mode its out-of-memory
  # reports are counted, not findings; crashes still are.
  # Fork mode ignores timeouts unless told not to: a hang stays a finding.
  local mode=""
  [ "$target" = vtu_surface ] && mode="-fork=1 -ignore_ooms=1 -ignore_timeouts=0"
  local status=0
  # -timeout: an input that takes 10 s is a hang; allocations above
  # -rss_limit_mb are findings (sizes read from a file and trusted).
  (cd "$build/fuzz" &&
    ASAN_OPTIONS=${ASAN_OPTIONS:-$asan} \
    UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    LSAN_OPTIONS=suppressions=$root/tests/fuzz/lsan.supp:print_suppressions=0 \
    OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 \
    "$build/tests/fuzz/fuzz_$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -detect_leaks=$leaks \
      -print_final_stats=1 -artifact_prefix="$artifacts/" $mode ${FUZZ_FLAGS:-} "$corpus" \
      >"$log" 2>&1) || status=$?
  # Fork mode exits with its last child's exit code, even an ignored one
  # (libFuzzer's FuzzerFork.cpp): a last job that ran out of memory (71)
  # is no finding; a finding is the child's log printed whole.
  if [ -n "$mode" ] && [ $status -eq 71 ] && ! grep -q 'INFO: log from the inner process' "$log"; then
    status=0
  fi
  # libFuzzer's last status line: executions, coverage (cov), features (ft).
  grep -E '^#[0-9]+' "$log" | tail -1 >&2 || true
  grep -E '^stat::number_of_executed_units' "$log" >&2 || true
  if [ $status -ne 0 ]; then
    echo "fuzz: $target FAILED (exit $status); the report:" >&2
    grep -E -A30 'ERROR: |runtime error|==[0-9]+==' "$log" | head -60 >&2 || tail -40 "$log" >&2
    echo "fuzz: the input is in $artifacts/, the whole log in $log" >&2
  fi
  return $status
}

case ${1:-} in
  --help|-h|"") usage; exit 0 ;;
  --list) printf '%s\n' "${targets[@]}"; exit 0 ;;
  --all)
    seconds=${2:?"usage: scripts/fuzz.sh --all SECONDS"}
    configure
    cmake --build "$build" -j "$jobs" --target "${ci_targets[@]/#/fuzz_}" >&2
    failed=()
    for target in "${ci_targets[@]}"; do
      run_target "$target" "$seconds" || failed+=("$target")
    done
    if [ ${#failed[@]} -gt 0 ]; then
      echo "fuzz: findings in ${failed[*]}" >&2
      exit 1
    fi
    ;;
  *)
    target=$1
    seconds=${2:?"usage: scripts/fuzz.sh TARGET SECONDS"}
    if ! printf '%s\n' "${targets[@]}" | grep -qx "$target"; then
      echo "fuzz: unknown target '$target' (scripts/fuzz.sh --list)" >&2
      exit 2
    fi
    if [ -z "${NO_BUILD:-}" ]; then
      configure
      cmake --build "$build" -j "$jobs" --target "fuzz_$target" >&2
    fi
    run_target "$target" "$seconds"
    ;;
esac
