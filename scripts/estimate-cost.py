#!/usr/bin/python3
"""Says, before a workflow run starts, how many simulations it will make and about how long they
take on this machine.

    /usr/bin/python3 scripts/estimate-cost.py --cores N --results results/<variety> -- SNAKEMAKE_ARGS...

The count is Snakemake's own plan (a dry run with the same arguments): the simulate jobs it would
run now. The verification at the roots, the refinement rounds and the loop are planned by
checkpoints, so their runs are added once the runs before them are done; the line says so. The
time per simulation is the median `wall_time_s` of the runs the variety's ledger
(`results/<variety>/ledger.csv`) lists, made on this machine by an earlier invocation; without
one the time is not guessed. The wall time assumes `--cores / threads` simulations side by side.

It never stops the run it estimates: a dry run that fails is reported in one line (the real run
will give Snakemake's own message), and the exit code is 0.
"""
import argparse
import csv
import os
import re
import statistics
import subprocess
import sys


def planned_simulations(snakemake_args):
    """(simulate jobs, threads per job) from `snakemake -n -q`'s job stats, or None."""
    p = subprocess.run(["/usr/bin/snakemake", "-n", "-q", *snakemake_args],
                       capture_output=True, text=True)
    if p.returncode != 0:
        return None
    for line in (p.stdout + p.stderr).splitlines():
        m = re.match(r"^simulate\s+(\d+)\s+(\d+)\s+(\d+)\s*$", line)
        if m:
            return int(m.group(1)), int(m.group(3))
    return 0, 1


def earlier_wall_times(results):
    """wall_time_s of every run the variety's ledger lists ([] without a ledger)."""
    times = []
    try:
        with open(os.path.join(results, "ledger.csv"), newline="") as f:
            for row in csv.DictReader(f):
                try:
                    t = float(row.get("wall_time_s") or "nan")
                except ValueError:
                    continue
                if t > 0:
                    times.append(t)
    except OSError:
        pass
    return times


def minutes(seconds):
    return f"{seconds / 60:.0f} min" if seconds < 5400 else f"{seconds / 3600:.1f} h"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--cores", type=int, required=True)
    ap.add_argument("--results", required=True, help="results/<variety>")
    ap.add_argument("snakemake_args", nargs=argparse.REMAINDER)
    a = ap.parse_args(argv)
    args = a.snakemake_args[1:] if a.snakemake_args[:1] == ["--"] else a.snakemake_args
    plan = planned_simulations(args)
    if plan is None:
        print("estimate: the dry run failed, no estimate (the run below says why)")
        return 0
    n, threads = plan
    side_by_side = max(1, a.cores // max(1, threads))
    later = ("; the verification at the roots, any refinement rounds and the loop add theirs "
             "once their checkpoints run")
    if n == 0:
        print(f"estimate: no simulation to make now{later}")
        return 0
    times = earlier_wall_times(a.results)
    if not times:
        print(f"estimate: {n} simulations to make now{later}; no earlier run on this machine "
              f"({a.results}/ledger.csv) to time them by")
        return 0
    med = statistics.median(times)
    print(f"estimate: {n} simulations to make now{later}; at the median {med:.0f} s a run of "
          f"{len(times)} earlier runs here, {side_by_side} side by side: about "
          f"{minutes(n * med / side_by_side)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
