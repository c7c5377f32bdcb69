#!/usr/bin/env bash
# make demo: runs the main job on the default scene and says where the results are: the
# closed exploration loop with the object-driven next-best view (`activemap explore
# --strategy object`): the four init views, then NBV steps until every object is certain
# or the budget of 10 steps is spent; the arm moves between views and the frames on the
# way are tracked and mapped (sensor and detector noise on, tracked poses). With --leads
# (beyond SPEC 4): detections cut by the image border that started no object get views
# of their own, so the default desk's milk carton, which every init view cuts, is mapped.
set -euo pipefail
BUILD=${1:-build}
SCENE=${2:-assets/scenes/default.yaml}
OUT=${3:-runs/demo}
BIN="$BUILD/bin/activemap"

"$BIN" scene check "$SCENE"
"$BIN" explore --scene "$SCENE" --strategy object --leads --out "$OUT/explore"
echo
echo "demo results in $OUT/explore/:"
echo "  map.json map.glb (the object map), overlay.png, metrics.json metrics.md (against the truth)"
echo "  report.md (top_view.png: true vs estimated objects and the camera path; entropy.png: entropy per step)"
echo "  views.json (each view with its utility and per-object features), trajectory.tum, run.json"
echo "formats: docs/formats.md; the loop and the strategies: docs/explore.md"
