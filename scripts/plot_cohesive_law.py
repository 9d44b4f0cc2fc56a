#!/usr/bin/env python3
"""Draws the cohesive law of MODEL 2.3 as spall computed it (doc/fracture.md):

- left: normal force against elongation of the single link of
  tests/verification/single_link_test.cc, driven out to 2.5 delta_e, back to -delta_e
  and out to rupture (elastic, peak, softening, secant unloading, closure in
  compression, reloading, rupture), and of a link pulled at 0.1 /s with the
  strain-rate effect (MODEL 2.5);
- right: the Mohr-Coulomb limit with tension cut-off in the (F_N, |F_S|) plane, intact
  and broken (contact friction), for the same link.

usage: plot_cohesive_law.py OUTPUT_DIR PNG   (OUTPUT_DIR: build/tests/verification_output)
"""
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def elongation_and_force(history):
    with open(history) as f:
        rows = list(csv.DictReader(f))
    a = [float(r["dem: A x"]) for r in rows]
    b = [float(r["dem: B x"]) for r in rows]
    force = [float(r["dem: B force"]) for r in rows]
    d0 = b[0] - a[0]
    # Tension positive: the link pulls B back (force along -x).
    return [1e6 * (bb - aa - d0) for aa, bb in zip(a, b)], [-f for f in force]


def main(output, png):
    figure, (left, right) = plt.subplots(1, 2, figsize=(12, 4.8))
    delta, force = elongation_and_force(output + "/single_link/history.csv")
    left.plot(delta, force, label="cyclic path (T = 3 MPa, zeta = 4)")
    delta, force = elongation_and_force(output + "/single_link_rate_slow/history.csv")
    left.plot(delta, force, linestyle="--", label="pulled at 0.1 /s, rate effect: T x 1.46")
    surface, t, zeta = math.pi * 0.005**2, 3e6, 4.0
    peak = surface * t
    left.axhline(peak, color="grey", linewidth=0.7)
    left.annotate("S T", (0.05, peak * 1.02))
    left.set_xlabel("elongation D - D0 [um]")
    left.set_ylabel("tensile force [N]")
    left.set_title("normal part: softening, secant, closure, rupture")
    left.legend(loc="lower right")

    c0, phi_i, phi_c = 6e6, math.radians(15), math.radians(15)
    f_n = [peak * (-1 + 0.05 * k) for k in range(0, 200)]
    intact = [max(0.0, fn * math.tan(phi_i) + surface * c0) for fn in f_n]
    right.plot([-v for v in f_n], intact, label="intact: F_N tan(phi_i) + S C0, cut off at F_N = -S T")
    broken = [max(0.0, fn) * math.tan(phi_c) for fn in f_n]
    right.plot([-v for v in f_n], broken, label="broken: contact, F_N tan(phi_c), no tension")
    right.axvline(peak, color="grey", linewidth=0.7)
    right.set_xlabel("-F_N (tension positive) [N]")
    right.set_ylabel("largest |F_S| [N]")
    right.set_title("shear part: Mohr-Coulomb with tension cut-off")
    right.legend(loc="upper right")
    figure.tight_layout()
    figure.savefig(png, dpi=110)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
