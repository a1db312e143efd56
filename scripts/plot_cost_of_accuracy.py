#!/usr/bin/python3
"""Plots what accuracy costs (docs/accuracy.md): WYSIWYP pick time and deviation from a
fine reference, and the DVR frame time, against the sample distance.

Usage: scripts/plot_cost_of_accuracy.py SWEEP.json DVR.json [OUTDIR]
  SWEEP.json  `sightline-cli bench-pick DIR --sample-distances ... --neighbourhood-sizes ... --json`
  DVR.json    `bench_dvr --json`
  OUTDIR      where cost-of-accuracy.png goes (default docs/images)
Prints the figures as a Markdown table too. The default (1 voxel, single ray) is marked.
"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    if len(sys.argv) < 3:
        sys.exit("usage: plot_cost_of_accuracy.py SWEEP.json DVR.json [OUTDIR]")
    with open(sys.argv[1]) as f:
        sweep = json.load(f)
    with open(sys.argv[2]) as f:
        dvr = json.load(f)
    out_dir = sys.argv[3] if len(sys.argv) > 3 else "docs/images"
    os.makedirs(out_dir, exist_ok=True)

    sizes = sorted({s["neighbourhood_size"] for s in sweep["settings"]})
    fig, axes = plt.subplots(1, 3, figsize=(13, 3.8))
    for k in sizes:
        rows = sorted((s for s in sweep["settings"] if s["neighbourhood_size"] == k),
                      key=lambda s: s["sample_distance_voxels"])
        x = [s["sample_distance_voxels"] for s in rows]
        axes[0].plot(x, [s["median_seconds"] * 1e6 for s in rows], "o-", label="%dx%d rays" % (k, k))
        axes[1].plot(x, [s["median_deviation_mm"] for s in rows], "o-", label="median, %dx%d" % (k, k))
        axes[1].plot(x, [s["p90_deviation_mm"] for s in rows], "x--", label="p90, %dx%d" % (k, k))
    rows = sorted(dvr["results"], key=lambda r: r["sample_distance_voxels"])
    axes[2].plot([r["sample_distance_voxels"] for r in rows], [r["median_frame_ms"] for r in rows], "o-",
                 color="tab:purple")
    titles = ["median time per WYSIWYP pick (us)", "deviation from the 1/32-voxel reference (mm)",
              "DVR median frame time (ms), %s px" % dvr["viewport_px"]]
    for ax, title in zip(axes, titles):
        ax.set_xscale("log", base=2)
        ax.set_yscale("log")
        ax.invert_xaxis()
        ax.axvline(1.0, color="tab:red", ls=":", lw=1)
        ax.text(1.0, ax.get_ylim()[1], " default", color="tab:red", fontsize=8, va="top")
        ax.set_xlabel("sample distance (voxels, finer to the right)")
        ax.set_title(title, fontsize=9)
    axes[0].legend(fontsize=7)
    axes[1].legend(fontsize=6)
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, "cost-of-accuracy.png"), dpi=120)
    plt.close(fig)

    frame = {r["sample_distance_voxels"]: r["median_frame_ms"] for r in dvr["results"]}
    print("| sample distance (voxels) | rays | median pick (us) | median dev (mm) | p90 dev (mm) | hit agreement "
          "| DVR frame (ms) |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for s in sorted(sweep["settings"], key=lambda s: (-s["sample_distance_voxels"], s["neighbourhood_size"])):
        f = frame.get(s["sample_distance_voxels"])
        print("| %g | %dx%d | %.1f | %.3f | %.3f | %.3f | %s |" % (
            s["sample_distance_voxels"], s["neighbourhood_size"], s["neighbourhood_size"], s["median_seconds"] * 1e6,
            s["median_deviation_mm"], s["p90_deviation_mm"], s["hit_agreement"],
            "%.0f" % f if f is not None else "-"))


if __name__ == "__main__":
    main()
