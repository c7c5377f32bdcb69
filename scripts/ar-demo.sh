#!/usr/bin/env bash
# make ar-demo: the paper's AR demo on the default desk. The object map comes from an
# orbit of views (`activemap map --views orbit`, which finds the cup); then `activemap ar` shows three toy tanks: one
# placed on the desk behind the red cup (partly hidden by it), one fixed in space above
# the cup, and one dropped onto the cup's rim that slides off and comes to rest on the
# desk. Writes ar.mp4 (or ar.avi), ar_sheet.png and run.json; set WINDOW=1 to watch it
# in a GLFW window too (needs a display, e.g. `xvfb-run make ar-demo`). Then the same over
# the recorded TUM frames (runs/ar-demo/tum/).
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

# The same over recorded frames: TUM fr1_xyz (37 real frames of a desk, 640x480). The map
# is built from these frames (tracked poses, FastestDet); gravity is minus the fitted table's
# normal. Pixels of the first frame (rgb/1305031102.175304.png): (342, 300) is the table just
# right of and behind the white cup, which hides the left part of the tank dropped there
# from 8 cm; (500, 318) is the table behind the keyboard, where a second tank stands.
TUM=${TUM:-../shared/data/rgbd/tum_fr1_xyz_37f}
if [ -d "$TUM" ]; then
  "$BIN" ar --tum "$TUM" --model "$MODEL" --size 0.1 --yaw 90 \
    --drop-on-table "342 300 0.08" --place-on-table "500 318" "${window[@]}" --out "$OUT/tum/ar.mp4"
else
  echo "ar-demo: $TUM not found; the recorded-frames demo is left out"
fi
echo
echo "ar-demo results in $OUT/: ar.mp4 (or ar.avi), ar_sheet.png (8 frames), run.json; the map in $OUT/map/"
echo "  recorded frames: $OUT/tum/ar.mp4, ar_sheet.png, ar_frames.csv, ar_map.json, run.json"
echo "how it works: docs/ar.md"
