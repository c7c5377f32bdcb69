#!/usr/bin/env bash
# The exploration bench on a Slurm cluster (docs/explore.md, "The bench on many machines"):
# one array task per shard runs `activemap bench --shard K/N` into a folder every node sees,
# and a job that waits for the whole array merges the shards into table.csv / table.md.
#
#   N=8  # the number of shards
#   jid=$(sbatch --parsable --array=1-$N scripts/bench-slurm.sh --scenes assets/scenes/paper --seeds 3 --out /shared/runs/bench)
#   sbatch --dependency=afterok:$jid --export=ALL,BENCH_MERGE=1 scripts/bench-slurm.sh --out /shared/runs/bench
#
# Run from the repository root on a shared filesystem (sbatch keeps the submission folder).
# The arguments are bench's (all but --shard, which comes from the array); the merge job
# takes only --out. ACTIVEMAP (default build/bin/activemap) names the binary; each task uses
# the CPUs Slurm gave it (--jobs $SLURM_CPUS_PER_TASK, default 1: add --cpus-per-task=C).
#SBATCH --job-name=activemap-bench
#SBATCH --output=bench-%A_%a.out
set -euo pipefail

ACTIVEMAP="${ACTIVEMAP:-build/bin/activemap}"

if [ "${BENCH_MERGE:-0}" = 1 ]; then
  out=""
  while [ $# -gt 0 ]; do
    case "$1" in
      --out) out="$2"; shift 2 ;;
      --out=*) out="${1#--out=}"; shift ;;
      *) shift ;;
    esac
  done
  if [ -z "$out" ]; then
    echo "bench-slurm.sh: the merge needs --out DIR (the shards' folder)" >&2
    exit 2
  fi
  # Every shard wrote runs/ and its shard-K-of-N.json into the one folder.
  exec "$ACTIVEMAP" bench-merge --out "$out" "$out"
fi

if [ -z "${SLURM_ARRAY_TASK_ID:-}" ] || [ -z "${SLURM_ARRAY_TASK_COUNT:-}" ]; then
  echo "bench-slurm.sh: submit it as a job array (sbatch --array=1-N scripts/bench-slurm.sh ...)" >&2
  exit 2
fi
if [ "${SLURM_ARRAY_TASK_MIN:-1}" != 1 ] || [ "${SLURM_ARRAY_TASK_MAX:-$SLURM_ARRAY_TASK_COUNT}" != "$SLURM_ARRAY_TASK_COUNT" ]; then
  echo "bench-slurm.sh: the array must be 1-N without gaps (--array=1-N), got ${SLURM_ARRAY_TASK_MIN:-?}-${SLURM_ARRAY_TASK_MAX:-?} of $SLURM_ARRAY_TASK_COUNT" >&2
  exit 2
fi
jobs=(--jobs "${SLURM_CPUS_PER_TASK:-1}")
for a in "$@"; do
  case "$a" in --jobs|--jobs=*) jobs=() ;; esac  # the caller's --jobs wins
done
exec "$ACTIVEMAP" -q bench "$@" "${jobs[@]}" --shard "$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT"
