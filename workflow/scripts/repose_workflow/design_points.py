"""The experimental design: run ids and seeds (used by the Snakefile and by the rules' scripts).

A run id names the container, the two factors and the replicate, so it is stable across
invocations and readable in a file listing: ``aluminium_cylinder-s0.300-r0.050-2``.
A verification run is ``<container>-root<g>-<tag>-<replicate>`` with g the root group's number
in roots.json and tag ``point_tag`` of its point. The runs that checkpoints lay out
(verification, the loop's) carry their point in their id because their params are read from a
checkpoint's table: when an analysis change moves a root or a recalibration round, Snakemake
7.21 does not always re-evaluate the params of runs laid out by a checkpoint downstream of
another (the second round's runs kept the first method's points: docs/workflow.md), so the same
id must never name two points.

The seed is a pure function of what the run is:
    seed = the first 4 bytes of SHA-256("<variety>|<container>|<mu_s:.6f>|<mu_r:.6f>|<replicate>"),
           read big-endian, with the top bit cleared (0 <= seed < 2**31)
so adding replicates or levels never changes an existing run's seed, and two design runs share
a seed only if they are the same run (a loop's sensitivity runs share the seed of the
verification run they pair with, on purpose: loop_points.py).
"""
import hashlib
import json
import os

FIELDS = ["run_id", "stage", "container", "static_friction", "rolling_friction", "replicate",
          "seed", "root_group"]


def seed_for(variety, container, static_friction, rolling_friction, replicate):
    key = f"{variety}|{container}|{static_friction:.6f}|{rolling_friction:.6f}|{replicate}"
    return int.from_bytes(hashlib.sha256(key.encode()).digest()[:4], "big") & 0x7FFFFFFF


def point_tag(static_friction, rolling_friction, effects=""):
    """8 hex digits of SHA-256 of a run's point (mu_s, mu_r to 17 digits, and its effects)."""
    key = f"{static_friction!r}|{rolling_friction!r}|{effects}"
    return hashlib.sha256(key.encode()).hexdigest()[:8]


def design_points(variety, design):
    """Full factorial of the config's ``design`` block, containers outermost."""
    points = []
    for container in design["containers"]:
        for mu_s in design["static_friction"]:
            for mu_r in design["rolling_friction"]:
                for rep in range(1, design["replicates"] + 1):
                    points.append({
                        "run_id": f"{container}-s{mu_s:.3f}-r{mu_r:.3f}-{rep}",
                        "stage": "runs",
                        "container": container,
                        "static_friction": float(mu_s),
                        "rolling_friction": float(mu_r),
                        "replicate": rep,
                        "seed": seed_for(variety, container, mu_s, mu_r, rep),
                        "root_group": "",
                    })
    return points


def verify_points(variety, roots, containers, replicates):
    """Verification runs: every admissible root group of roots.json, in both containers."""
    points = []
    for g, root in enumerate(roots["roots"], start=1):
        if not root["admissible"]:
            continue
        for container in containers:
            for rep in range(1, replicates + 1):
                points.append({
                    "run_id": f"{container}-root{g}-"
                              f"{point_tag(float(root['x1']), float(root['x2']))}-{rep}",
                    "stage": "verify",
                    "container": container,
                    "static_friction": float(root["x1"]),
                    "rolling_friction": float(root["x2"]),
                    "replicate": rep,
                    "seed": seed_for(variety, container, root["x1"], root["x2"], rep),
                    "root_group": g,
                })
    return points


def made_as_designed(point, measurement_path, rule):
    """Stops the job when the run beside ``measurement_path`` was not made with the design's
    seed: a run kept from another point under the same id would be read as this one."""
    run_file = os.path.join(os.path.dirname(measurement_path), "run.json")
    try:
        with open(run_file) as f:
            run = json.load(f)
    except (OSError, ValueError) as e:
        raise SystemExit(f"{rule}: {run_file}: not readable JSON ({e}): remove the run's folder "
                         "and run the workflow again")
    if not isinstance(run, dict):
        raise SystemExit(f"{rule}: {run_file}: expected a JSON object, found "
                         f"{type(run).__name__}: remove the run's folder and run the workflow again")
    seed = run.get("seed")
    if seed != int(point["seed"]):
        raise SystemExit(f"{rule}: {run_file}: field 'seed': {seed}, but the design gives run "
                         f"{point['run_id']} seed {point['seed']}: a stale run; remove its "
                         "folder and run the workflow again")
