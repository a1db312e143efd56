#!/usr/bin/python3
"""Plots the pick study (docs/accuracy.md) from `sightline-cli study --out DIR`.

Usage: scripts/plot_study.py STUDYDIR [OUTDIR]   (Debian python3 with python3-matplotlib)
  STUDYDIR  the folder written by `sightline-cli study --out` (study.json, errors.csv)
  OUTDIR    where the PNGs go (default docs/images)
Writes study-within-tolerance.png (share of cases within tolerance per method),
study-error-cdf.png (cumulative share of cases by error in tolerances; misses never
arrive) and study-categories.png (share within tolerance per case family and method), and
prints the summary and per-case tables of docs/accuracy.md in Markdown.
"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def main():
    if len(sys.argv) < 2:
        sys.exit("usage: plot_study.py STUDYDIR [OUTDIR]")
    study_dir = sys.argv[1]
    out_dir = sys.argv[2] if len(sys.argv) > 2 else "docs/images"
    os.makedirs(out_dir, exist_ok=True)
    with open(os.path.join(study_dir, "study.json")) as f:
        study = json.load(f)
    order = ["wysiwyp", "wysiwyp-front", "wysiwyp-centre", "first-hit", "threshold", "isovalue", "max-value",
             "max-contribution"]
    methods = sorted(study["methods"].keys(), key=lambda m: order.index(m) if m in order else len(order))
    n = study["cases"]

    shares = [study["methods"][m]["within_tolerance"] for m in methods]
    fig, ax = plt.subplots(figsize=(8, 3.6))
    colours = ["tab:green" if m.startswith("wysiwyp") else "tab:grey" for m in methods]
    ax.bar(methods, shares, color=colours)
    ax.axhline(0.89, color="tab:red", ls="--", lw=1, label="paper: 89% (32 of 36)")
    for i, s in enumerate(shares):
        ax.text(i, s + 0.01, "%.2f" % s, ha="center", fontsize=8)
    ax.set_ylim(0, 1.08)
    ax.set_ylabel("share of %d cases within tolerance" % n)
    ax.tick_params(axis="x", rotation=30)
    ax.legend(loc="lower right", fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, "study-within-tolerance.png"), dpi=120)
    plt.close(fig)

    errors = {m: [] for m in methods}
    with open(os.path.join(study_dir, "errors.csv"), newline="") as f:
        for row in csv.DictReader(f):
            errors[row["method"]].append(float(row["error_tolerances"]) if row["hit"] == "1" else np.inf)
    fig, ax = plt.subplots(figsize=(8, 4))
    for m in methods:
        e = np.sort(np.array(errors[m]))
        y = np.arange(1, len(e) + 1) / len(e)
        ax.step(np.minimum(e, 1e3), y, where="post", label=m, lw=2 if m == "wysiwyp" else 1)
    ax.axvline(1.0, color="k", ls=":", lw=1)
    ax.text(1.05, 0.03, "tolerance", fontsize=8)
    ax.set_xscale("log")
    ax.set_xlim(1e-3, 1e2)
    ax.set_xlabel("error / tolerance (log)")
    ax.set_ylabel("cumulative share of cases")
    ax.legend(fontsize=7, loc="upper left")
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, "study-error-cdf.png"), dpi=120)
    plt.close(fig)

    cats = sorted(study["categories"].keys())
    grid = np.array([[study["categories"][c]["within_tolerance"][m] for m in methods] for c in cats])
    fig, ax = plt.subplots(figsize=(9, 0.42 * len(cats) + 1.6))
    ax.imshow(grid, cmap="RdYlGn", vmin=0, vmax=1, aspect="auto")
    ax.set_xticks(range(len(methods)), methods, rotation=30, ha="right", fontsize=8)
    ax.set_yticks(range(len(cats)), ["%s (%d)" % (c, study["categories"][c]["cases"]) for c in cats], fontsize=8)
    for i in range(len(cats)):
        for j in range(len(methods)):
            ax.text(j, i, "%.2f" % grid[i, j], ha="center", va="center", fontsize=7)
    ax.set_title("share within tolerance per case family", fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, "study-categories.png"), dpi=120)
    plt.close(fig)

    print_tables(study, methods)


def print_tables(study, methods):
    print("| method | within tolerance | share | misses | median error (mm) | p90 error (mm) | max error (mm) |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for m in methods:
        s = study["methods"][m]
        print("| %s | %d/%d | %.2f | %d | %.2f | %.2f | %.2f |" % (
            m, s["within"], study["cases"], s["within_tolerance"], s["misses"], s["median_error_mm"],
            s["p90_error_mm"], s["max_error_mm"]))
    print()
    print("| case | family | truth (structure: front / centre mm) | tol (mm) | " + " | ".join(methods) + " |")
    print("| --- | --- | --- | --- | " + " | ".join("---" for _ in methods) + " |")
    for c in study["per_case"]:
        t = c["truth"]
        cells = []
        for m in methods:
            p = c["picks"][m]
            cells.append("miss" if not p["hit"] else ("%.2f" % p["error_mm"]) + ("" if p["within"] else " **x**"))
        print("| %s | %s | %s: %.1f / %.1f | %.2f | %s |" % (
            c["name"], c["category"], t["structure"], t["front_mm"], t["centre_mm"], c["tolerance_mm"],
            " | ".join(cells)))


if __name__ == "__main__":
    main()
