#!/usr/bin/env python3
"""Plots the stress-strain curve of examples/uniaxial (tension or compression): nominal
strain (top band displacement / 80 mm) against the reaction of the top band over the
40 x 40 mm section, both positive in the direction of loading.

usage: plot_uniaxial.py DIR   (reads DIR/history.csv; writes DIR/stress_strain.png)
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def main(directory):
    with open(directory + "/history.csv") as f:
        rows = list(csv.DictReader(f))
    top = [float(r["dem: top"]) for r in rows]
    sign = 1.0 if top[-1] > 0 else -1.0
    strain = [1e3 * sign * u / 0.08 for u in top]
    stress = [1e-6 * sign * float(r["dem: Imposed velocity 2 reaction z"]) / 0.0016 for r in rows]
    peak = max(stress)
    kind = "tension" if sign > 0 else "compression"
    plt.plot(strain, stress)
    plt.axhline(peak, color="C3", linestyle="--", label=f"peak {peak:.3g} MPa")
    plt.xlabel("nominal strain [1e-3]")
    plt.ylabel("stress [MPa]")
    plt.title(f"uniaxial {kind}")
    plt.legend()
    plt.savefig(directory + "/stress_strain.png", dpi=110)
    print(f"{kind}: peak {peak:.4g} MPa, final {stress[-1]:.3g} MPa")


if __name__ == "__main__":
    main(sys.argv[1])
