"""The strengths theta a recalibration may move an effect to: what `repose prepare --effect`
accepts (`repose effects`), an exclusive bound moved just inside, and within the candidate's
optional limit |theta| <= L (loop.candidates; config STRENGTH_LIMITS). A step held in the design
box keeps its strength in this range (`repose discrepancy --strength-range`), and the
recalibration clamps to it what an unbounded step leaves outside.

A switch (`"switch": true` in `repose effects`, a rolling model) is off at its lower end and on
at its upper, nothing between: its step in the box sets it on (`--switch`), and an unbounded
step is rounded to the nearer end."""
import functools
import json
import subprocess
import sys


@functools.lru_cache(maxsize=None)
def engine_effects(engine):
    """{name: entry of `repose effects`}."""
    return {e["name"]: e for e in json.loads(subprocess.run(
        [engine, "effects"], check=True, capture_output=True, text=True).stdout)}


def switches(engine, names):
    """The names among ``names`` that the engine lists as switches."""
    listed = engine_effects(engine)
    return {name for name in names if listed.get(name, {}).get("switch", False)}


def strength_ranges(engine, names, limits, rule):
    """{name: (lower, upper)} for every name, None where a side is unbounded; stops the job,
    naming ``rule``, for an effect the engine does not know."""
    listed = engine_effects(engine)

    def inside(bound, inclusive, direction):
        if bound is None or inclusive:
            return bound
        return bound + direction * 1e-6 * max(1.0, abs(bound))

    out = {}
    for name in names:
        e = listed.get(name)
        if e is None:
            sys.exit(f"{rule}: the engine knows no effect '{name}' (repose effects)")
        lo = inside(e["lower"], e["lower_inclusive"], +1)
        hi = inside(e["upper"], e["upper_inclusive"], -1)
        if name in limits:
            limit = float(limits[name])
            lo = -limit if lo is None else max(lo, -limit)
            hi = limit if hi is None else min(hi, limit)
        out[name] = (lo, hi)
    return out


def range_option(name, bounds):
    """``NAME=LO,HI`` for --strength-range, an unbounded side left empty; None when both are."""
    lo, hi = bounds
    if lo is None and hi is None:
        return None
    return f"{name}={'' if lo is None else repr(lo)},{'' if hi is None else repr(hi)}"
