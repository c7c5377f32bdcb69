#!/usr/bin/env bash
# make bench: runs every Google Benchmark binary (build/bin/bench_*) and writes their
# figures into docs/results.md (between the markers of each bench's section).
set -euo pipefail
BUILD=${1:-build}
OUT_DIR="$BUILD/bench"
mkdir -p "$OUT_DIR"
shopt -s nullglob
benches=("$BUILD"/bin/bench_*)
if [ ${#benches[@]} -eq 0 ]; then
  echo "bench: no benchmark binaries in $BUILD/bin" >&2
  exit 1
fi
for b in "${benches[@]}"; do
  name=$(basename "$b")
  echo "bench: running $name"
  "$b" --benchmark_out="$OUT_DIR/$name.json" --benchmark_out_format=json --benchmark_min_time=0.5
done
python3 scripts/bench_to_results.py docs/results.md "$OUT_DIR"/bench_*.json
echo "bench: wrote docs/results.md"
