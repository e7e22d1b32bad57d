#!/usr/bin/env bash
# Builds the libFuzzer targets (test/fuzz/fuzz_<name>.cpp: the core with clang,
# AddressSanitizer and UndefinedBehaviorSanitizer, no catkin) in build_fuzz/ and runs
# each for SECONDS_PER_TARGET on a copy of its seed corpus test/fuzz/corpus/<name>/.
# Prints executions and findings per target; crash, leak and timeout inputs are kept
# in build_fuzz/findings/<name>/. Exits 1 when any target found something.
# Usage: scripts/fuzz.sh [SECONDS_PER_TARGET (default 600)] [TARGET...]
# FUZZ_SEED=N fixes libFuzzer's seed and FUZZ_RUNS=N stops each target after N inputs:
# together the same inputs on every run (CI: a run fails for a change, not for the luck of
# the draw; SECONDS_PER_TARGET still caps the time). Unset: a new seed, runs until the time.
set -euo pipefail
export PATH=/usr/bin:$PATH
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
SECONDS_PER_TARGET="${1:-600}"
shift || true
BUILD="$ROOT/build_fuzz"

if ! command -v clang++-14 > /dev/null || ! compgen -G "/usr/lib/llvm-14/lib/clang/*/lib/linux/libclang_rt.fuzzer-x86_64.a" > /dev/null; then
  if [ "$(id -u)" = 0 ]; then apt-get install -y clang-14 libclang-rt-14-dev; else sudo apt-get install -y clang-14 libclang-rt-14-dev; fi
fi
LAUNCHER=()
if command -v ccache > /dev/null; then
  # As in build.sh: paths relative to the checkout's parent, so sibling checkouts share the cache.
  export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$(dirname "$ROOT")}" CCACHE_NOHASHDIR=true
  LAUNCHER=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
mkdir -p "$BUILD"
CC=clang-14 CXX=clang++-14 cmake -S "$ROOT/test/fuzz" -B "$BUILD" "${LAUNCHER[@]}" > "$BUILD/configure.log" 2>&1 ||
  { cat "$BUILD/configure.log"; exit 1; }
TARGETS=("$@")
if [ ${#TARGETS[@]} -eq 0 ]; then
  nice -n 10 cmake --build "$BUILD" -j2 --target fuzz_all
  # Every target the build defines (fuzz_board_conversion only with the message headers).
  for source in "$ROOT"/test/fuzz/fuzz_*.cpp; do
    target="$(basename "$source" .cpp)"
    if [ -x "$BUILD/$target" ]; then TARGETS+=("$target"); else echo "fuzz: $target not built, skipped"; fi
  done
else
  nice -n 10 cmake --build "$BUILD" -j2 --target "${TARGETS[@]}"
fi

# Inputs go through files (the readers take paths): tmpfs keeps writes and fsyncs cheap.
[ -w /dev/shm ] && export TMPDIR=/dev/shm
status=0
printf '%-24s %12s %8s %s\n' target executions findings log
for target in "${TARGETS[@]}"; do
  name="${target#fuzz_}"
  corpus="$BUILD/corpus/$name" findings="$BUILD/findings/$name" log="$BUILD/$target.log"
  mkdir -p "$corpus" "$findings"
  cp -n "$ROOT/test/fuzz/corpus/$name"/* "$corpus"/ 2> /dev/null || true
  runs="${FUZZ_RUNS:--1}"
  # Each input at most 10 s (a hang is a finding), 2 GB of memory; one process.
  nice -n 10 "$BUILD/$target" -max_total_time="$SECONDS_PER_TARGET" -seed="${FUZZ_SEED:-0}" -runs="$runs" -timeout=10 -rss_limit_mb=2048 \
    -max_len=65536 -print_final_stats=1 -artifact_prefix="$findings/" "$corpus" > "$log" 2>&1 || true
  executions=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  found=$(find "$findings" -type f | wc -l)
  printf '%-24s %12s %8s %s\n' "$target" "${executions:-?}" "$found" "$log"
  if [ "$found" -gt 0 ] || [ -z "$executions" ]; then status=1; fi
done
exit $status
