#!/usr/bin/env python3
"""E, nu and the stress-strain curve of examples/calibration/compression.prm.

usage: plot_compression.py OUTPUT_DIR   (reads OUTPUT_DIR/history.csv)
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def main(directory):
    with open(directory + "/history.csv") as f:
        rows = list(csv.DictReader(f))

    def strain(row, band, axis):
        high, low = "dem: %s high" % band, "dem: %s low" % band
        x0 = lambda name: float(rows[0][name + " position"]) - float(rows[0][name])
        return (float(row[high]) - float(row[low])) / (x0(high) - x0(low))

    axial = [strain(r, "z", "z") for r in rows]
    lateral = [strain(r, "x", "x") for r in rows]
    top = [-float(r["dem: Imposed velocity 2 reaction z"]) / (0.04 * 0.04) for r in rows]
    core = [-float(r["dem: core stress zz"]) for r in rows]
    print("E = %.4g Pa, nu = %.4f (top reaction), E = %.4g Pa (core stress)" % (
        top[-1] / -axial[-1], -lateral[-1] / axial[-1], core[-1] / -axial[-1]))
    plt.plot([-e for e in axial], [s * 1e-6 for s in top], "b-", label="top reaction / section")
    plt.plot([-e for e in axial], [s * 1e-6 for s in core], "r--", label="core stress (Love-Weber)")
    plt.xlabel("axial strain (compression)")
    plt.ylabel("stress [MPa]")
    plt.grid(True)
    plt.legend()
    plt.savefig(directory + "/compression.png", dpi=120)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
