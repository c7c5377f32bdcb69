#!/usr/bin/env python3
"""Object-map accuracy and per-frame cost for make bench (issue: the object map).

Runs `activemap map` on the seven paper scenes with the four init views, sensor and
detector noise on, for seeds 1..3, with ground-truth and with tracked camera poses; then
writes the table between the <!-- bench:object_map --> markers of docs/results.md.
Usage: bench_map.py BUILD RESULTS_MD RUN_DIR
"""
import json
import os
import re
import statistics
import subprocess
import sys

SCENES = ["assets/scenes/paper/scene%d.yaml" % i for i in range(1, 8)]
SEEDS = [1, 2, 3]
POSES = ["truth", "tracked"]
STAGES = [("association", "median_frame_association"), ("isolation forest", "median_frame_isolation_forest"),
          ("initial pose (tight box, lines)", "median_frame_initial_pose"),
          ("optimisation (Ceres)", "median_frame_optimisation"), ("whole frame", "median_frame_total")]


def run(binary, scene, poses, seed, out):
    cmd = [binary, "-q", "map", "--scene", scene, "--views", "init", "--poses", poses, "--seed", str(seed),
           "--out", out]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    metrics = json.load(open(os.path.join(out, "metrics.json")))
    info = json.load(open(os.path.join(out, "run.json")))
    return metrics["mean"], info


def main():
    build, results_md, run_dir = sys.argv[1], sys.argv[2], sys.argv[3]
    binary = os.path.join(build, "bin", "activemap")
    rows = {}
    stage_ms = {p: {k: [] for _, k in STAGES} for p in POSES}
    pose_rms = []
    for poses in POSES:
        for seed in SEEDS:
            scene_means = []
            for scene in SCENES:
                name = os.path.splitext(os.path.basename(scene))[0]
                out = os.path.join(run_dir, "map_%s_%s_seed%d" % (name, poses, seed))
                print("bench: map %s, %s poses, seed %d" % (name, poses, seed), flush=True)
                mean, info = run(binary, scene, poses, seed, out)
                scene_means.append(mean)
                for _, k in STAGES:
                    stage_ms[poses][k].append(1e3 * info["timings_s"][k])
                if poses == "tracked":
                    pose_rms.append(info.get("results", {}).get("tracked_position_rms_m", float("nan")))
            rows[(poses, seed)] = {
                "iou3d": statistics.mean(m["iou3d"] for m in scene_means),
                "iou2d": statistics.mean(m["iou2d"] for m in scene_means),
                "cde_cm": statistics.mean(m["cde_cm"] for m in scene_means),
                "yae_deg": statistics.mean(m["yae_deg"] for m in scene_means),
                "missed": sum(m["missed"] for m in scene_means),
                "fp": sum(m.get("false_positives", 0) for m in scene_means),
            }
    lines = ["Seven paper scenes, the four `init` views, sensor and detector noise on; mean per scene, then "
             "over the scenes (SPEC 6; a true object with no estimate of its class within 10 cm is missed and "
             "scores 0). Command: `python3 scripts/bench_map.py build docs/results.md build/bench` "
             "(part of `make bench`).", "",
             "| poses | seed | 3D IoU | 2D IoU | CDE (cm) | YAE (deg) | missed (of 48) | false positives |",
             "|---|---|---|---|---|---|---|---|"]
    for poses in POSES:
        for seed in SEEDS:
            r = rows[(poses, seed)]
            lines.append("| %s | %d | %.3f | %.3f | %.2f | %.1f | %d | %d |" % (
                poses, seed, r["iou3d"], r["iou2d"], r["cde_cm"], r["yae_deg"], r["missed"], r["fp"]))
        avg = {k: statistics.mean(rows[(poses, s)][k] for s in SEEDS) for k in ("iou3d", "iou2d", "cde_cm", "yae_deg")}
        lines.append("| **%s, mean** | | **%.3f** | **%.3f** | **%.2f** | **%.1f** | | |" % (
            poses, avg["iou3d"], avg["iou2d"], avg["cde_cm"], avg["yae_deg"]))
    lines.append("| paper, init baseline | | 0.32 | | 2.34 | | | |")
    finite = [p for p in pose_rms if p == p]
    if finite:
        lines += ["", "Tracked camera positions at the mapped views: rms over the runs %.2f mm, worst run %.2f mm "
                  "off the truth." % (1e3 * statistics.mean(finite), 1e3 * max(finite))]
    lines += ["", "Per-frame cost of the mapper (ms per mapped frame: the median over the %d runs of each run's "
              "median; ground-truth poses, one thread):" % len(stage_ms["truth"][STAGES[0][1]]), "",
              "| stage | ours (ms) | paper (ms) |", "|---|---|---|"]
    paper = {"association": "about 8", "initial pose (tight box, lines)": "about 6.5 (parameterisation)"}
    for label, key in STAGES:
        lines.append("| %s | %.2f | %s |" % (label, statistics.median(stage_ms["truth"][key]), paper.get(label, "-")))
    body = "\n".join(lines) + "\n"
    text = open(results_md).read() if os.path.exists(results_md) else "# Results\n"
    begin, end = "<!-- bench:object_map -->", "<!-- /bench:object_map -->"
    block = begin + "\n" + body + end
    pattern = re.compile(re.escape(begin) + ".*?" + re.escape(end), re.S)
    if pattern.search(text):
        text = pattern.sub(lambda _m: block, text)
    else:
        text += "\n## The object map (init views)\n\n" + block + "\n"
    tmp = results_md + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, results_md)
    print(body)


if __name__ == "__main__":
    main()
