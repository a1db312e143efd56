#!/usr/bin/python3
"""Plots the WYSIWYP consistency test's per-pixel numbers (docs/wysiwyp-consistency.md).

Usage: scripts/plot_consistency.py (Debian python3 with python3-matplotlib) [CSV] [OUTDIR]
  CSV     consistency_pixels.csv written by consistency_test (default build/consistency_pixels.csv)
  OUTDIR  where the PNGs go (default docs/images)
Writes consistency-histogram.png (|rendered - picked| in 1/255 levels, away from and at
silhouettes) and consistency-agreement.png (per case: rendered image, picked image, and
where they agree pixel by pixel), and prints a summary table in Markdown.
"""
import csv
import os
import sys
from collections import OrderedDict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def load(path):
    cases = OrderedDict()
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            c = cases.setdefault(row["case"], [])
            c.append((int(row["i"]), int(row["j"]), float(row["rendered"]), float(row["picker"]),
                      float(row["reference"]), int(row["silhouette"])))
    out = OrderedDict()
    for name, rows in cases.items():
        a = np.array(rows)
        w, h = int(a[:, 0].max()) + 1, int(a[:, 1].max()) + 1
        img = {}
        for k, col in (("rendered", 2), ("picker", 3), ("reference", 4), ("silhouette", 5)):
            m = np.zeros((h, w))
            m[a[:, 1].astype(int), a[:, 0].astype(int)] = a[:, col]
            img[k] = m
        out[name] = img
    return out


def summary(cases):
    print("| case | interior px | p50 | p99 | max | within 2/255 | silhouette px | sil. p50 | sil. p90 | sil. max |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for name, img in cases.items():
        err = np.abs(img["rendered"] - img["picker"])
        sil = img["silhouette"] > 0
        e_in, e_sil = err[~sil], err[sil]
        print(f"| {name} | {e_in.size} | {np.median(e_in):.2f} | {np.percentile(e_in, 99):.2f} | "
              f"{e_in.max():.2f} | {100 * np.mean(e_in <= 2):.2f}% | {e_sil.size} | "
              f"{np.median(e_sil):.2f} | {np.percentile(e_sil, 90):.2f} | {e_sil.max():.2f} |")


def histogram(cases, path):
    e_in, e_sil = [], []
    for img in cases.values():
        err = np.abs(img["rendered"] - img["picker"])
        sil = img["silhouette"] > 0
        e_in.append(err[~sil])
        e_sil.append(err[sil])
    e_in, e_sil = np.concatenate(e_in), np.concatenate(e_sil)
    bins = np.arange(0, 8.01, 0.25)  # the last bin collects everything from 7.75 up
    fig, ax = plt.subplots(figsize=(7, 3.6))
    ax.hist([np.clip(e_in, 0, 7.99), np.clip(e_sil, 0, 7.99)], bins=bins, log=True,
            label=[f"away from silhouettes ({e_in.size} px)", f"at silhouettes ({e_sil.size} px)"])
    ax.axvline(2, color="k", ls="--", lw=0.8, label="target: 99% within 2")
    ax.axvline(4, color="k", ls=":", lw=0.8, label="target: none beyond 4")
    ax.set_xticks([0, 1, 2, 3, 4, 5, 6, 7, 8])
    ax.set_xticklabels(["0", "1", "2", "3", "4", "5", "6", "7", ">=8"])
    ax.set_xlabel("|rendered - picker final_opacity| (1/255 levels)")
    ax.set_ylabel("pixels (all cases)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def agreement(cases, path):
    n = len(cases)
    fig, axes = plt.subplots(n, 3, figsize=(7.5, 1.95 * n))
    for row, (name, img) in zip(axes, cases.items()):
        diff = img["picker"] - img["rendered"]
        row[0].imshow(img["rendered"], cmap="gray", vmin=0, vmax=255)
        row[1].imshow(img["picker"], cmap="gray", vmin=0, vmax=255)
        im = row[2].imshow(diff, cmap="coolwarm", vmin=-4, vmax=4)
        row[0].set_ylabel(name, fontsize=7)
        for a in row:
            a.set_xticks([])
            a.set_yticks([])
    axes[0][0].set_title("rendered (VTK)", fontsize=8)
    axes[0][1].set_title("picker final_opacity", fontsize=8)
    axes[0][2].set_title("picker - rendered (levels)", fontsize=8)
    fig.colorbar(im, ax=axes[:, 2].tolist(), shrink=0.3)
    fig.savefig(path, dpi=100)


def main():
    src = sys.argv[1] if len(sys.argv) > 1 else "build/consistency_pixels.csv"
    outdir = sys.argv[2] if len(sys.argv) > 2 else "docs/images"
    os.makedirs(outdir, exist_ok=True)
    cases = load(src)
    summary(cases)
    histogram(cases, os.path.join(outdir, "consistency-histogram.png"))
    agreement(cases, os.path.join(outdir, "consistency-agreement.png"))


if __name__ == "__main__":
    main()
