#!/usr/bin/env bash
# make bench: runs every Google Benchmark binary (build/bin/bench_*) and writes their
# figures into docs/results.md (between the markers of each bench's section).
set -euo pipefail
BUILD=${1:-build}
OUT_DIR="$BUILD/bench"
mkdir -p "$OUT_DIR"
# Bench-only packages (Open3D for the tracking peer); a failure only skips the peer.
# The peer is EXCLUDE_FROM_ALL (make test never compiles Open3D code): built here, explicitly.
if ./scripts/install-bench-deps.sh; then
  cmake "$BUILD" > /dev/null
  if cmake --build "$BUILD" --target help | grep -q peer_open3d_odometry; then
    cmake --build "$BUILD" --target peer_open3d_odometry ||
      echo "bench: the Open3D peer did not build; the tracking peer table is not updated" >&2
  fi
else
  echo "bench: could not install the bench packages; the Open3D peer is skipped" >&2
fi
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
# The tracking peer (Open3D RGB-D odometry) on the same TUM frames, when it was built
# (needs libopen3d-dev: scripts/install-bench-deps.sh).
rm -f "$OUT_DIR"/peer_*.json
if [ -x "$BUILD/bin/peer_open3d_odometry" ]; then
  for seq in "tum_fr1_xyz_37f 1" "tum_fr1_xyz_37f 3" "tum_fr1_xyz_37f 6" "tum_fr1_desk_9f 1"; do
    set -- $seq
    dir="../shared/data/rgbd/$1"
    [ -d "$dir" ] || continue
    echo "bench: Open3D peer on $1 every $2"
    OMP_NUM_THREADS=1 "$BUILD/bin/peer_open3d_odometry" "$dir" fr1 "$2" "$OUT_DIR/peer_${1}_$2.json"
  done
else
  echo "bench: no $BUILD/bin/peer_open3d_odometry (Open3D not installed): tracking peer table not updated"
fi
python3 scripts/bench_to_results.py docs/results.md "$OUT_DIR"/bench_*.json "$OUT_DIR"/peer_*.json
# Object-map accuracy on the seven paper scenes (init views; truth and tracked poses).
python3 scripts/bench_map.py "$BUILD" docs/results.md "$OUT_DIR/map_runs"
echo "bench: wrote docs/results.md"
