#!/usr/bin/env bash
# make demo: runs the main job on the default scene and says where the results are.
# Until the explore pipeline lands, the main job is the object map from the `init` view
# set (the four top views over the desk quarters, sensor and detector noise on, poses
# from the tracker with the arm's prior), beside the rendered views themselves.
set -euo pipefail
BUILD=${1:-build}
SCENE=${2:-assets/scenes/default.yaml}
OUT=${3:-runs/demo}
BIN="$BUILD/bin/activemap"

"$BIN" scene check "$SCENE"
"$BIN" render --scene "$SCENE" --views init --out "$OUT/views"
"$BIN" map --scene "$SCENE" --views init --poses tracked --out "$OUT/map"
echo
echo "demo results in $OUT/:"
echo "  $OUT/map/ map.json map.glb (the object map), overlay.png, metrics.json metrics.md (against the truth)"
for d in "$OUT"/views/view_*; do
  echo "  $d/ rgb.png depth.png ids.png detections.txt gt.json ($(wc -l < "$d/detections.txt") detections)"
done
echo "  $OUT/views/run.json, $OUT/map/run.json (command line, seed, git revision, timings)"
echo "formats: docs/formats.md"
