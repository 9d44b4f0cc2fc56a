#!/usr/bin/env python3
"""Plots a run of examples/nooru_mohamed: the tensile force Pn of the upper frame against
its vertical displacement, with the shear force Ps it holds, and the damage ratio of the
DEs at the last frame on the front face (z < 25 mm), where the two cracks run from the
notch tips.

usage: plot_nooru_mohamed.py OUTPUT_DIR   (reads OUTPUT_DIR/history.csv and the last
                                           particles_*.pvtu; writes OUTPUT_DIR/nooru_mohamed.png)
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
import spall_vtu  # noqa: E402


def main(directory):
    with open(directory + "/history.csv") as f:
        rows = list(csv.DictReader(f))
    uy = [1e3 * float(r["dem: frame"]) for r in rows]
    pn = [1e-3 * float(r["dem: Imposed velocity 3 reaction y"]) for r in rows]
    ps = [1e-3 * float(r["dem: Imposed velocity 3 reaction x"]) for r in rows]
    figure, (left, right) = plt.subplots(1, 2, figsize=(12, 5))
    left.plot(uy, pn, label="Pn (tension)")
    left.plot(uy, ps, label="Ps (shear, held)")
    left.set_xlabel("upper frame displacement along y [mm]")
    left.set_ylabel("force [kN]")
    left.legend()
    left.set_title(f"peak Pn {max(pn):.1f} kN at Ps {ps[-1]:.1f} kN")

    points, fields = spall_vtu.read_particles(spall_vtu.last_frame(directory))
    front = points[:, 2] < 0.025
    damage = fields["damage ratio"][:, 0]
    shown = right.scatter(1e3 * points[front, 0], 1e3 * points[front, 1], c=damage[front], s=4, cmap="inferno_r",
                          vmin=0, vmax=0.5)
    figure.colorbar(shown, ax=right, label="damage ratio (broken / initial links)")
    right.set_aspect("equal")
    right.set_xlabel("x [mm]")
    right.set_ylabel("y [mm]")
    right.set_title("damage, front half, last frame")
    figure.tight_layout()
    figure.savefig(directory + "/nooru_mohamed.png", dpi=110)
    print(f"peak Pn {max(pn):.2f} kN; Ps {ps[-1]:.2f} kN")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
