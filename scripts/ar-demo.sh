#!/usr/bin/env bash
# make ar-demo: the paper's AR demo on the default desk. The object map comes from an
# orbit of views (`activemap map --views orbit`, which finds the cup); then `activemap ar` shows three toy tanks: one
# placed on the desk behind the red cup (partly hidden by it), one fixed in space above
# the cup, and one dropped onto the cup's rim that slides off and comes to rest on the
# desk. Writes ar.mp4 (or ar.avi), ar_sheet.png and run.json; set WINDOW=1 to watch it
# in a GLFW window too (needs a display, e.g. `xvfb-run make ar-demo`).
set -euo pipefail
BUILD=${1:-build}
OUT=${2:-runs/ar-demo}
SCENE=${SCENE:-assets/scenes/default.yaml}
MODEL=${MODEL:-assets/models/glb/tank/warfare_tank.glb}
BIN="$BUILD/bin/activemap"
window=()
if [ "${WINDOW:-0}" = 1 ]; then window=(--window); fi

"$BIN" map --scene "$SCENE" --views orbit --poses truth --out "$OUT/map"
# The red cup stands at (0.33, 0.12), 8 cm wide and 10 cm tall; the camera arcs around
# the tanks from the arm's side, so x > 0.37 is behind the cup.
"$BIN" ar --run "$OUT/map" --model "$MODEL" --size 0.12 \
  --place "0.415 0.16" --fixed "0.31 0.10 0.25" --drop "0.345 0.15 0.17" \
  --frames 150 --fps 30 "${window[@]}" --out "$OUT/ar.mp4"
echo
echo "ar-demo results in $OUT/: ar.mp4 (or ar.avi), ar_sheet.png (8 frames), run.json; the map in $OUT/map/"
echo "how it works: docs/ar.md"
