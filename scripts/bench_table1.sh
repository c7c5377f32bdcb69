#!/usr/bin/env bash
# The paper's Table 1 for docs/results.md (issue 17, item 5): `activemap bench` on each scene
# set (assets/scenes/paper, assets/scenes/household; a missing folder is skipped with a
# message), then each bench's table1.md (the Table-1 rows, the paired statistics, the
# degraded objects: app/bench_table1.hpp) between the <!-- bench:table1 --> and
# <!-- /bench:table1 --> markers of docs/results.md (the rest of the file is kept).
#
# Usage: scripts/bench_table1.sh [--build DIR] [--out DIR] [--results FILE] [--seeds N] [--jobs N]
#          [--steps N] [--strategies LIST] [--sets "paper household"] [-- EXTRA BENCH FLAGS]
# (a set is a folder of assets/scenes, or a path to a folder of scene files)
# e.g.   scripts/bench_table1.sh --seeds 5 --jobs 2 -- --leads
# The full bench (2 sets, 4 strategies, 5 seeds) takes about 45 minutes on 2 cores.
set -euo pipefail
BUILD=build OUT=runs/bench_table1 RESULTS=docs/results.md SEEDS=5 JOBS=2 STEPS="" STRATEGIES=init,random,coverage,object
SETS="paper household"
EXTRA=()
usage() { sed -n '2,12p' "$0" >&2; exit 2; }
while [ $# -gt 0 ]; do
  case "$1" in
    --build) BUILD=$2; shift 2 ;;
    --out) OUT=$2; shift 2 ;;
    --results) RESULTS=$2; shift 2 ;;
    --seeds) SEEDS=$2; shift 2 ;;
    --jobs) JOBS=$2; shift 2 ;;
    --steps) STEPS=$2; shift 2 ;;
    --strategies) STRATEGIES=$2; shift 2 ;;
    --sets) SETS=$2; shift 2 ;;
    --) shift; EXTRA=("$@"); break ;;
    *) echo "bench_table1: unknown argument '$1'" >&2; usage ;;
  esac
done
BIN="$BUILD/bin/activemap"
[ -x "$BIN" ] || { echo "bench_table1: no $BIN (build the activemap target first)" >&2; exit 2; }
[ -f "$RESULTS" ] || { echo "bench_table1: no $RESULTS" >&2; exit 2; }
mkdir -p "$OUT"
BODY="$OUT/table1_section.md"
REV=$(git describe --always --dirty --abbrev=12 2>/dev/null || echo unknown)
{
  echo "Written by \`scripts/bench_table1.sh --seeds $SEEDS --jobs $JOBS${STEPS:+ --steps $STEPS} --strategies $STRATEGIES${EXTRA[*]:+ -- ${EXTRA[*]}}\`"
  echo "at $REV on $(date -u '+%Y-%m-%d %H:%M') UTC ($(nproc) CPUs)."
  echo
} > "$BODY"
done_sets=0
for entry in $SETS; do
  # A name is a folder of assets/scenes; a path (with a /) is that folder, named by its last part.
  case "$entry" in */*) dir=${entry%/}; set=$(basename "$dir") ;; *) dir="assets/scenes/$entry"; set=$entry ;; esac
  if [ ! -d "$dir" ]; then
    echo "bench_table1: no $dir: the $set set is skipped" >&2
    echo "(No $dir in this checkout: the $set set was skipped.)" >> "$BODY"
    echo >> "$BODY"
    continue
  fi
  args=(bench --scenes "$dir" --strategies "$STRATEGIES" --seeds "$SEEDS" --jobs "$JOBS" --out "$OUT/$set")
  [ -n "$STEPS" ] && args+=(--steps "$STEPS")
  [ ${#EXTRA[@]} -gt 0 ] && args+=("${EXTRA[@]}")
  echo "bench_table1: $BIN ${args[*]}" >&2
  t0=$(date +%s)
  "$BIN" -q "${args[@]}"
  t1=$(date +%s)
  # The plots stay in the bench folder but the summary, copied beside the docs' other images.
  grep -v '^!\[' "$OUT/$set/table1.md" | sed 's/^## Table 1/### Table 1/' >> "$BODY"
  echo >> "$BODY"
  if [ -f "$OUT/$set/history_summary.png" ]; then
    mkdir -p "$(dirname "$RESULTS")/images"
    cp "$OUT/$set/history_summary.png" "$(dirname "$RESULTS")/images/table1_${set}_history.png"
    echo "![$set: mean 3D IoU against the keyframes that observed the object](images/table1_${set}_history.png)" >> "$BODY"
    echo >> "$BODY"
  fi
  echo "The $set bench: $((t1 - t0)) s wall; its tables and per-scene plots: \`$OUT/$set/table.md\`." >> "$BODY"
  echo >> "$BODY"
  done_sets=$((done_sets + 1))
done
[ "$done_sets" -gt 0 ] || { echo "bench_table1: no scene set was found (looked for: $SETS)" >&2; exit 1; }
python3 - "$RESULTS" "$BODY" <<'PY'
import os, re, sys
results, body = sys.argv[1], open(sys.argv[2]).read()
text = open(results).read()
begin, end = "<!-- bench:table1 -->", "<!-- /bench:table1 -->"
block = begin + "\n" + body + end
pattern = re.compile(re.escape(begin) + ".*?" + re.escape(end), re.S)
if pattern.search(text):
    text = pattern.sub(lambda _m: block, text)
else:
    text += "\n## Table 1 (issue 17)\n\n" + block + "\n"
tmp = results + ".tmp"
with open(tmp, "w") as f:
    f.write(text)
os.replace(tmp, results)
PY
echo "bench_table1: wrote the table1 section of $RESULTS" >&2
