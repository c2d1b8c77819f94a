"""Runs of the closing-the-loop stage (docs/discrepancy.md, docs/workflow.md).

Sensitivity runs (stage "loop") sit at the root the loop works at, one parameter stepped at a
time, each paired with a verification run of that root by sharing its seed (common random
numbers: the pair differs only by the step, so the difference is the sensitivity, not the
scatter between seeds). Run ids: ``<container>-root<g>-<parameter>-<tag>-<replicate>``, tag
``point_tag`` of the run's point (design_points.py says why).

Runs after recalibration (stage "after") sit at the point that round ``k`` of recalibration
reached, with the chosen effect on. Their ids, ``<container>-after<k>-<replicate>``, are fixed by
the config alone (``after_run_ids``), so the workflow knows them when it is parsed; the point is
not in the id but in the round's table (``loop/round<k>/design.csv``), which the run's prepare
job reads as an input (``design_row``): a remade round re-prepares its runs by Snakemake's own
re-run test, under the same ids.
They are a fresh check, so their seeds are new and, like the ids, a function of the container,
the round and the replicate only: ``seed_for`` of the container with an "after<k>" suffix at
(0, 0).

``effects`` is the run's ``repose prepare --effect`` list as "name=value" joined by ";".
"""
from .design_points import point_tag, seed_for

LOOP_FIELDS = ["run_id", "stage", "container", "static_friction", "rolling_friction",
               "replicate", "seed", "root_group", "parameter", "delta", "effects"]


def sensitivity_points(variety, root, containers, pairs, steps, candidates, seeds=None):
    """root: {"group", "label", "x1", "x2"}; steps: calibration parameter -> step; candidates:
    effect -> plausible step (its theta); seeds: (container, replicate) -> the seed of the base
    run each is paired with (default: the paper's verification seed at the root)."""
    points = []
    params = [(name, delta) for name, delta in steps.items()] + list(candidates.items())
    label = root.get("label", f"root{root['group']}")
    for container in containers:
        for rep in range(1, pairs + 1):
            seed = (seeds[(container, rep)] if seeds is not None
                    else seed_for(variety, container, root["x1"], root["x2"], rep))
            for name, delta in params:
                x1, x2, effects = root["x1"], root["x2"], ""
                if name == "static_friction":
                    x1 += delta
                elif name == "rolling_friction":
                    x2 += delta
                else:
                    effects = f"{name}={delta!r}"
                points.append({
                    "run_id": f"{container}-{label}-{name}-"
                              f"{point_tag(x1, x2, effects)}-{rep}",
                    "stage": "loop", "container": container,
                    "static_friction": x1, "rolling_friction": x2, "replicate": rep,
                    "seed": seed, "root_group": root["group"], "parameter": name,
                    "delta": delta, "effects": effects,
                })
    return points


def after_run_id(container, round_, replicate):
    return f"{container}-after{round_}-{replicate}"


def after_seed(variety, container, round_, replicate):
    return seed_for(variety, f"{container}|after{round_}", 0.0, 0.0, replicate)


def after_run_ids(containers, replicates, round_):
    """Round ``round_``'s run ids, containers outermost, in the order of its design.csv."""
    return [after_run_id(c, round_, rep) for c in containers for rep in range(1, replicates + 1)]


def after_points(variety, point, containers, replicates, round_):
    """point: {"group", "x1", "x2", "effects"} after round ``round_`` of recalibration."""
    points = []
    for container in containers:
        for rep in range(1, replicates + 1):
            points.append({
                "run_id": after_run_id(container, round_, rep),
                "stage": "after",
                "container": container,
                "static_friction": point["x1"], "rolling_friction": point["x2"],
                "replicate": rep, "seed": after_seed(variety, container, round_, rep),
                "root_group": point["group"], "parameter": "", "delta": "",
                "effects": point["effects"],
            })
    return points


def after_runs(variety, containers, replicates, rounds):
    """{run_id: (container, round, replicate, seed)} of every after-run that ``rounds`` rounds
    may make: the workflow looks a run up here, by the id it knows at parse time."""
    return {after_run_id(c, k, rep): (c, k, rep, after_seed(variety, c, k, rep))
            for k in range(1, rounds + 1) for c in containers for rep in range(1, replicates + 1)}


def synthetic_points(variety, case, containers):
    """Runs that make a synthetic case's measured data: the hidden effect at theta, at the case's
    mu_s, mu_r; seeds of their own. Run ids: ``<case>-<container>-<replicate>``."""
    effects = "" if case["effect"] == "none" else f"{case['effect']}={float(case['theta'])!r}"
    x1, x2 = float(case["static_friction"]), float(case["rolling_friction"])
    return [{"run_id": f"{case['name']}-{container}-{rep}", "stage": "synthetic",
             "container": container, "static_friction": x1, "rolling_friction": x2,
             "replicate": rep,
             "seed": seed_for(f"{variety}|synthetic|{case['name']}", container, x1, x2, rep),
             "root_group": "", "parameter": "", "delta": "", "effects": effects}
            for container in containers for rep in range(1, case["replicates"] + 1)]


def design_row(path, run_id):
    """The row of ``run_id`` in a loop table (read_points), or None."""
    return next((p for p in read_points(path) if p["run_id"] == run_id), None)


def read_points(path):
    """A design table back as points with numbers as numbers."""
    import csv
    out = []
    with open(path) as f:
        for r in csv.DictReader(f):
            r["static_friction"] = float(r["static_friction"])
            r["rolling_friction"] = float(r["rolling_friction"])
            r["replicate"] = int(r["replicate"])
            r["seed"] = int(r["seed"])
            out.append(r)
    return out
