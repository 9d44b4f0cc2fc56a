#!/usr/bin/env python3
"""Plots an elastic calibration of spall (`spall calibrate elastic`): E/E0 and nu against
r = K_S/K_N, simulated points and fitted Donze-Hentz curves (MODEL 2.2).

usage: plot_calibration.py DIR   (reads DIR/sweep.csv, DIR/curves.csv, DIR/calibration.json;
                                  writes DIR/elastic_calibration.png)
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


def main(directory):
    sweep = read_columns(directory + "/sweep.csv")
    curves = read_columns(directory + "/curves.csv")
    with open(directory + "/calibration.json") as f:
        info = json.load(f)
    constants = info["constants"]
    title = "alpha = %.4f, beta = %.4f, gamma = %.4f (%d-layer prism, %d DEs)" % (
        constants["alpha"], constants["beta"], constants["gamma"], info["prism"]["layers"],
        info["prism"]["DEs"])

    figure, (left, right) = plt.subplots(1, 2, figsize=(10, 4))
    left.plot(curves["r"], curves["E_over_E0"], "r-", label="Donze-Hentz fit")
    left.plot(sweep["r"], sweep["E_over_E0"], "bo", label="virtual compression")
    left.set_xlabel("K_S / K_N")
    left.set_ylabel("E / E0")
    right.plot(curves["r"], curves["nu"], "r-", label="Donze-Hentz fit")
    right.plot(sweep["r"], sweep["nu"], "bo", label="virtual compression")
    right.set_xlabel("K_S / K_N")
    right.set_ylabel("nu")
    for axes in (left, right):
        axes.grid(True)
        axes.legend()
    figure.suptitle(title)
    figure.tight_layout()
    figure.savefig(directory + "/elastic_calibration.png", dpi=120)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
