#!/usr/bin/env python3
"""Plots runs of examples/nooru_mohamed: the tensile force Pn of the upper frame against
its vertical displacement, with the shear force Ps it holds, and, for each run, the
damage ratio of the DEs at the last frame on the front half (z < 25 mm), where the two
cracks run from the notch tips.

usage: plot_nooru_mohamed.py OUTPUT_DIR [OUTPUT_DIR ...] [--png FILE]
       (reads each OUTPUT_DIR/history.csv and last particles_*.pvtu; writes FILE, by
        default OUTPUT_DIR/nooru_mohamed.png of the first)
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
import spall_vtu  # noqa: E402


def read_forces(directory):
    with open(directory + "/history.csv") as f:
        rows = list(csv.DictReader(f))
    uy = [1e3 * float(r["dem: frame"]) for r in rows]
    pn = [1e-3 * float(r["dem: Imposed velocity 3 reaction y"]) for r in rows]
    ps = [1e-3 * float(r["dem: Imposed velocity 3 reaction x"]) for r in rows]
    return uy, pn, ps


def damage_map(axes, directory, title):
    points, fields = spall_vtu.read_particles(spall_vtu.last_frame(directory))
    front = points[:, 2] < 0.025
    damage = fields["damage ratio"][:, 0]
    shown = axes.scatter(1e3 * points[front, 0], 1e3 * points[front, 1], c=damage[front], s=3, cmap="inferno_r",
                         vmin=0, vmax=0.5)
    axes.set_aspect("equal")
    axes.set_xlabel("x [mm]")
    axes.set_ylabel("y [mm]")
    axes.set_title(title)
    return shown


def main(directories, png):
    figure, panels = plt.subplots(1, 1 + len(directories), figsize=(5.5 * (1 + len(directories)), 4.8))
    for directory in directories:
        uy, pn, ps = read_forces(directory)
        label = f"Ps = {ps[-1]:.1f} kN"
        panels[0].plot(uy, pn, label=label + f", peak Pn {max(pn):.1f} kN")
        print(f"{directory}: {label}, peak Pn {max(pn):.2f} kN")
    panels[0].set_xlabel("upper frame displacement along y [mm]")
    panels[0].set_ylabel("tensile force Pn [kN]")
    panels[0].legend()
    for axes, directory in zip(panels[1:], directories):
        shown = damage_map(axes, directory, f"damage, Ps = {read_forces(directory)[2][-1]:.1f} kN")
    figure.colorbar(shown, ax=panels[-1], label="damage ratio (broken / initial links)")
    figure.tight_layout()
    figure.savefig(png, dpi=100)


if __name__ == "__main__":
    arguments = sys.argv[1:]
    if not arguments or arguments[0].startswith("-"):
        sys.exit(__doc__)
    output = arguments[0] + "/nooru_mohamed.png"
    if "--png" in arguments:
        at = arguments.index("--png")
        output = arguments[at + 1]
        del arguments[at:at + 2]
    main(arguments, output)
