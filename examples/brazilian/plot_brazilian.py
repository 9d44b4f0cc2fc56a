#!/usr/bin/env python3
"""Brazilian test of examples/brazilian/brazilian.prm: the splitting stress 2P/(pi D L)
against the platen displacement, and the damage ratio of the DEs at the last frame seen
along the disc's axis (y), where the crack runs along the loaded diameter (x = 0).

usage: plot_brazilian.py OUTPUT_DIR   (reads OUTPUT_DIR/history.csv, summary.json (the
                                       disc's size) and the last particles_*.pvtu; writes
                                       OUTPUT_DIR/brazilian.png)
"""
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
import spall_vtu  # noqa: E402



def disc_size(directory):
    """Diameter and length of the run's disc, from its summary.json (the cylinder mesh),
    so that any disc gets its own splitting stress."""
    with open(directory + "/summary.json") as f:
        mesh = json.load(f).get("mesh", {})
    if mesh.get("shape") != "cylinder":
        sys.exit("%s/summary.json: the mesh is not a cylinder (a Brazilian disc)" % directory)
    return 2. * mesh["cylinder radius"], mesh["cylinder length"]


def main(directory):
    diameter, length = disc_size(directory)
    print("disc of the run: D = %.4g m, L = %.4g m" % (diameter, length))
    with open(directory + "/history.csv") as f:
        rows = list(csv.DictReader(f))
    displacement = [abs(float(r["dem: Wall 2 displacement"])) * 1e3 for r in rows]
    stress = [2. * abs(float(r["dem: Wall 2 force z"])) / (math.pi * diameter * length) * 1e-6 for r in rows]
    print("peak splitting stress %.3f MPa (thesis: 3.4 MPa, f_t 3.3 MPa)" % max(stress))
    figure, (left, right) = plt.subplots(1, 2, figsize=(11, 4.8))
    left.plot(displacement, stress, "b-")
    left.set_xlabel("platen displacement [mm]")
    left.set_ylabel("2 P / (pi D L) [MPa]")
    left.set_title(f"peak {max(stress):.2f} MPa")
    left.grid(True)
    points, fields = spall_vtu.read_particles(spall_vtu.last_frame(directory))
    order = fields["damage ratio"][:, 0].argsort()  # damaged DEs drawn last, on top
    shown = right.scatter(1e3 * points[order, 0], 1e3 * points[order, 2], c=fields["damage ratio"][order, 0], s=6,
                          cmap="inferno_r", vmin=0, vmax=0.5)
    figure.colorbar(shown, ax=right, label="damage ratio")
    right.set_aspect("equal")
    right.set_xlabel("x [mm]")
    right.set_ylabel("z [mm] (platens at z = -30, 30)")
    right.set_title("damage at the last frame")
    figure.tight_layout()
    figure.savefig(directory + "/brazilian.png", dpi=110)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
