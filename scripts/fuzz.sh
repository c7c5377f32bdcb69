#!/usr/bin/env bash
# Runs each libFuzzer target for a bounded time (make fuzz; docs/reliability.md).
#   scripts/fuzz.sh BUILD_DIR SECONDS TARGET...
# Seeds: tests/fuzz/corpus/<target>/ (read only); new inputs: BUILD_DIR/corpus/<target>/;
# crashes, leaks, timeouts and out-of-memory inputs: BUILD_DIR/findings/<target>/.
# Exit status 1 when any target found something (its findings listed at the end).
set -u
build=$1 seconds=$2
shift 2
root=$(cd "$(dirname "$0")/.." && pwd)
status=0
for t in "$@"; do
  exe="$build/bin/fuzz_$t"
  if [ ! -x "$exe" ]; then echo "fuzz: $exe missing (build the fuzz_all target)" >&2; exit 2; fi
  mkdir -p "$build/corpus/$t" "$build/findings/$t"
  echo "== fuzz_$t: $seconds s"
  # rss 2 GiB and 10 s per input: more is a finding (a file must not make a reader allocate
  # gigabytes or spin).
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
    "$exe" -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 -max_len=1048576 \
    -artifact_prefix="$build/findings/$t/" -print_final_stats=1 \
    "$build/corpus/$t" "$root/tests/fuzz/corpus/$t" > "$build/findings/$t.log" 2>&1
  rc=$?
  tail -n 12 "$build/findings/$t.log" | grep -E "stat::|ERROR|SUMMARY|Done" || true
  if [ $rc -ne 0 ] || [ -n "$(ls -A "$build/findings/$t")" ]; then
    echo "fuzz_$t: FINDINGS in $build/findings/$t/ (log $build/findings/$t.log)"
    status=1
  fi
done
exit $status
