#!/usr/bin/env python3
"""Markdown tables for docs/BENCHMARKS.md from the results file that `lucent bench --append` writes.

  python3 scripts/bench_tables.py bench/results.jsonl --sweep NAME [--commit C ...] [--passes "a,b,..."]
                                  [--card SUBSTRING] [--import DIR/results.json --commit C]

One table per sweep: a row per point (scene, size, the swept settings), a column per pass (median ms over the
measured frames; every pass that ran in any point unless --passes names them), the sum of the medians and the
memory (MiB); the metrics when the sweep has references. With several --commit, the rows of each commit follow
one another (the same point twice: before and after). Without --commit, the latest commit in the file for that
sweep. The header line names the card, the driver and the commit, as every figure must.

--import appends the points of a results.json (written by a `lucent bench` without --append, e.g. an older binary)
to the results file as lines, stamped with the --commit given.
"""
import argparse
import json
import sys


def load(path):
    lines = []
    with open(path) as f:
        for number, text in enumerate(f, 1):
            text = text.strip()
            if not text:
                continue
            try:
                lines.append(json.loads(text))
            except json.JSONDecodeError as e:
                sys.exit(f"{path}:{number}: not a JSON line ({e})")
    return lines


def import_results(results_json, results_file, commit):
    document = json.load(open(results_json))
    with open(results_file, "a") as out:
        for p in document["points"]:
            line = {
                "commit": commit, "date": document.get("date"), "sweep": document["name"],
                "sweep_file": document.get("sweep"), "card": document["gpu"]["renderer"],
                "driver": document["gpu"]["version"], "scene": p.get("scene_path", p["scene"]),
                "width": p["width"], "height": p["height"], "point": p["point"], "swept": p["swept"],
                "passes": {q["name"]: {"median_ms": q["median_ms"], "min_ms": q["min_ms"], "max_ms": q["max_ms"],
                                       "frames": q["frames"]} for q in p["passes"]},
                "total_ms": p["total_ms"], "memory_mib": p["memory_mib"],
                "memory": {m["resource"]: m["mib"] for m in p["memory"]}, "metrics": p.get("metrics"),
                "metrics_one_bounce": p.get("metrics_one_bounce"), "settings_hash": p["settings_hash"],
                "settings": p["settings"]}
            out.write(json.dumps(line) + "\n")
    print(f"appended {len(document['points'])} point(s) of {results_json} to {results_file} as {commit}")


def fmt(value, digits=3):
    return "" if value is None else f"{value:.{digits}f}"


def table(lines, sweep, commits, passes, card):
    rows = [l for l in lines if l.get("sweep") == sweep and (not card or card in l.get("card", ""))]
    if not rows:
        sys.exit(f"no results for sweep '{sweep}'" + (f" on a card matching '{card}'" if card else ""))
    if not commits:
        commits = [rows[-1]["commit"]]
    rows = [l for l in rows if l["commit"] in commits]
    if not rows:
        sys.exit(f"no results for sweep '{sweep}' at commit(s) {', '.join(commits)}")
    # The latest line of each (commit, --set, scene, size, point): a rerun replaces what it measured again.
    latest = {}
    for l in rows:
        latest[(l["commit"], " ".join(l.get("set", [])), l["scene"], l["width"], l["height"], l["point"])] = l
    rows = sorted(latest.values(), key=lambda l: (l["scene"], l["width"] * l["height"], l["point"],
                                                  commits.index(l["commit"]), " ".join(l.get("set", []))))
    extra = any(l.get("set") for l in rows)
    swept = []
    for l in rows:
        for key in l["swept"]:
            if key not in swept:
                swept.append(key)
    if passes is None:
        passes = []
        for l in rows:
            for name in l["passes"]:
                if name not in passes:
                    passes.append(name)
    metrics = any(l.get("metrics") for l in rows)
    cards = sorted({(l["card"], l["driver"]) for l in rows})
    print(f"Sweep `{sweep}`: " + "; ".join(f"{c} (OpenGL {d})" for c, d in cards) + ", commit " +
          ", ".join(f"`{c}`" for c in commits) + ". Medians of the measured frames, ms; memory in MiB.\n")
    header = (["scene", "size"] + (["commit"] if len(commits) > 1 else []) + (["--set"] if extra else []) + swept +
              passes + ["sum", "MiB"])
    fixed = 2 + (len(commits) > 1) + bool(extra) + len(swept)
    if metrics:
        header += ["HDR-FLIP", "relMSE", "bias"]
    print("| " + " | ".join(header) + " |")
    print("|" + "|".join(" --- " if i < fixed else " ---: " for i in range(len(header))) + "|")
    for l in rows:
        cells = [l["scene"].split("/")[-1], f"{l['width']}x{l['height']}"]
        if len(commits) > 1:
            cells.append(l["commit"])
        if extra:
            cells.append(" ".join(l.get("set", [])))
        cells += [str(l["swept"].get(k, "")) for k in swept]
        cells += [fmt(l["passes"][p]["median_ms"]) if p in l["passes"] else "-" for p in passes]
        cells += [f"**{fmt(l['total_ms'])}**", fmt(l["memory_mib"], 1)]
        if metrics:
            m = l.get("metrics") or {}
            cells += [fmt(m.get("hdrflip")), fmt(m.get("relmse")), fmt(m.get("bias"))]
        print("| " + " | ".join(cells) + " |")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("results", help="the results file (JSON lines), e.g. bench/results.jsonl")
    parser.add_argument("--sweep", help="the sweep's name (its \"name\", or the file's stem)")
    parser.add_argument("--commit", action="append", default=[], help="commit(s) to show (default: the latest)")
    parser.add_argument("--passes", help="comma-separated pass names to show, in order")
    parser.add_argument("--card", help="only lines whose card contains this text")
    parser.add_argument("--import", dest="import_json", help="append a results.json's points (needs --commit)")
    args = parser.parse_args()
    if args.import_json:
        if len(args.commit) != 1:
            sys.exit("--import needs exactly one --commit")
        import_results(args.import_json, args.results, args.commit[0])
        return
    if not args.sweep:
        sys.exit("--sweep NAME is required (or --import)")
    passes = [p.strip() for p in args.passes.split(",")] if args.passes else None
    table(load(args.results), args.sweep, args.commit, passes, args.card)


if __name__ == "__main__":
    main()
