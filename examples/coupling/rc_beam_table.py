#!/usr/bin/python3
"""The RC beam three ways (examples/coupling/README.md): midspan deflection, first
period and wall time of each run, and the errors against all DEM.

usage: rc_beam_table.py DEM_RUN COUPLED_RUN FE_RUN

Only the standard library: it runs under any Python 3."""
import csv
import json
import sys

RAMP_END = 7e-3  # s: the load's ramp (the scenes' Point load), then the beam is free


def midspan (run):
    """Times and midspan deflections of a run's history after the ramp."""
    with open (run + "/history.csv") as f:
        rows = list (csv.reader (f))
    column = next (i for i, name in enumerate (rows[0]) if name.endswith (": midspan"))
    data = [(float (r[0]), float (r[column])) for r in rows[1:]]
    return [(t, u) for t, u in data if t > RAMP_END + 5e-4]


def deflection_and_period (run):
    """The free oscillation after the ramp (about one period in 15 ms): the static
    deflection as the mean of its first extreme and the next one of the other sign
    about it, and the period as twice the time between them."""
    history = midspan (run)
    # The first extreme: the largest deflection before the beam turns back.
    first = min (range (len (history) // 2), key = lambda k: history[k][1])
    second = max (range (first, len (history)), key = lambda k: history[k][1])
    (t0, u0), (t1, u1) = history[first], history[second]
    return 0.5 * (u0 + u1), 2. * (t1 - t0)


def wall_time (run):
    with open (run + "/summary.json") as f:
        return json.load (f)["wall time"]


def main ():
    if len (sys.argv) != 4:
        sys.exit (__doc__)
    names = ["all DEM", "DEM in the middle third, FE far field", "all FE, bar welded"]
    results = [deflection_and_period (run) + (wall_time (run),) for run in sys.argv[1:]]
    reference = results[0]
    print ("| run | midspan deflection [mm] | first period [ms] | wall time [s] | deflection vs all DEM | period vs all DEM |")
    print ("|---|---|---|---|---|---|")
    for name, (u, period, seconds) in zip (names, results):
        print ("| %s | %.4f | %.4f | %.0f | %+.2f %% | %+.2f %% |" % (
            name, -1e3 * u, 1e3 * period, seconds, 100. * (u / reference[0] - 1.), 100. * (period / reference[1] - 1.)))


main ()
