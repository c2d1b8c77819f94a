"""What earlier runs of a results folder tell about the next one (its ledger.csv)."""
import csv
import os
import statistics


def find_ledger(run_dir, levels=4):
    """ledger.csv of the results folder that holds `run_dir` (R/STAGE/.../RUN_ID), or None."""
    d = os.path.abspath(run_dir)
    for _ in range(levels):
        d = os.path.dirname(d)
        p = os.path.join(d, "ledger.csv")
        if os.path.isfile(p):
            return p
    return None


def usual_end_time(ledger, container, min_runs=3):
    """Median simulated end time of the runs of `container` that stopped at rest, or None.

    For the engine's progress line only (`repose simulate --expect-end`): it never changes a
    result, so a ledger that is missing, unreadable or too short just leaves the line counting
    against max_time.
    """
    if not ledger or not os.path.isfile(ledger):
        return None
    try:
        with open(ledger, newline="") as f:
            ends = [float(r["end_time"]) for r in csv.DictReader(f)
                    if r.get("container") == container and r.get("stop_reason") == "at_rest"
                    and r.get("end_time")]
    except (OSError, KeyError, ValueError, csv.Error):
        return None
    return statistics.median(ends) if len(ends) >= min_runs else None
