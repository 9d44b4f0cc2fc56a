#!/usr/bin/env python3
"""A picture of a run ([ux]): PNG plots of its history and of the damage of its DEs, and a
one-page report.html that shows them beside the summary's key figures.

usage: spall_report.py RUN_DIR      (what `spall report RUN_DIR` runs)

Writes into RUN_DIR:
  report_energy.png   the energy ledger over time: kinetic, elastic, external work,
                      dissipated; the dissipated energy split into fracture, friction,
                      bond, plasticity, damping and coupling (stacked); and the balance error
  report_PART.png     each part's history columns (dem, bars, bond, solid, tie, ...), one
                      panel each: probes, walls' forces and displacements, reactions,
                      momenta, link counts
  report_damage.png   the damage ratio of the DEs at the last frame, seen along each axis
                      (when the run wrote particle frames)
  report.html         all of them with the summary's key figures
"""
import csv
import html
import json
import math
import os
import sys

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    sys.exit("spall report needs matplotlib for Debian's /usr/bin/python3: apt-get install python3-matplotlib "
             "(scripts/install-dependencies.sh installs it)")

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import spall_vtu  # noqa: E402

ENERGY_COLUMNS = ["kinetic translational", "kinetic rotational", "elastic", "external work", "dissipated",
                  "energy balance error"]
DISSIPATION_PREFIX = "dissipated: "


def read_history(directory):
    path = os.path.join(directory, "history.csv")
    if not os.path.isfile(path):
        sys.exit("%s: no history.csv: is it the output directory of a run?" % directory)
    with open(path) as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit("%s: history.csv has no row" % path)
    columns = list(rows[0].keys())
    values = {c: [float(r[c]) if r[c] not in ("", None) else math.nan for r in rows] for c in columns}
    return columns, values


def plot_energy(directory, values):
    time = [1e3 * t for t in values["time"]]
    figure, (ledger, split, error) = plt.subplots(1, 3, figsize=(15, 4))
    for column in ENERGY_COLUMNS[:-1]:
        if column in values:
            ledger.plot(time, values[column], label=column)
    ledger.set_xlabel("time [ms]")
    ledger.set_ylabel("energy [J]")
    ledger.legend(fontsize=8)
    ledger.grid(True)
    ledger.set_title("energy ledger")
    plot_dissipation_split(split, time, values)
    error.plot(time, values["energy balance error"], "r-")
    error.set_xlabel("time [ms]")
    error.set_ylabel("balance error [J]")
    error.grid(True)
    error.set_title("external work - (kinetic + elastic + dissipated)")
    figure.tight_layout()
    name = "report_energy.png"
    figure.savefig(os.path.join(directory, name), dpi=90)
    plt.close(figure)
    return name


def plot_dissipation_split(axis, time, values):
    """The dissipated energy by where it went, stacked: the mechanisms the run had."""
    kinds = [(c[len(DISSIPATION_PREFIX):], values[c]) for c in values
             if c.startswith(DISSIPATION_PREFIX) and any(v != 0. for v in values[c])]
    if kinds:
        axis.stackplot(time, [v for _, v in kinds], labels=[name for name, _ in kinds], alpha=0.8)
        axis.legend(fontsize=8, loc="upper left")
    else:
        axis.text(0.5, 0.5, "nothing dissipated", ha="center", va="center", transform=axis.transAxes)
    axis.set_xlabel("time [ms]")
    axis.set_ylabel("energy [J]")
    axis.grid(True)
    axis.set_title("dissipated, by mechanism")


def parts_of(columns):
    """History columns by part: the prefix before ': ' (dem, bars, bond, ...); the ledger's split is not a part."""
    parts = {}
    for column in columns:
        if ": " in column and not column.startswith(DISSIPATION_PREFIX):
            part, name = column.split(": ", 1)
            parts.setdefault(part, []).append((column, name))
    return parts


def plot_part(directory, part, columns, values):
    time = [1e3 * t for t in values["time"]]
    n = len(columns)
    across = min(4, n)
    down = (n + across - 1) // across
    figure, axes = plt.subplots(down, across, figsize=(3.6 * across, 2.6 * down), squeeze=False)
    for k, (column, name) in enumerate(columns):
        axis = axes[k // across][k % across]
        axis.plot(time, values[column], "b-", linewidth=1)
        axis.set_title(name, fontsize=9)
        axis.tick_params(labelsize=7)
        axis.grid(True)
        if k // across == down - 1:
            axis.set_xlabel("time [ms]", fontsize=8)
    for k in range(n, down * across):
        axes[k // across][k % across].axis("off")
    figure.tight_layout()
    name = "report_%s.png" % part.replace(" ", "_")
    figure.savefig(os.path.join(directory, name), dpi=80)
    plt.close(figure)
    return name


def plot_damage(directory):
    """The damage ratio of the DEs at the last frame, projected along x, y and z."""
    try:
        frame = spall_vtu.last_frame(directory)
    except SystemExit:
        return None, None
    points, fields = spall_vtu.read_particles(frame)
    if "damage ratio" not in fields or len(points) == 0:
        return None, None
    damage = fields["damage ratio"][:, 0]
    order = damage.argsort()  # damaged DEs drawn last, on top
    figure, axes = plt.subplots(1, 3, figsize=(14, 4.4))
    for axis, (a, b), seen in zip(axes, [(1, 2), (0, 2), (0, 1)], "xyz"):
        shown = axis.scatter(1e3 * points[order, a], 1e3 * points[order, b], c=damage[order], s=3,
                             cmap="inferno_r", vmin=0, vmax=0.5)
        axis.set_aspect("equal")
        axis.set_xlabel("xyz"[a] + " [mm]")
        axis.set_ylabel("xyz"[b] + " [mm]")
        axis.set_title("seen along " + seen)
    figure.colorbar(shown, ax=list(axes), label="damage ratio (broken / initial links)")
    name = "report_damage.png"
    figure.savefig(os.path.join(directory, name), dpi=90)
    plt.close(figure)
    return name, os.path.basename(frame)


def key_figures(summary):
    """The summary's figures a reader looks for first, as (label, value) pairs."""
    rows = [("scene", summary.get("scene")), ("status", summary.get("status")), ("ranks", summary.get("ranks")),
            ("steps", summary.get("steps")), ("time [s]", summary.get("time")), ("dt [s]", summary.get("dt")),
            ("time step factor", summary.get("time step factor")), ("wall time [s]", summary.get("wall time")),
            ("link updates per second", summary.get("link updates per second"))]
    energy = summary.get("energy", {})
    rows += [("energy: " + k, v) for k, v in energy.items()]
    for part in ("dem", "bars", "bond", "solid", "tie"):
        for k, v in summary.get(part, {}).items():
            if not isinstance(v, dict):
                rows.append((part + ": " + k, v))
    return [(label, value) for label, value in rows if value is not None]


def write_html(directory, summary, images, frame):
    figures = "\n".join('<h2>%s</h2>\n<img src="%s" alt="%s">' % (html.escape(title), html.escape(name),
                                                                     html.escape(title))
                        for title, name in images)
    table = "\n".join("<tr><td>%s</td><td>%s</td></tr>" % (html.escape(str(k)), html.escape(str(v)))
                      for k, v in key_figures(summary))
    note = "<p>Damage at frame <code>%s</code>.</p>" % html.escape(frame) if frame else ""
    page = """<!DOCTYPE html>
<html><head><meta charset="utf-8"><title>spall report: %s</title>
<style>body{font-family:sans-serif;max-width:1500px;margin:1em auto} img{max-width:100%%}
td{padding:2px 12px;border-bottom:1px solid #ddd;font-size:90%%}</style></head>
<body><h1>spall report: %s</h1>
<table>%s</table>
%s
%s
</body></html>
""" % (html.escape(summary.get("scene", directory)), html.escape(directory), table, note, figures)
    with open(os.path.join(directory, "report.html"), "w") as f:
        f.write(page)


def main(directory):
    columns, values = read_history(directory)
    summary_path = os.path.join(directory, "summary.json")
    summary = json.load(open(summary_path)) if os.path.isfile(summary_path) else {}
    images = [("energy", plot_energy(directory, values))]
    for part, part_columns in parts_of(columns).items():
        images.append((part, plot_part(directory, part, part_columns, values)))
    damage, frame = plot_damage(directory)
    if damage:
        images.append(("damage", damage))
    write_html(directory, summary, images, frame)
    print("report: %s/report.html (%d images)" % (directory, len(images)))


if __name__ == "__main__":
    if len(sys.argv) != 2 or sys.argv[1] in ("-h", "--help"):
        sys.exit(__doc__)
    main(sys.argv[1].rstrip("/"))
