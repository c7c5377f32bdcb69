#!/bin/bash
# Grasp acceptance (issue 8): maps of the seven paper scenes from explore --strategy object and
# init (seed 1; built once into $MAPS, ~1-2 min each), then activemap grasp with --trials
# $TRIALS on each; prints the markdown table of docs/results.md ("Grasping").
# Usage: scripts/grasp_acceptance.sh [BINARY] [TRIALS] [MAPS] [RUNS]
set -euo pipefail
BIN=${1:-build/bin/activemap}
TRIALS=${2:-3}
MAPS=${3:-/tmp/grasp_maps}
RUNS=${4:-/tmp/grasp_runs}
cd "$(dirname "$0")/.."
for strat in object init; do
  for s in assets/scenes/paper/*.yaml; do
    n=$(basename "$s" .yaml)
    if [ ! -f "$MAPS/$strat/$n/map.json" ]; then
      echo "explore $n ($strat)" >&2
      "$BIN" -q explore --scene "$s" --strategy $strat --seed 1 --out "$MAPS/$strat/$n" >/dev/null
    fi
    echo "grasp $n ($strat)" >&2
    "$BIN" -q grasp --scene "$s" --map "$MAPS/$strat/$n/map.json" --trials "$TRIALS" --out "$RUNS/$strat/$n" >/dev/null
  done
done
python3 - "$RUNS" "$TRIALS" <<'PY'
import json, sys, collections
runs, trials = sys.argv[1], sys.argv[2]
print(f"| scene | objects (fit) | object map: all | object map: fitting | init map: all | init map: fitting |")
print("|---|---|---|---|---|---|")
tot = {s: [0, 0, 0, 0] for s in ("object", "init")}
reasons = {s: collections.Counter() for s in ("object", "init")}
for i in range(1, 8):
    row = [f"scene{i}"]
    for s in ("object", "init"):
        j = json.load(open(f"{runs}/{s}/scene{i}/grasp.json"))
        if s == "object":
            fit = sum(1 for o in j["objects"] if o["fits_gripper"])
            row.append(f"{len(j['objects'])} ({fit})")
        row.append(f"{100*j['success_rate']:.0f} % ({j['successes']}/{j['attempts']})")
        row.append(f"{100*j['success_rate_fitting']:.0f} % ({j['successes_fitting']}/{j['attempts_fitting']})")
        t = tot[s]
        t[0] += j["successes"]; t[1] += j["attempts"]; t[2] += j["successes_fitting"]; t[3] += j["attempts_fitting"]
        for o in j["objects"]:
            if not o["fits_gripper"]:
                continue
            for r in o["reasons"]:
                w = r["reason"]
                k = ("planner: " + w.split(" (best")[0].split(":")[1].split(",")[0].strip().split(" ", 1)[1]) if w.startswith("no feasible") else w.split(":")[0].split(" (")[0]
                reasons[s][k] += r["count"]
    print("| " + " | ".join(row) + " |")
o, n = tot["object"], tot["init"]
print(f"| **all** | | **{100*o[0]/o[1]:.1f} %** ({o[0]}/{o[1]}) | **{100*o[2]/o[3]:.1f} %** ({o[2]}/{o[3]}) | "
      f"**{100*n[0]/n[1]:.1f} %** ({n[0]}/{n[1]}) | **{100*n[2]/n[3]:.1f} %** ({n[2]}/{n[3]}) |")
print()
for s in ("object", "init"):
    print(f"Failures of fitting objects, {s} map ({trials} trials): " +
          "; ".join(f"{k} {v}" for k, v in reasons[s].most_common()))
    print()
PY
