#!/usr/bin/env python3
"""Writes Google Benchmark JSON results into docs/results.md.

Each benchmark binary bench_NAME gets a section between
<!-- bench:NAME --> and <!-- /bench:NAME --> markers; the rest of the file is kept.
Counters that end in "_per_s" (or the items_per_second rate) are shown as rates.
"""
import json
import os
import re
import sys


def table(data):
    ctx = data.get("context", {})
    lines = [
        "Measured %s on %s (%d CPUs); rate = 1 / wall-clock time per iteration." % (
            ctx.get("date", "?"), ctx.get("host_name", "?"), ctx.get("num_cpus", 0)),
        "",
        "| benchmark | time per iteration | rate | counters |",
        "|---|---|---|---|",
    ]
    for b in data.get("benchmarks", []):
        if b.get("run_type") == "aggregate":
            continue
        unit = b.get("time_unit", "ns")
        scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}[unit]
        t = b.get("real_time", 0.0) * scale
        rate = "%.1f /s" % (1.0 / t) if t > 0 else "-"
        skip = {"name", "run_name", "run_type", "repetitions", "repetition_index", "threads",
                "iterations", "real_time", "cpu_time", "time_unit", "items_per_second",
                "family_index", "per_family_instance_index", "label"}
        counters = ", ".join("%s %.4g" % (k, v) for k, v in b.items()
                             if k not in skip and isinstance(v, (int, float)))
        label = b.get("label", "")
        if label:
            counters = (label + "; " + counters) if counters else label
        lines.append("| %s | %.3f ms | %s | %s |" % (b["name"], t * 1e3, rate, counters or "-"))
    return "\n".join(lines) + "\n"


def peer_table(ours, peers):
    """Side-by-side tracking table: bench_tracking's BM_TrackTum runs against peer_*.json."""
    by_key, plain, vs = {}, {}, {}
    for b in ours.get("benchmarks", []):
        m = re.match(r"BM_TrackVsPlainTum/(\w+)/(\d+)", b.get("name", ""))
        if m and b.get("run_type") != "aggregate":
            vs[("tum_%s" % m.group(1), int(m.group(2)))] = b
        m = re.match(r"BM_TrackTum/(\w+)/(\d+)", b.get("name", ""))
        if m and b.get("run_type") != "aggregate":
            by_key[("tum_%s" % m.group(1), int(m.group(2)))] = b
        m = re.match(r"BM_PlainFrameToFrameTum/(\w+)/(\d+)", b.get("name", ""))
        if m and b.get("run_type") != "aggregate":
            plain[("tum_%s" % m.group(1), int(m.group(2)))] = b
    lines = [
        "Same frames, same reader, intrinsics (fr1) and ATE code (SE(3) alignment); ms/frame is the",
        "median per-frame time on one thread (ours: tracking without the local BA, reported apart;",
        "wall clock, and the tracking thread's CPU time, which a machine loaded by other work inflates less).",
        "",
        "Plain frame to frame: ORB + PnP-RANSAC between consecutive frames and nothing else",
        "(tests/bench/plain_frame_to_frame.hpp), the floor the tracking issue names. ours / plain:",
        "BM_TrackVsPlainTum, both timed in the same process on the same frames, mean CPU ms per frame",
        "(ORB extraction included on both, our local BA excluded).",
        "",
        "| sequence | frames | ours ATE (cm) | Open3D ATE (cm) | plain frame-to-frame ATE (cm) | ours ms/frame | ours CPU ms/frame | Open3D ms/frame | ours / plain time | our local BA ms/keyframe |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for p in sorted(peers, key=lambda p: (p["sequence"], p["stride"])):
        seq = os.path.basename(p["sequence"].rstrip("/"))
        key = (seq.replace("_37f", "").replace("_9f", ""), p["stride"])
        b = by_key.get(key, {})
        fmt = lambda v, f="%.3f": (f % v) if isinstance(v, (int, float)) else "-"
        lines.append("| %s every %d | %d | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            seq, p["stride"], p["frames"], fmt(b.get("ate_cm")), fmt(p["ate_rmse_m"] * 100),
            fmt(plain.get(key, {}).get("ate_cm")),
            fmt(b.get("track_ms"), "%.1f"), fmt(b.get("track_cpu_ms"), "%.1f"), fmt(p["ms_per_frame_median"], "%.1f"),
            fmt(vs.get(key, {}).get("ratio_to_plain"), "%.2f"), fmt(b.get("ba_ms"), "%.1f")))
    return "\n".join(lines) + "\n"


def replace_section(text, name, body):
    begin, end = "<!-- bench:%s -->" % name, "<!-- /bench:%s -->" % name
    block = begin + "\n" + body + end
    pattern = re.compile(re.escape(begin) + ".*?" + re.escape(end), re.S)
    if pattern.search(text):
        return pattern.sub(lambda _m: block, text)
    return text + "\n## Benchmark: %s\n\n%s\n" % (name, block)


def main():
    results_md = sys.argv[1]
    text = open(results_md).read() if os.path.exists(results_md) else "# Results\n"
    peers = [json.load(open(p)) for p in sys.argv[2:] if os.path.basename(p).startswith("peer_")]
    tracking = [p for p in sys.argv[2:] if os.path.basename(p) == "bench_tracking.json"]
    if peers and tracking:
        text = replace_section(text, "tracking_peer", peer_table(json.load(open(tracking[0])), peers))
    for path in sys.argv[2:]:
        if os.path.basename(path).startswith("peer_"):
            continue
        name = os.path.basename(path)[:-len(".json")]
        name = name[len("bench_"):] if name.startswith("bench_") else name
        with open(path) as f:
            body = table(json.load(f))
        begin, end = "<!-- bench:%s -->" % name, "<!-- /bench:%s -->" % name
        block = begin + "\n" + body + end
        pattern = re.compile(re.escape(begin) + ".*?" + re.escape(end), re.S)
        if pattern.search(text):
            text = pattern.sub(lambda _m: block, text)
        else:
            text += "\n## Benchmark: %s\n\n%s\n" % (name, block)
    tmp = results_md + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, results_md)


if __name__ == "__main__":
    main()
