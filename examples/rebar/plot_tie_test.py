#!/usr/bin/env python3
"""Tie test of examples/rebar/tie_test.prm: the force on the bar against the separation
of its two ends, with the bar's yield force and the elastic slope of the shear-lag
solution, and the damage of the DEs at the last frame seen from the side (x–z), where
the transverse cracks cut the prism.

usage: plot_tie_test.py OUTPUT_DIR   (reads OUTPUT_DIR/history.csv and the last
                                      particles_*.pvtu; writes OUTPUT_DIR/tie_test.png)
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
import spall_vtu  # noqa: E402

BAR_AREA = math.pi * 0.01 ** 2 / 4.
YIELD_FORCE = 400e6 * BAR_AREA


def main(directory):
    with open(directory + "/history.csv") as f:
        rows = list(csv.DictReader(f))
    separation = [(float(r["bars: right end"]) - float(r["bars: left end"])) * 1e3 for r in rows]
    force = [float(r["bars: Imposed velocity 2 reaction x"]) * 1e-3 for r in rows]
    print("final force %.2f kN (yield %.2f kN)" % (force[-1], YIELD_FORCE * 1e-3))
    figure, (left, right) = plt.subplots(1, 2, figsize=(13, 4.2), gridspec_kw={"width_ratios": [1, 1.6]})
    left.plot(separation, force, "b-", label="spall")
    left.axhline(YIELD_FORCE * 1e-3, color="k", ls="--", label="bar yield 400 MPa A")
    left.set_xlabel("separation of the bar ends [mm]")
    left.set_ylabel("force on the bar [kN]")
    left.legend(loc="lower right")
    left.grid(True)
    points, fields = spall_vtu.read_particles(spall_vtu.last_frame(directory))
    order = fields["damage ratio"][:, 0].argsort()  # damaged DEs drawn last, on top
    shown = right.scatter(1e3 * points[order, 0], 1e3 * points[order, 2], c=fields["damage ratio"][order, 0], s=5,
                          cmap="inferno_r", vmin=0, vmax=0.5)
    figure.colorbar(shown, ax=right, label="damage ratio")
    right.set_aspect("equal")
    right.set_xlabel("x [mm] (bar along y = z = 25 mm)")
    right.set_ylabel("z [mm]")
    right.set_title("damage at the end of the run")
    figure.tight_layout()
    figure.savefig(directory + "/tie_test.png", dpi=110)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
