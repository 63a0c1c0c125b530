#!/usr/bin/env python3
"""Plots of a `rearrange bench --experiment` run: success rate and time per object count.

usage: plot_results.py results.csv OUT_DIR   (writes OUT_DIR/success.png and OUT_DIR/time.png)
"""
import csv
import statistics
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(csv_path, out_dir):
    runs = defaultdict(list)
    with open(csv_path, newline="") as f:
        for row in csv.DictReader(f):
            label = row["method"] + ("" if row["labeled"] == "1" else " w/o labels")
            runs[(label, int(row["objects"]))].append(row)
    labels = sorted({k[0] for k in runs})
    counts = sorted({k[1] for k in runs})
    width = 0.8 / max(1, len(labels))
    for metric, ylabel, name in (("success", "success rate (%)", "success.png"),
                                 ("time", "seconds (solved runs, median)", "time.png")):
        fig, ax = plt.subplots(figsize=(7, 4))
        for i, label in enumerate(labels):
            values = []
            for n in counts:
                rows = runs.get((label, n), [])
                solved = [float(r["seconds"]) for r in rows if r["solved"] == "1"]
                if metric == "success":
                    values.append(100.0 * len(solved) / len(rows) if rows else 0.0)
                else:
                    values.append(statistics.median(solved) if solved else 0.0)
            ax.bar([n + (i - (len(labels) - 1) / 2) * width for n in counts], values, width, label=label)
        ax.set_xlabel("objects")
        ax.set_ylabel(ylabel)
        ax.set_xticks(counts)
        if metric == "time":
            ax.set_yscale("log")
        ax.legend()
        ax.grid(axis="y", alpha=0.3)
        fig.tight_layout()
        fig.savefig(f"{out_dir}/{name}", dpi=110)
        plt.close(fig)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
