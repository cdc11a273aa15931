#!/usr/bin/env python3
"""Markdown tables of a many-lights sweep (bench/lights_sweep.json run by `lucent bench`) for docs/BENCHMARKS.md.

  python3 scripts/lights_table.py DIR/results.json [MORE/results.json ...]

Several results files (one card) merge into one table, a later file's point replacing an earlier one's.

One table per screen resolution: a row per light count (and range), a column per path, each cell the medians of the
passes that cull and shade (ms): deferred lighting for the one-pass paths; light grid cells + light assignment /
deferred lighting or forward shading for the grid paths. Then the grid's memory per point (MiB): the list pool and
the cells, headers, scan and large-light buffers.
"""
import json
import sys

PATHS = [
    ("brute force (deferred)", lambda s: s["lights"]["culling"] == "brute-force" and s["render"]["shading"] == "deferred"),
    ("brute force (forward)", lambda s: s["lights"]["culling"] == "brute-force" and s["render"]["shading"] == "forward"),
    ("tiled deferred", lambda s: s["lights"]["culling"] == "tiled" and s["render"]["shading"] == "deferred"
     and not s["lights"]["depthMask"]),
    ("tiled + 2.5D", lambda s: s["lights"]["culling"] == "tiled" and s["render"]["shading"] == "deferred"
     and s["lights"]["depthMask"]),
    ("Forward+", lambda s: s["lights"]["culling"] == "tiled" and s["render"]["shading"] == "forward"),
    ("clustered deferred", lambda s: s["lights"]["culling"] == "clustered" and s["render"]["shading"] == "deferred"),
    ("clustered forward", lambda s: s["lights"]["culling"] == "clustered" and s["render"]["shading"] == "forward"),
]


def passes(point):
    return {p["name"]: p["median_ms"] for p in point["passes"]}


def cell(point):
    t = passes(point)
    if "light assignment" in t:
        cull = t.get("light grid cells", 0.0) + t["light assignment"]
        shade = t.get("deferred lighting", t.get("forward shading", 0.0))
        return f"{cull:.3f} / {shade:.3f}"
    return f"{t.get('deferred lighting', t.get('forward shading', float('nan'))):.3f}"


def memory(point):
    m = {e["resource"]: e["mib"] for e in point["memory"]}
    pool = sum(v for k, v in m.items() if k.startswith("light grid lists"))
    cells = sum(v for k, v in m.items() if k.startswith("light grid") and not k.startswith("light grid lists"))
    return pool, cells


def main():
    points = []
    for path in sys.argv[1:]:
        data = json.load(open(path))
        gpu = data["gpu"]
        print(f"{path}: {gpu.get('renderer', gpu)} | {gpu.get('version', '')}\n")
        for p in data["points"]:
            # Frames the GPU lost (a reset: run 8's brute force at 1,048,576 lights timed 1.8e12 ms, then zeros;
            # the engine now fails there instead) are not results.
            if any(x["median_ms"] <= 0.0 or x["median_ms"] > 1e7 for x in p["passes"]):
                print(f"{path}: point {p['point']} ({p['width']}x{p['height']}) dropped: the GPU lost its frames",
                      file=sys.stderr)
                continue
            points.append(p)
    for size in sorted({(p["width"], p["height"]) for p in points}):
        rows = {}
        mem = {}
        for p in points:
            if (p["width"], p["height"]) != size:
                continue
            s = p["settings"]
            key = (s["lights"]["randomCount"], s["lights"]["randomRange"])
            for name, test in PATHS:
                if test(s):
                    rows.setdefault(key, {})[name] = cell(p)
                    if name in ("Forward+", "clustered deferred"):
                        mem.setdefault(key, {})[name] = memory(p)
        print(f"{size[0]}x{size[1]}, ms (grid paths: cells + assignment / shading)\n")
        print("| lights | range (m) | " + " | ".join(n for n, _ in PATHS) + " |")
        print("| ---: | ---: |" + " ---: |" * len(PATHS))
        for key in sorted(rows):
            r = rows[key]
            print(f"| {key[0]:,} | {key[1]:g} | " + " | ".join(r.get(n, "—") for n, _ in PATHS) + " |")
        print("\nlight grid memory, MiB (pool + cells, headers, scan, large lights)\n")
        print("| lights | range (m) | tiles (Forward+) | clusters |")
        print("| ---: | ---: | ---: | ---: |")
        for key in sorted(mem):
            m = mem[key]
            f = m.get("Forward+")
            c = m.get("clustered deferred")
            fmt = lambda v: f"{v[0]:.1f} + {v[1]:.1f}" if v else "—"
            print(f"| {key[0]:,} | {key[1]:g} | {fmt(f)} | {fmt(c)} |")
        print()


if __name__ == "__main__":
    main()
