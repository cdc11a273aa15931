#!/usr/bin/python3
"""Plots the results.csv that `lucent bench` writes (docs/ACCURACY.md, "Benchmark sweeps").

usage: scripts/plot_bench.py RESULTS.csv [-o DIR] [--metric hdrflip|flip|relmse|smape|...] [--json results.json]

Writes into DIR (default: plots/ next to the CSV), each only when the CSV has what it needs:
  error_vs_time.png        the metric against total GPU time per scene and resolution, the Pareto front (no other
                           point is both faster and more accurate) joined and each front point labelled by the
                           swept settings that differ from the scene's point 0 (the sweep's first point)
  time_vs_voxel_resolution.png, time_vs_screen_resolution.png, time_vs_light_count.png,
  memory_vs_voxel_resolution.png
                           one line per group of points that agree on everything else that was swept
The title names the GPU from results.json next to the CSV (or --json). Needs Debian's python3-matplotlib
(scripts/deps.sh), hence /usr/bin/python3 rather than whichever python3 is first on PATH.
"""
import argparse
import csv
import json
import math
import os
import sys

FIXED = ["scene", "width", "height", "point", "settings_hash"]


def number(text):
    try:
        value = float(text)
    except (TypeError, ValueError):
        return None
    return value if math.isfinite(value) else None


def load(path):
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        header = reader.fieldnames or []
        rows = list(reader)
    missing = [c for c in FIXED + ["total_ms"] if c not in header]
    if missing:
        sys.exit(f"plot_bench: {path}: not a lucent bench CSV (missing columns {', '.join(missing)})")
    swept = header[len(FIXED):header.index("total_ms")]
    return header, swept, rows


def gpu_name(json_path):
    try:
        with open(json_path) as f:
            gpu = json.load(f).get("gpu", {})
        return gpu.get("renderer", "unknown GPU"), gpu.get("version", "")
    except (OSError, ValueError):
        return "unknown GPU", ""


def group_key(row):
    return (row["scene"], row["width"], row["height"])


def baselines(rows):
    """Per scene and resolution, the row of the sweep's first point (the defaults in the shipped sweeps)."""
    base = {}
    for row in rows:
        key = group_key(row)
        if key not in base or int(row["point"]) < int(base[key]["point"]):
            base[key] = row
    return base


def label(row, base, swept):
    differing = [f"{k}={row[k]}" for k in swept if row[k] != base[k]]
    return ", ".join(differing) if differing else "base"


def pareto(points):
    """points: (time, error, row); returns the front sorted by time: each is more accurate than every faster one."""
    front, best = [], math.inf
    for t, e, row in sorted(points, key=lambda p: (p[0], p[1])):
        if e < best:
            front.append((t, e, row))
            best = e
    return front


def plot_error_vs_time(plt, rows, swept, metric, title, out):
    base = baselines(rows)
    groups = {}
    for row in rows:
        t, e = number(row["total_ms"]), number(row.get(metric))
        if t is not None and e is not None:
            groups.setdefault(group_key(row), []).append((t, e, row))
    groups = {k: v for k, v in groups.items() if v}
    if not groups:
        print(f"plot_bench: no {metric} values (no references in the sweep?): skipping error_vs_time.png")
        return
    n = len(groups)
    cols = min(n, 2)
    rows_n = (n + cols - 1) // cols
    fig, axes = plt.subplots(rows_n, cols, figsize=(8 * cols, 6 * rows_n), squeeze=False)
    for ax, (key, points) in zip(axes.flat, sorted(groups.items())):
        ax.scatter([p[0] for p in points], [p[1] for p in points], s=18, color="0.6", label="sweep points")
        front = pareto(points)
        ax.plot([p[0] for p in front], [p[1] for p in front], "o-", color="tab:red", label="Pareto front")
        for t, e, row in front:
            ax.annotate(label(row, base[key], swept), (t, e), textcoords="offset points", xytext=(5, 5), fontsize=7)
        ax.set_xlabel("total GPU time (ms)")
        ax.set_ylabel(metric)
        ax.set_title(f"{key[0]} {key[1]}x{key[2]}")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    for ax in list(axes.flat)[n:]:
        ax.axis("off")
    fig.suptitle(f"{metric} vs GPU time: {title}")
    fig.tight_layout()
    path = os.path.join(out, "error_vs_time.png")
    fig.savefig(path, dpi=120)
    plt.close(fig)
    print(f"wrote {path}")


def plot_vs(plt, rows, swept, x_of, x_name, y_column, y_name, title, out, name, log_x=False, log_y=False,
            vary=()):
    """One line per group of rows that agree on scene, resolution and every swept key outside `vary`."""
    if y_column not in rows[0]:
        print(f"plot_bench: no {y_column} column: skipping {name}")
        return
    xs = {x_of(row) for row in rows} - {None}
    if len(xs) < 2:
        print(f"plot_bench: {x_name} does not vary: skipping {name}")
        return
    others = [k for k in swept if k not in vary]
    groups = {}
    for row in rows:
        x, y = x_of(row), number(row.get(y_column))
        if x is None or y is None:
            continue
        resolution = () if "screen" in x_name else (f"{row['width']}x{row['height']}",)
        key = (row["scene"],) + resolution + tuple(f"{k}={row[k]}" for k in others)
        groups.setdefault(key, []).append((x, y))
    lines = {k: sorted(v) for k, v in groups.items() if len({x for x, _ in v}) >= 2}
    if not lines:
        print(f"plot_bench: no group of points varies {x_name} alone: skipping {name}")
        return
    fig, ax = plt.subplots(figsize=(10, 6.5))
    for key, points in sorted(lines.items()):
        ax.plot([p[0] for p in points], [p[1] for p in points], "o-", label=" ".join(key), markersize=4)
    if log_x:
        ax.set_xscale("log", base=2)
    if log_y:
        ax.set_yscale("log")
    ax.set_xlabel(x_name)
    ax.set_ylabel(y_name)
    ax.grid(True, alpha=0.3, which="both")
    ax.legend(fontsize=6 if len(lines) > 8 else 8)
    ax.set_title(f"{y_name} vs {x_name}: {title}")
    fig.tight_layout()
    path = os.path.join(out, name)
    fig.savefig(path, dpi=120)
    plt.close(fig)
    print(f"wrote {path}")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("csv")
    parser.add_argument("-o", "--output", help="output directory (default: plots/ next to the CSV)")
    parser.add_argument("--metric", default="hdrflip", help="error column for error_vs_time.png (default hdrflip)")
    parser.add_argument("--json", help="results.json naming the GPU (default: next to the CSV)")
    args = parser.parse_args()
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        sys.exit("plot_bench: needs matplotlib (apt-get install python3-matplotlib, or scripts/deps.sh)")
    if not os.path.exists(args.csv):
        sys.exit(f"plot_bench: {args.csv}: no such file")
    header, swept, rows = load(args.csv)
    if not rows:
        sys.exit(f"plot_bench: {args.csv}: no rows")
    here = os.path.dirname(os.path.abspath(args.csv))
    gpu, version = gpu_name(args.json or os.path.join(here, "results.json"))
    title = gpu + (f" ({version})" if version else "")
    out = args.output or os.path.join(here, "plots")
    os.makedirs(out, exist_ok=True)

    if args.metric not in header:
        print(f"plot_bench: no {args.metric} column: skipping error_vs_time.png")
    else:
        plot_error_vs_time(plt, rows, swept, args.metric, title, out)

    def column(name):
        return (lambda row: number(row[name])) if name in header else (lambda row: None)

    voxel = column("voxel.resolution")
    plot_vs(plt, rows, swept, voxel, "voxel resolution", "total_ms", "total GPU time (ms)", title, out,
            "time_vs_voxel_resolution.png", log_x=True, vary=("voxel.resolution",))
    plot_vs(plt, rows, swept, lambda r: (number(r["width"]) or 0) * (number(r["height"]) or 0) / 1e6 or None,
            "screen resolution (megapixels)", "total_ms", "total GPU time (ms)", title, out,
            "time_vs_screen_resolution.png")
    plot_vs(plt, rows, swept, column("lights.randomCount"), "light count (lights.randomCount)", "total_ms",
            "total GPU time (ms)", title, out, "time_vs_light_count.png", log_x=True, log_y=True,
            vary=("lights.randomCount", "lights.listCapacity"))
    plot_vs(plt, rows, swept, voxel, "voxel resolution", "memory_mib", "GPU memory (MiB)", title, out,
            "memory_vs_voxel_resolution.png", log_x=True, log_y=True, vary=("voxel.resolution",))


if __name__ == "__main__":
    main()
