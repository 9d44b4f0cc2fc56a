#!/usr/bin/env python3
"""Compares two runs of one scene (e.g. np = 1 and np = 2): their history.csv must
agree to a relative tolerance (1e-10 of each column's largest magnitude, by default;
for the energy balance error and the split of the dissipated energy, of the largest
energy term)
and the counts of their summary.json (DEs, links, fragments, checksums) exactly.
Optional bounds on the second run's redistributions and repartitions make sure the
parallel machinery was exercised. Exit status 0 when they agree, 1 otherwise."""
import argparse
import csv
import json
import os
import re
import sys

ENERGY_TERMS = ("kinetic translational", "kinetic rotational", "elastic", "external work",
                "dissipated")


def read_history(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    return rows[0], [[float(v) for v in row] for row in rows[1:]]


def compare_histories(a, b, tolerance):
    head_a, rows_a = read_history(a)
    head_b, rows_b = read_history(b)
    problems = []
    if head_a != head_b:
        return ["columns differ: %s vs %s" % (head_a, head_b)]
    if len(rows_a) != len(rows_b):
        return ["%d rows vs %d rows" % (len(rows_a), len(rows_b))]
    worst = 0.
    energy = [head_a.index(n) for n in ENERGY_TERMS if n in head_a]
    largest = [max([abs(r[c]) for r in rows_a] + [1e-300]) for c in range(len(head_a))]
    for c, name in enumerate(head_a):
        # The components of a vector (columns "... x", "... y", "... z") share its scale:
        # a component that stays zero differs only by round-off of the others.
        stem = name[:-2] if name[-2:] in (" x", " y", " z") else name
        scale = max(largest[k] for k, other in enumerate(head_a)
                    if other == name or (other[-2:] in (" x", " y", " z") and other[:-2] == stem))
        if name in ("energy balance error", "dissipated") or name.startswith("dissipated: "):
            # A difference of the energy terms, or a share of the dissipated energy (the
            # bars' plastic work is a difference of works, round-off while they stay
            # elastic): its round-off is relative to the energy terms.
            scale = max([scale] + [abs(r[e]) for r in rows_a for e in energy])
        for k, (ra, rb) in enumerate(zip(rows_a, rows_b)):
            error = abs(ra[c] - rb[c]) / scale
            worst = max(worst, error)
            if error > tolerance:
                problems.append("row %d, column '%s': %r vs %r (relative %.3g)"
                                % (k + 1, name, ra[c], rb[c], error))
                break
    print("histories: %d rows x %d columns, largest relative difference %.3g"
          % (len(rows_a), len(head_a), worst))
    return problems


def exact_counts(summary):
    dem = summary.get("dem", {})
    counts = {k: dem.get(k) for k in ("DEs", "cohesive links", "active contacts")}
    parallel = dem.get("parallel", {})
    for k in ("link checksum", "DE id checksum"):
        counts[k] = parallel.get(k)
    fragments = dem.get("fragments", {})
    counts["fragments"] = fragments.get("count")
    for name, f in sorted(fragments.items()):
        if isinstance(f, dict):
            counts["fragment " + name + " DEs"] = f.get("DEs")
    return counts


def pieces_count(directory, stem, attribute):
    """Sum of @attribute over the pieces of the last frame of stem.pvd (None if absent)."""
    pvd = os.path.join(directory, stem + ".pvd")
    if not os.path.exists(pvd):
        return None
    last = re.findall(r'file="([^"]+)"', open(pvd).read())[-1]
    pieces = re.findall(r'<Piece Source="([^"]+)"', open(os.path.join(directory, last)).read())
    total = 0
    for piece in pieces:
        with open(os.path.join(directory, piece), "rb") as f:
            head = f.read(4096).decode("latin-1")
        total += int(re.search(attribute + r'="(\d+)"', head).group(1))
    return total, len(pieces)


def check_pieces(directory, summary, problems):
    """The parallel VTU pieces together hold every DE once (and every link once)."""
    dem = summary.get("dem", {})
    for stem, attribute, expected in (("particles", "NumberOfPoints", dem.get("DEs")),
                                      ("links", "NumberOfCells", dem.get("cohesive links"))):
        found = pieces_count(directory, stem, attribute)
        if found is None:
            continue
        print("%s: %d pieces, %s %d" % (stem, found[1], attribute, found[0]))
        if found[0] != expected:
            problems.append("%s pieces hold %d, summary says %s" % (stem, found[0], expected))


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("first")
    parser.add_argument("second")
    parser.add_argument("--tolerance", type=float, default=1e-10)
    parser.add_argument("--min-redistributions", type=int, default=0)
    parser.add_argument("--min-repartitions", type=int, default=0)
    parser.add_argument("--min-migrations", type=int, default=0)
    parser.add_argument("--max-imbalance", type=float, default=0.,
                        help="largest load imbalance (max/mean over the ranks) of the second run at its end")
    args = parser.parse_args()
    problems = compare_histories(args.first + "/history.csv", args.second + "/history.csv",
                                 args.tolerance)
    with open(args.first + "/summary.json") as f:
        first = json.load(f)
    with open(args.second + "/summary.json") as f:
        second = json.load(f)
    ca, cb = exact_counts(first), exact_counts(second)
    for key in ca:
        if ca[key] != cb[key]:
            problems.append("summary '%s': %r vs %r" % (key, ca[key], cb[key]))
    eigen_a, eigen_b = first.get("power iteration"), second.get("power iteration")
    if eigen_a or eigen_b:
        a, b = (eigen_a or {}).get("omega max", 0.), (eigen_b or {}).get("omega max", 0.)
        print("power iteration: omega max %r vs %r" % (a, b))
        if abs(a - b) > 1e-8 * abs(a):
            problems.append("power iteration: omega max %r vs %r" % (a, b))
    check_pieces(args.second, second, problems)
    print("summary counts: %s" % ", ".join("%s %s" % (k, v) for k, v in cb.items() if v is not None))
    # The DEs' redistributions and migrations, and the scene's repartitions of the mesh.
    parallel = dict(second.get("dem", {}).get("parallel", {}))
    parallel.update(second.get("parallel", {}))
    for key, bound in (("redistributions", args.min_redistributions),
                       ("repartitions", args.min_repartitions),
                       ("DE migrations", args.min_migrations)):
        value = parallel.get(key, 0)
        print("second run: %s = %s" % (key, value))
        if value < bound:
            problems.append("second run: %s = %s, expected at least %d" % (key, value, bound))
    if args.max_imbalance > 0.:
        imbalance = second.get("parallel", {}).get("load imbalance (max/mean)", float("inf"))
        print("second run: load imbalance %s" % imbalance)
        if imbalance > args.max_imbalance:
            problems.append("second run: load imbalance %s, expected at most %s" % (imbalance, args.max_imbalance))
    for p in problems:
        print("MISMATCH: " + p, file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
