#!/usr/bin/python3
"""The three projectile models of this folder side by side (doc/impact.md): the force on
the slab and its deflection over time, and a table of what each costs and does.

usage: compare_projectiles.py RIGID_DIR PAD_DIR RIERA_DIR OUTPUT_DIR
       (the output directories of rigid_drop.prm, pad_drop.prm and riera_drop.prm)
Writes OUTPUT_DIR/projectile_models.png and OUTPUT_DIR/projectile_models.md.
"""
import json
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
import spall_report  # noqa: E402  (its history reader; it checks for matplotlib)

import matplotlib.pyplot as plt  # noqa: E402

# What pushes on the slab in each model: its history column, and its sign.
MODELS = [("rigid sphere", "contact: Contact force z", 1.0),
          ("rigid mass on a crushable pad", "pad: Pad force", 1.0),
          ("Riera load", "riera: Riera load force", 1.0)]


def summary_of(directory):
    with open(os.path.join(directory, "summary.json")) as f:
        return json.load(f)


def impulse(time, force):
    return sum(0.5 * (force[i] + force[i - 1]) * (time[i] - time[i - 1]) for i in range(1, len(time)))


def main(directories, output):
    figure, (forces, deflections) = plt.subplots(1, 2, figsize=(12, 4.2))
    rows = []
    for (label, column, sign), directory in zip(MODELS, directories):
        _, values = spall_report.read_history(directory)
        summary = summary_of(directory)
        time_ms = [1e3 * t for t in values["time"]]
        force = [sign * abs(f) for f in values[column]]
        deflection = [1e3 * d for d in values["dem: deflection"]]
        forces.plot(time_ms, [1e-3 * f for f in force], label=label)
        deflections.plot(time_ms, deflection, label=label)
        states = summary["dem"]["link states"]
        links = sum(states.values())
        rows.append((label, max(force) * 1e-3, impulse(values["time"], force), min(deflection),
                     100.0 * states.get("broken", 0) / links, 100.0 * states.get("damaged", 0) / links,
                     values["dissipated"][-1], summary["steps"], summary["dt"], summary["loop wall time"]))
    forces.set_xlabel("time [ms]")
    forces.set_ylabel("force on the slab [kN]")
    deflections.set_xlabel("time [ms]")
    deflections.set_ylabel("deflection at the bottom centre [mm]")
    for axis in (forces, deflections):
        axis.legend()
        axis.grid(alpha=0.3)
    figure.tight_layout()
    os.makedirs(output, exist_ok=True)
    figure.savefig(os.path.join(output, "projectile_models.png"), dpi=90)
    header = ("| model | peak force [kN] | impulse [N s] | deflection [mm] | links broken [%] | damaged [%] "
              "| dissipated [J] | steps | dt [s] | loop wall time [s] |\n|---|---|---|---|---|---|---|---|---|---|\n")
    table = header + "".join("| %s | %.1f | %.2f | %.3f | %.2f | %.2f | %.1f | %d | %.3g | %.1f |\n" % r for r in rows)
    with open(os.path.join(output, "projectile_models.md"), "w") as f:
        f.write(table)
    print(table, end="")
    print("plot: " + os.path.join(output, "projectile_models.png"))


if __name__ == "__main__":
    if len(sys.argv) != 5:
        sys.exit(__doc__)
    main(sys.argv[1:4], sys.argv[4])
