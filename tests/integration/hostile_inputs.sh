#!/usr/bin/env bash
# The hostile-input run (issue 19, docs/reliability.md "Output folders and exit codes"): bad
# options, paths, FIFOs as inputs, existing and unwritable --out, empty / corrupt / truncated
# files, NaN fields and huge counts across every subcommand. Each case must
#   - exit with status 2 (bad input) within the timeout (no hang),
#   - print exactly one line on stderr, `activemap <command>: ...` (run with -q: no progress log),
#   - leave nothing behind: the scratch folder (inputs and --out) is the same before and after.
# Cases marked `parser` exercise the file parsers (slam/, hw/, render/ loaders) owned by
# another issue: their failures are listed as KNOWN and fail the run only with
# HOSTILE_STRICT=1.
# Usage: tests/integration/hostile_inputs.sh BINARY   (from the source root; ctest does that)
set -u
BIN=${1:?usage: hostile_inputs.sh ACTIVEMAP_BINARY}
TIMEOUT=${HOSTILE_TIMEOUT:-15}
T=$(mktemp -d /tmp/activemap_hostile.XXXXXX)
trap 'rm -rf "$T"' EXIT
IN=$T/in
mkdir -p "$IN"

# --- inputs -------------------------------------------------------------------------------
SCENE=assets/scenes/default.yaml
MODEL=assets/models/glb/kenney/vehicle-truck-red.glb
TUM_SHARED=../shared/data/rgbd/tum_fr1_xyz_37f
TUM=$IN/tum3  # its first three frames, without associations.txt (no warning)
K=(--intrinsics fr1)  # the folder name would say so too, with a warning
PCD=../shared/data/pointclouds/mOSD/test0.pcd
garbage() { yes '}{[:,"x\\ 3e999 nan' | head -c "$1"; }
: > "$IN/empty.yaml"; garbage 2000 > "$IN/garbage.yaml"; head -c 400 "$SCENE" > "$IN/trunc.yaml"
sed 's/size: \[0.6, 0.8\]/size: [.nan, 0.8]/' "$SCENE" > "$IN/nan.yaml"
sed 's/size: \[0.6, 0.8\]/size: [1e300, 0.8]/' "$SCENE" > "$IN/huge_desk.yaml"
{ sed '/^objects:/,$d' "$SCENE"; echo "objects:";
  for i in $(seq 1 3000); do echo "  - {name: o$i, class: box, shape: cuboid, position: [0.4, 0.0], size: [0.01, 0.01, 0.01]}"; done; } > "$IN/many_objects.yaml"
mkfifo "$IN/fifo"
mkdir -p "$TUM"; ln -s "$PWD/$TUM_SHARED/rgb" "$TUM/rgb"; ln -s "$PWD/$TUM_SHARED/depth" "$TUM/depth"
grep -v '^#' "$TUM_SHARED/rgb.txt" | head -n 3 > "$TUM/rgb.txt"; grep -v '^#' "$TUM_SHARED/depth.txt" | head -n 3 > "$TUM/depth.txt"
mkdir -p "$IN/dir"
echo hello > "$IN/file"
"$BIN" -q map --scene "$SCENE" --views init --no-noise --out "$IN/run" > /dev/null 2>&1 ||
  { echo "hostile_inputs: could not make the valid map the cases need"; exit 1; }
cp "$IN/run/map.json" "$IN/map.json"
: > "$IN/empty.json"; garbage 3000 > "$IN/garbage.json"; head -c 300 "$IN/map.json" > "$IN/trunc.json"
sed '0,/"centre": \[/s//"centre": [1e999, /' "$IN/map.json" > "$IN/inf.json"
: > "$IN/empty.glb"; garbage 3000 > "$IN/garbage.glb"; head -c 1000 "$MODEL" > "$IN/trunc.glb"
: > "$IN/empty.pcd"; garbage 3000 > "$IN/garbage.pcd"; head -c 700 "$PCD" > "$IN/trunc.pcd"
: > "$IN/empty.onnx"; garbage 3000 > "$IN/garbage.onnx"
: > "$IN/empty.bag"; garbage 3000 > "$IN/garbage.bag"; printf '#ROSBAG V2.0\n' > "$IN/header_only.bag"
garbage 500 > "$IN/gt_garbage.txt"
mkdir -p "$IN/tum_empty" "$IN/tum_garbage" "$IN/tum_missing" "$IN/det_garbage" "$IN/shards_garbage" "$IN/run_garbage"
garbage 500 > "$IN/tum_garbage/rgb.txt"; garbage 500 > "$IN/tum_garbage/depth.txt"
printf '1.0 rgb/none.png\n2.0 rgb/none2.png\n' > "$IN/tum_missing/rgb.txt"
printf '1.0 depth/none.png\n2.0 depth/none2.png\n' > "$IN/tum_missing/depth.txt"
for f in $(awk '{print $2}' "$TUM/rgb.txt"); do garbage 300 > "$IN/det_garbage/$(basename "${f%.png}").txt"; done
garbage 400 > "$IN/shards_garbage/shard-1-of-2.json"
garbage 400 > "$IN/run_garbage/run.json"; cp "$IN/map.json" "$IN/run_garbage/map.json"
printf 'exploration: {frame_spacing_m: .nan}\n' > "$IN/config_nan.yaml"
printf 'exploration: {steps: 99999999999}\n' > "$IN/config_huge.yaml"
printf 'scenes: %s\nseeds: -3\n' "$SCENE" > "$IN/bench_config_bad.yaml"
garbage 500 > "$IN/truth_garbage.yaml"

# The inputs must come out of the run unchanged (files by size and time, folders by name).
snapshot() { (cd "$IN" && find . \( -type f -printf '%p %s %T@\n' \) -o \( ! -type f -printf '%p %y\n' \) | sort | md5sum); }
INPUTS_BEFORE=$(snapshot)

# --- the cases: run JOBS at once, judged at the end -----------------------------------------
JOBS=${HOSTILE_JOBS:-4}
R=$(mktemp -d /tmp/activemap_hostile_results.XXXXXX)
trap 'rm -rf "$T" "$R"' EXIT
n=0
run_case() {  # n tag args...: the exit status, stderr and what it left behind, into $R/<n>.*
  local k=$1 O="$T/out$1"; shift 2
  local t0=$SECONDS
  timeout -k 2 "$TIMEOUT" "$BIN" -q "$@" > /dev/null 2> "$R/$k.err" < /dev/null
  echo $? > "$R/$k.rc"
  echo $((SECONDS - t0)) > "$R/$k.s"
  (cd "$T" && ls -d "out$k" "out$k".partial-* "out$k".old-* 2>/dev/null | tr '\n' ' ') > "$R/$k.left"
  rm -rf "$O" "$O".partial-* "$O".old-* 2>/dev/null
}
# bad [parser] ARGS...: @O@ in an argument is a fresh output path that must not appear.
bad() {
  local tag=-
  if [ "$1" = parser ]; then tag=parser; shift; fi
  n=$((n + 1))
  local O="$T/out$n" args=() a
  for a in "$@"; do args+=("${a//@O@/$O}"); done
  echo "$tag" > "$R/$n.tag"
  printf '%s ' "${args[@]//$T/\$T}" > "$R/$n.args"
  while [ "$(jobs -rp | wc -l)" -ge "$JOBS" ]; do wait -n; done
  run_case "$n" "$tag" "${args[@]}" &
}

S=(--scene "$SCENE")
# top level
bad no-such-command
bad --no-such-flag
bad render --no-such-option 1 "${S[@]}" --views init --out @O@
bad scene
bad scene frobnicate
bad scene check "$IN/fifo"
bad scene check "$IN/dir"
bad scene check /no/such/scene.yaml
# render: scene files
bad render --scene /no/such.yaml --views init --out @O@
bad render --scene "$IN/dir" --views init --out @O@
bad render --scene "$IN/fifo" --views init --out @O@
bad render --scene /dev/zero --views init --out @O@
bad render --scene "$IN/empty.yaml" --views init --out @O@
bad render --scene "$IN/garbage.yaml" --views init --out @O@
bad render --scene "$IN/trunc.yaml" --views init --out @O@
bad render --scene "$IN/nan.yaml" --views init --out @O@
bad parser render --scene "$IN/huge_desk.yaml" --views init --out @O@
bad parser render --scene "$IN/many_objects.yaml" --views init --out @O@
# render: options and --out
bad render "${S[@]}" --out @O@
bad render "${S[@]}" --camera "1 2 x" --out @O@
bad render "${S[@]}" --camera "nan 0 0.5 180 0 90" --out @O@
bad render "${S[@]}" --camera "0.4 0 0.6 180 0 90 7" --out @O@
bad render "${S[@]}" --look-at "0.3 0 0.5 0.3 0 0.5" --out @O@
bad render "${S[@]}" --look-at "inf 0 0.5 0.3 0 0" --out @O@
bad render "${S[@]}" --views bogus --out @O@
bad render "${S[@]}" --views init --seed -1 --out @O@
bad render "${S[@]}" --views init --seed 1.5 --out @O@
bad render "${S[@]}" --views init --seed 99999999999999999999999 --out @O@
bad render "${S[@]}" --views init --detector-model bogus --out @O@
bad render "${S[@]}" --views init --out "$IN/file"
bad render "${S[@]}" --views init --out /dev/null
bad render "${S[@]}" --views init --out "$IN/file/sub"
bad render "${S[@]}" --views init --out /proc/activemap-out
bad render "${S[@]}" --views init --out ""
bad render "${S[@]}" --views init --out /
# arm
bad arm --scene "$IN/fifo" --report
bad arm "${S[@]}"
bad arm "${S[@]}" --view "1 2"
bad arm "${S[@]}" --view "nan 0 0.4 0.45 0 0"
bad arm "${S[@]}" --view "5 5 5 6 6 0"
bad arm --scene "$IN/garbage.yaml" --report
# track
bad track --out @O@
bad track --tum /no/such/folder --out @O@
bad track --tum "$IN/file" --out @O@
bad track --tum "$IN/fifo" --out @O@
bad track --tum "$IN/tum_empty" --out @O@
bad track --tum "$IN/tum_garbage" --out @O@
bad track --tum "$IN/tum_missing" --out @O@
bad track --tum "$TUM" "${K[@]}" --stride 0 --out @O@
bad track --tum "$TUM" "${K[@]}" --stride -3 --out @O@
bad track --tum "$TUM" "${K[@]}" --stride 1e9 --out @O@
bad track --tum "$TUM" "${K[@]}" --stride 99999999999999999999 --out @O@
bad track --tum "$TUM" "${K[@]}" --max-frames -1 --out @O@
bad track --tum "$TUM" "${K[@]}" --seed -1 --out @O@
bad track --tum "$TUM" --intrinsics fr9 --out @O@
bad track --tum "$TUM" --intrinsics "nan,525,319.5,239.5" --out @O@
bad track --tum "$TUM" --intrinsics "-525,525,319.5,239.5" --out @O@
bad track --tum "$TUM" "${K[@]}" --poses bogus --out @O@
bad track --tum "$TUM" "${K[@]}" --out "$IN/file"
bad track --tum "$TUM" "${K[@]}" --out /proc/activemap-out
bad track "${S[@]}" --out @O@
bad track "${S[@]}" --path bogus --out @O@
bad track "${S[@]}" --path orbit --frames 0 --out @O@
bad track "${S[@]}" --path orbit --frames 1e12 --out @O@
bad track "${S[@]}" --path orbit --frames 99999999 --out @O@
bad track --live --out @O@  # no OpenNI2 camera on a test machine
bad track --live 7 --intrinsics "1,2" --out @O@
bad track --bag "$IN/fifo" --out @O@
bad parser track --bag "$IN/empty.bag" --out @O@
bad parser track --bag "$IN/garbage.bag" --out @O@
bad parser track --bag "$IN/header_only.bag" --out @O@
bad track --bag "$IN/garbage.bag" --rolling-shutter nan --out @O@
bad track --bag "$IN/garbage.bag" --rolling-shutter 5 --out @O@
bad track --bag "$IN/garbage.bag" --groundtruth "$IN/fifo" --out @O@
bad track --tum "$TUM" "${K[@]}" --groundtruth "$IN/gt_garbage.txt" --out @O@
# map
bad map --scene "$IN/fifo" --out @O@
bad map --scene "$IN/empty.yaml" --out @O@
bad map "${S[@]}" --views bogus --out @O@
bad map "${S[@]}" --map-every 0 --out @O@
bad map "${S[@]}" --map-every nan --out @O@
bad map "${S[@]}" --seed -5 --out @O@
bad map "${S[@]}" --poses bogus --out @O@
bad map "${S[@]}" --out "$IN/file"
bad map --live --detector onnx --out @O@
bad map --tum "$TUM" "${K[@]}" --stride 0 --detections "$IN/det_garbage" --out @O@
bad map --tum "$TUM" "${K[@]}" --max-frames -2 --detections "$IN/det_garbage" --out @O@
bad map --tum "$TUM" "${K[@]}" --detections "$IN/fifo" --out @O@
bad map --tum "$TUM" "${K[@]}" --detector /no/such.onnx --out @O@
bad parser map --tum "$TUM" "${K[@]}" --detector "$IN/empty.onnx" --out @O@
bad parser map --tum "$TUM" "${K[@]}" --detector "$IN/garbage.onnx" --out @O@
bad parser map --tum "$TUM" "${K[@]}" --detections "$IN/det_garbage" --out @O@
bad map --tum "$TUM" "${K[@]}" --detections "$IN/dir" --truth "$IN/fifo" --out @O@
bad parser map --tum "$TUM" "${K[@]}" --detections "$IN/dir" --truth "$IN/truth_garbage.yaml" --out @O@
# fit-clouds
bad fit-clouds --pcd /no/such.pcd --out @O@
bad fit-clouds --pcd "$IN/fifo" --out @O@
bad fit-clouds --pcd "$IN/dir" --out @O@
bad parser fit-clouds --pcd "$IN/empty.pcd" --out @O@
bad parser fit-clouds --pcd "$IN/garbage.pcd" --out @O@
bad parser fit-clouds --pcd "$IN/trunc.pcd" --out @O@
bad fit-clouds --pcd "$PCD" --seed -1 --out @O@
bad fit-clouds --pcd "$PCD" --out "$IN/file"
# explore
bad explore --out @O@
bad explore "${S[@]}" --frame-spacing nan --out @O@
bad explore "${S[@]}" --frame-spacing 0 --out @O@
bad explore "${S[@]}" --frame-spacing -0.1 --out @O@
bad explore "${S[@]}" --frame-spacing inf --out @O@
bad explore "${S[@]}" --survey nan --out @O@
bad explore "${S[@]}" --survey -1 --out @O@
bad explore "${S[@]}" --seed -1 --out @O@
bad explore "${S[@]}" --steps -1 --out @O@
bad explore "${S[@]}" --steps 100000 --out @O@
bad explore "${S[@]}" --travel-scale nan --out @O@
bad explore "${S[@]}" --collision-margin -1 --out @O@
bad explore "${S[@]}" --strategy bogus --out @O@
bad explore "${S[@]}" --detector-model bogus --out @O@
bad explore "${S[@]}" --out "$IN/file"
bad explore --scene "$IN/fifo" --out @O@
bad explore --scene "$IN/trunc.yaml" --out @O@
bad explore --config "$IN/fifo" --out @O@
bad explore --config "$IN/empty.yaml" --out @O@
bad explore --config "$IN/garbage.yaml" --out @O@
bad explore "${S[@]}" --config "$IN/config_nan.yaml" --out @O@
bad explore "${S[@]}" --config "$IN/config_huge.yaml" --out @O@
# bench
bad bench --out @O@
bad bench --scenes /no/such --out @O@
bad bench --scenes "$IN/fifo" --out @O@
bad bench --scenes "$IN/dir" --out @O@
bad bench --scenes "$SCENE" --seeds 0 --out @O@
bad bench --scenes "$SCENE" --seeds -1 --out @O@
bad bench --scenes "$SCENE" --jobs 0 --out @O@
bad bench --scenes "$SCENE" --jobs 100000 --out @O@
bad bench --scenes "$SCENE" --steps -1 --out @O@
bad bench --scenes "$SCENE" --survey nan --out @O@
bad bench --scenes "$SCENE" --strategies bogus --out @O@
bad bench --scenes "$SCENE" --shard 0/4 --out @O@
bad bench --scenes "$SCENE" --shard 5/4 --out @O@
bad bench --scenes "$SCENE" --shard x --out @O@
bad bench --scenes "$SCENE" --out "$IN/file"
bad bench --config "$IN/garbage.yaml" --out @O@
bad bench --config "$IN/bench_config_bad.yaml" --out @O@
# detector-stats
bad detector-stats --scenes "$IN/fifo" --out @O@
bad detector-stats --scenes "$SCENE" --views bogus --out @O@
bad detector-stats --scenes "$SCENE" --views-per-scene -1 --out @O@
bad detector-stats --scenes "$SCENE" --seed -1 --out @O@
bad detector-stats --scenes "$SCENE" --classes "garbage" --out @O@
bad detector-stats --scenes "$SCENE"
bad detector-stats --scenes "$SCENE" --out "$IN/file"
# bench-merge
bad bench-merge --out @O@
bad bench-merge --out @O@ /no/such/shard
bad bench-merge --out @O@ "$IN/dir"
bad bench-merge --out @O@ "$IN/fifo"
bad bench-merge --out @O@ "$IN/shards_garbage"
bad bench-merge --out "$IN/file" "$IN/shards_garbage"
# grasp
bad grasp --scene "$IN/fifo" --map "$IN/map.json" --out @O@
bad grasp "${S[@]}" --out @O@
bad grasp "${S[@]}" --map "$IN/fifo" --out @O@
bad grasp "${S[@]}" --map "$IN/empty.json" --out @O@
bad grasp "${S[@]}" --map "$IN/garbage.json" --out @O@
bad grasp "${S[@]}" --map "$IN/trunc.json" --out @O@
bad parser grasp "${S[@]}" --map "$IN/inf.json" --out @O@
bad grasp "${S[@]}" --map "$IN/map.json" --trials 0 --out @O@
bad grasp "${S[@]}" --map "$IN/map.json" --trials 1000000000 --out @O@
bad grasp "${S[@]}" --map "$IN/map.json" --force nan --out @O@
bad grasp "${S[@]}" --map "$IN/map.json" --force -1 --out @O@
bad grasp "${S[@]}" --map "$IN/map.json" --seed -1 --out @O@
bad grasp "${S[@]}" --explore bogus --out @O@
bad grasp "${S[@]}" --map "$IN/map.json" --out "$IN/file"
# place
bad place "${S[@]}" --task bogus --map "$IN/map.json" --out @O@
bad place "${S[@]}" --task sort-cups --map "$IN/garbage.json" --out @O@
bad place "${S[@]}" --task sort-cups --map "$IN/map.json" --force inf --out @O@
bad place "${S[@]}" --task sort-cups --map "$IN/map.json" --fps 0 --out @O@
bad place "${S[@]}" --task sort-cups --map "$IN/map.json" --seed -1 --out @O@
bad place "${S[@]}" --task sort-cups --map "$IN/map.json" --out "$IN/file"
# session
bad session --model /no/such.glb --out @O@
bad session --model "$IN/fifo" --out @O@
bad parser session --model "$IN/empty.glb" --out @O@
bad parser session --model "$IN/garbage.glb" --out @O@
bad session --model "$MODEL" --size 0 --out @O@
bad session --model "$MODEL" --size nan --out @O@
bad session --model "$MODEL" --density -1 --out @O@
bad session --model "$MODEL" --steps -1 --out @O@
bad session --model "$MODEL" --fps nan --out @O@
bad session --model "$MODEL" --task bogus --out @O@
bad session --model "$MODEL" --drop "1 2" --out @O@
bad session --model "$MODEL" --drop "nan 0 0.3" --out @O@
bad session --model "$MODEL" --seed -1 --out @O@
bad session --model "$MODEL" --scene "$IN/fifo" --out @O@
bad session --model "$MODEL" --out "$IN/file"
# ar
A=(--scene "$SCENE" --map "$IN/map.json" --model "$MODEL")
bad ar "${A[@]}" --out @O@/ar.mp4
bad ar "${A[@]}" --drop "0.35 0.15 0.2" --model /no/such.glb --out @O@/ar.mp4
bad ar --scene "$SCENE" --map "$IN/map.json" --model "$IN/fifo" --drop "0.35 0.15 0.2" --out @O@/ar.mp4
bad parser ar --scene "$SCENE" --map "$IN/map.json" --model "$IN/empty.glb" --drop "0.35 0.15 0.2" --out @O@/ar.mp4
bad parser ar --scene "$SCENE" --map "$IN/map.json" --model "$IN/garbage.glb" --drop "0.35 0.15 0.2" --out @O@/ar.mp4
bad parser ar --scene "$SCENE" --map "$IN/map.json" --model "$IN/trunc.glb" --drop "0.35 0.15 0.2" --out @O@/ar.mp4
bad ar --run /no/such/run --model "$MODEL" --drop "0.35 0.15 0.2" --out @O@/ar.mp4
bad ar --run "$IN/file" --model "$MODEL" --drop "0.35 0.15 0.2" --out @O@/ar.mp4
bad ar --run "$IN/run_garbage" --model "$MODEL" --drop "0.35 0.15 0.2" --out @O@/ar.mp4
bad ar --scene "$SCENE" --map "$IN/garbage.json" --model "$MODEL" --drop "0.35 0.15 0.2" --out @O@/ar.mp4
bad ar "${A[@]}" --drop "x y z" --out @O@/ar.mp4
bad ar "${A[@]}" --drop "nan 0.15 0.2" --out @O@/ar.mp4
bad ar "${A[@]}" --place "0.3" --out @O@/ar.mp4
bad ar "${A[@]}" --drop "0.35 0.15 0.2" --size nan --out @O@/ar.mp4
bad ar "${A[@]}" --drop "0.35 0.15 0.2" --yaw inf --out @O@/ar.mp4
bad ar "${A[@]}" --drop "0.35 0.15 0.2" --density 0 --out @O@/ar.mp4
bad ar "${A[@]}" --drop "0.35 0.15 0.2" --frames 0 --out @O@/ar.mp4
bad ar "${A[@]}" --drop "0.35 0.15 0.2" --frames 1000000000 --out @O@/ar.mp4
bad ar "${A[@]}" --drop "0.35 0.15 0.2" --fps 0 --out @O@/ar.mp4
bad ar "${A[@]}" --drop "0.35 0.15 0.2" --path bogus --out @O@/ar.mp4
bad ar "${A[@]}" --drop "0.35 0.15 0.2" --occlusion bogus --out @O@/ar.mp4
bad ar "${A[@]}" --drop "0.35 0.15 0.2" --seed -1 --out @O@/ar.mp4
bad ar "${A[@]}" --place-on-table "320 240" --out @O@/ar.mp4
bad ar "${A[@]}" --drop "0.35 0.15 0.2" --out /proc/activemap-out/ar.mp4
bad ar "${A[@]}" --drop "0.35 0.15 0.2" --out "$IN/file/ar.mp4"
bad ar "${A[@]}" --drop "0.35 0.15 0.2" --out /dev/null
bad ar --tum /no/such --model "$MODEL" --drop-on-table "320 240 0.1" --out @O@/ar.mp4
bad ar --tum "$TUM" "${K[@]}" --model "$MODEL" --stride 0 --drop-on-table "320 240 0.1" --out @O@/ar.mp4
bad ar --tum "$TUM" "${K[@]}" --model "$MODEL" --drop-on-table "320 nan 0.1" --out @O@/ar.mp4
bad ar --tum "$TUM" "${K[@]}" --model "$MODEL" --drop-on-table "99999 240 0.1" --map "$IN/map.json" --out @O@/ar.mp4

wait
failed=0; known=0; FAILS=""; KNOWN=""
for k in $(seq 1 "$n"); do
  rc=$(cat "$R/$k.rc"); lines=$(wc -l < "$R/$k.err"); first=$(head -n 1 "$R/$k.err"); left=$(cat "$R/$k.left")
  why=""
  if [ "$rc" -eq 124 ] || [ "$rc" -eq 137 ]; then why="hung (killed after ${TIMEOUT} s)"
  elif [ "$rc" -ne 2 ]; then why="exit status $rc, not 2"
  elif [ "$lines" -ne 1 ]; then why="$lines lines on stderr, not 1"
  elif [[ "$first" != activemap* ]]; then why="stderr does not start with 'activemap'"
  elif [ -n "$left" ]; then why="left behind: $left"
  fi
  [ -z "$why" ] && continue
  line="  case $k: activemap -q $(cat "$R/$k.args"): $why${first:+ -- ${first//$T/\$T}}"
  if [ "$(cat "$R/$k.tag")" = parser ]; then known=$((known + 1)); KNOWN+="$line"$'\n'
  else failed=$((failed + 1)); FAILS+="$line"$'\n'; fi
done
slow=$(for k in $(seq 1 "$n"); do echo "$(cat "$R/$k.s") s: case $k"; done | sort -rn | head -5 | tr '\n' ';')
echo "hostile_inputs: the slowest cases: $slow"
if [ "$(snapshot)" != "$INPUTS_BEFORE" ]; then failed=$((failed + 1)); FAILS+="  the input files changed"$'\n'; fi
stray=$(cd "$T" && ls -A | grep -v '^in$' | tr '\n' ' ')
if [ -n "$stray" ]; then failed=$((failed + 1)); FAILS+="  left in the scratch folder: $stray"$'\n'; fi
echo "hostile_inputs: $n cases, $failed failed, $known known (parser cases of another issue)"
[ -n "$KNOWN" ] && printf 'KNOWN:\n%s' "$KNOWN"
[ -n "$FAILS" ] && printf 'FAILED:\n%s' "$FAILS"
if [ "$failed" -gt 0 ]; then exit 1; fi
if [ "${HOSTILE_STRICT:-0}" = 1 ] && [ "$known" -gt 0 ]; then exit 1; fi
exit 0
