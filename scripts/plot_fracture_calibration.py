#!/usr/bin/env python3
"""Plots a fracture calibration of spall (`spall calibrate fracture`): the stress-strain
curves of the last direct tension and uniaxial compression against the targets, and the
misfit of f_t and f_c over the iterations (MODEL 2.3).

usage: plot_fracture_calibration.py DIR   (reads DIR/tension.csv, DIR/compression.csv,
                                           DIR/iterations.csv, DIR/fracture.json;
                                           writes DIR/fracture_calibration.png)
"""
import csv
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def read_columns(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {key: [float(row[key]) for row in rows] for key in rows[0]}


def curve_panel(axes, curve, target, title):
    axes.plot([1e3 * e for e in curve["strain"]], [1e-6 * s for s in curve["stress"]], color="C0")
    axes.axhline(1e-6 * target, color="C3", linestyle="--", label=f"target {1e-6 * target:.3g} MPa")
    axes.set_xlabel("nominal strain [1e-3]")
    axes.set_ylabel("stress [MPa]")
    axes.set_title(title)
    axes.legend()


def main(directory):
    info = json.load(open(directory + "/fracture.json"))
    iterations = read_columns(directory + "/iterations.csv")
    figure, panels = plt.subplots(1, 3, figsize=(15, 4.5))
    law = info["law"]
    curve_panel(panels[0], read_columns(directory + "/tension.csv"), info["target"]["f_t"],
                f"direct tension: T = {1e-6 * law['T']:.3g} MPa, zeta = {law['zeta']:.3g}")
    curve_panel(panels[1], read_columns(directory + "/compression.csv"), info["target"]["f_c"],
                f"uniaxial compression: C0 = {1e-6 * law['C0']:.3g} MPa")
    n = iterations["iteration"]
    for key, target, label in (("f_t", info["target"]["f_t"], "f_t"), ("f_c", info["target"]["f_c"], "f_c")):
        panels[2].plot(n, [100 * (v / target - 1) for v in iterations[key]], marker="o", label=label)
    if info["target"]["G_F"] > 0:
        panels[2].plot(n, [100 * (v / info["target"]["G_F"] - 1) for v in iterations["G_F"]], marker="o",
                       label="G_F")
    panels[2].axhline(0, color="grey", linewidth=0.8)
    panels[2].set_xlabel("iteration")
    panels[2].set_ylabel("misfit [%]")
    panels[2].set_title(f"{int(info['prism']['DEs'])} DEs, {info['wall time']:.0f} s")
    panels[2].legend()
    figure.tight_layout()
    figure.savefig(directory + "/fracture_calibration.png", dpi=110)


if __name__ == "__main__":
    main(sys.argv[1])
