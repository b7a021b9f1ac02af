#!/usr/bin/python3
# SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
# SPDX-License-Identifier: BSD-3-Clause
"""Plots of toon-bench's CSV: frame time and first-picture time against triangle count and
against actor count, one line per kind, the bars from min to max.

    scripts/bench-plot.py build/bench/bench.csv docs/images
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(path, folder):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    titles = {"frame": "Frame time, camera turning", "first": "Time to the first picture"}
    for group in ("frame", "first"):
        for axis, word in (("triangles", "triangles"), ("actors", "actor")):
            picked = [r for r in rows if r["group"] == group and word in r["case"]]
            if not picked:
                continue
            fig, ax = plt.subplots(figsize=(6.4, 4.2), dpi=100)
            kinds = []
            for r in picked:
                if r["kind"] not in kinds:
                    kinds.append(r["kind"])
            for kind in kinds:
                mine = sorted((r for r in picked if r["kind"] == kind), key=lambda r: float(r["x"]))
                x = [float(r["x"]) for r in mine]
                y = [float(r["wall_median_ms"]) for r in mine]
                low = [y[i] - float(r["wall_min_ms"]) for i, r in enumerate(mine)]
                high = [float(r["wall_max_ms"]) - y[i] for i, r in enumerate(mine)]
                ax.errorbar(x, y, yerr=[low, high], marker="o", capsize=3, label=kind)
            ax.set_xscale("log")
            ax.set_yscale("log")
            ax.set_xlabel("triangles (one actor)" if axis == "triangles"
                          else "actors (1,000 triangles each)")
            ax.set_ylabel("ms, median (bars: min to max)")
            ax.set_title(titles[group] + " against " + axis)
            ax.grid(True, which="both", alpha=0.3)
            ax.legend()
            fig.tight_layout()
            out = f"{folder}/bench-{group}-{axis}.png"
            fig.savefig(out)
            plt.close(fig)
            print("bench-plot: wrote", out)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
