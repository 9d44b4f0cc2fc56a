#!/usr/bin/env python3
"""Splitting stress of examples/brazilian/brazilian.prm against the platen displacement.

usage: plot_brazilian.py OUTPUT_DIR   (reads OUTPUT_DIR/history.csv)
"""
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

DIAMETER, LENGTH = 0.06, 0.03


def main(directory):
    with open(directory + "/history.csv") as f:
        rows = list(csv.DictReader(f))
    displacement = [-float(r["dem: Wall 2 displacement"]) * 1e3 for r in rows]
    stress = [2. * abs(float(r["dem: Wall 2 force z"])) / (math.pi * DIAMETER * LENGTH) * 1e-6 for r in rows]
    print("peak splitting stress %.3f MPa (thesis: 3.4 MPa, f_t 3.3 MPa)" % max(stress))
    plt.plot(displacement, stress, "b-")
    plt.xlabel("platen displacement [mm]")
    plt.ylabel("2 P / (pi D L) [MPa]")
    plt.grid(True)
    plt.savefig(directory + "/brazilian.png", dpi=120)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
