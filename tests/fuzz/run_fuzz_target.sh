#!/usr/bin/env bash
# run_fuzz_target.sh BINARY SEED_DIR WORK_DIR SECONDS [libFuzzer flags...]
# Fuzzes BINARY (a tests/fuzz/clang fuzz_<target>) for SECONDS over a fresh copy of SEED_DIR in
# WORK_DIR/corpus; what it finds goes to WORK_DIR/artifacts (crash-*, timeout-*, oom-*), scratch
# files to WORK_DIR/tmp. SEED_DIR is only read. Exits non-zero when libFuzzer found a crash.
# ctest runs it as fuzz_short_<target>; tests/fuzz/README.md has the longer runs. On a failure
# the artifacts are printed (base64, first 64 KiB) so that the test log keeps them.
set -euo pipefail
if [ $# -lt 4 ]; then
  echo "usage: $0 BINARY SEED_DIR WORK_DIR SECONDS [libFuzzer flags...]" >&2
  exit 2
fi
binary=$1 seeds=$2 work=$3 seconds=$4
shift 4
rm -rf "$work"
mkdir -p "$work/corpus" "$work/artifacts" "$work/tmp"
cp "$seeds"/* "$work/corpus/"
export TMPDIR="$work/tmp"
# A UBSan finding is a crash; symbolized stacks when llvm-symbolizer is there.
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export ASAN_OPTIONS=${ASAN_OPTIONS:-abort_on_error=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$(dirname "${BASH_SOURCE[0]}")/lsan_suppressions.txt}
status=0
"$binary" -max_total_time="$seconds" -timeout=20 -rss_limit_mb=2048 -print_final_stats=1 \
  -artifact_prefix="$work/artifacts/" "$@" "$work/corpus" || status=$?
if [ "$status" -ne 0 ]; then
  # The next run wipes WORK_DIR: put what was found into the log (ctest keeps it).
  for artifact in "$work"/artifacts/*; do
    [ -e "$artifact" ] || continue
    echo "run_fuzz_target: artifact $artifact ($(wc -c <"$artifact") bytes), base64:"
    base64 "$artifact" | head -c 65536
    echo
  done
fi
exit "$status"
