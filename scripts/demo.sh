#!/usr/bin/env bash
# make demo: runs the main job on the default scene and says where the results are.
# Until the explore pipeline lands, the main job is the `init` view set: the four top
# views over the desk corners, rendered with sensor and detector noise.
set -euo pipefail
BUILD=${1:-build}
SCENE=${2:-assets/scenes/default.yaml}
OUT=${3:-runs/demo}
BIN="$BUILD/bin/activemap"

"$BIN" scene check "$SCENE"
"$BIN" render --scene "$SCENE" --views init --out "$OUT"
echo
echo "demo results in $OUT/:"
for d in "$OUT"/view_*; do
  echo "  $d/ rgb.png depth.png ids.png detections.txt gt.json ($(wc -l < "$d/detections.txt") detections)"
done
echo "  $OUT/run.json (command line, seed, git revision, timings)"
echo "formats: docs/formats.md"
