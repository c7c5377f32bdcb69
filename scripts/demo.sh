#!/usr/bin/env bash
# make demo: the whole mission on the default scene (`activemap session`, issue 16), and where
# the results are. First the closed exploration loop with the object-driven next-best view
# (the four init views, then NBV steps until every object is certain or the budget of 10
# steps is spent; the arm moves between views and the frames on the way are tracked and
# mapped, sensor and detector noise on, tracked poses; with leads, beyond SPEC 4: detections
# cut by the image border that started no object get views of their own, so the default
# desk's milk carton, which every init view cuts, is mapped) into OUT/explore/, as
# `activemap explore --strategy object --leads`. Then blocks-into-cup on that map: the arm
# puts the wooden block into the red cup while the map follows the block; two toy trucks
# (glTF) in the AR world: one stands on the block and rides along, one is dropped onto the
# arm, which knocks it away; the wrist camera looks at the placed block afterwards. Videos from the
# wrist and from an observer camera show the AR over the simulated frames, arm included.
set -euo pipefail
BUILD=${1:-build}
SCENE=${2:-assets/scenes/default.yaml}
OUT=${3:-runs/demo}
BIN="$BUILD/bin/activemap"
MODEL_A=${MODEL_A:-assets/models/glb/kenney/vehicle-truck-red.glb}
MODEL_B=${MODEL_B:-assets/models/glb/kenney/vehicle-truck-yellow.glb}
window=()
if [ "${WINDOW:-0}" = 1 ]; then window=(--window); fi

"$BIN" scene check "$SCENE"
"$BIN" session --scene "$SCENE" --task blocks-into-cup --model "$MODEL_A" --model "$MODEL_B" \
  "${window[@]}" --out "$OUT"
echo
echo "demo results in $OUT/:"
echo "  observer.mp4 wrist.mp4 (AR over the observer and the wrist camera, the arm drawn), observer_sheet.png wrist_sheet.png"
echo "  map_before.json map_after.json (+ .glb: the object map before and after the task), session.json, report.md, run.json"
echo "  explore/: map.json map.glb, overlay.png, metrics.json metrics.md (against the truth), report.md (top_view.png,"
echo "    entropy.png), views.json, trajectory.tum, run.json"
echo "formats: docs/formats.md; the mission: docs/session.md; the loop and the strategies: docs/explore.md"
