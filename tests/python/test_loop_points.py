"""The closing-the-loop stage's runs (repose_workflow/loop_points.py): the sensitivity runs at
the root and the verification seeds they are paired with, the runs after a recalibration round
and their ids and fresh seeds, fixed by the config alone, the synthetic cases' runs,
and a design table read back with numbers as numbers."""
import csv
import hashlib
import re

from repose_workflow import design_points as dp
from repose_workflow import loop_points as lp

CONTAINERS = ["acrylic_box", "aluminium_cylinder"]
ROOT = {"group": 2, "x1": 0.2, "x2": 0.05}
STEPS = {"static_friction": 0.15, "rolling_friction": 0.03}
CANDIDATES = {"size_std": 0.1, "cohesion": 2.0}


def digest_seed(key):
    """The 31 bits after the first of SHA-256(key), worked out from the digest's bits."""
    bits = "".join(f"{byte:08b}" for byte in hashlib.sha256(key.encode()).digest())
    return int(bits[1:32], 2)


def tag(x1, x2, effects=""):
    return hashlib.sha256(f"{x1!r}|{x2!r}|{effects}".encode()).hexdigest()[:8]


def sensitivity(**kw):
    args = dict(variety="v", root=ROOT, containers=CONTAINERS, pairs=2, steps=STEPS,
                candidates=CANDIDATES)
    args.update(kw)
    return lp.sensitivity_points(**args)


def test_each_sensitivity_run_steps_one_parameter_from_the_root():
    points = sensitivity()
    assert len(points) == 2 * 2 * 4
    assert all(set(p) == set(lp.LOOP_FIELDS) for p in points)
    assert {p["stage"] for p in points} == {"loop"}
    assert {p["root_group"] for p in points} == {2}
    by = {(p["container"], p["replicate"], p["parameter"]): p for p in points}
    assert len(by) == len(points)
    for c in CONTAINERS:
        for rep in (1, 2):
            s = by[(c, rep, "static_friction")]
            assert (s["static_friction"], s["rolling_friction"], s["effects"], s["delta"]) == \
                (0.2 + 0.15, 0.05, "", 0.15)
            r = by[(c, rep, "rolling_friction")]
            assert (r["static_friction"], r["rolling_friction"], r["effects"], r["delta"]) == \
                (0.2, 0.05 + 0.03, "", 0.03)
            e = by[(c, rep, "size_std")]
            assert (e["static_friction"], e["rolling_friction"], e["effects"], e["delta"]) == \
                (0.2, 0.05, "size_std=0.1", 0.1)
            assert by[(c, rep, "cohesion")]["effects"] == "cohesion=2.0"


def test_sensitivity_run_ids_name_root_parameter_point_and_replicate():
    points = sensitivity()
    ids = [p["run_id"] for p in points]
    assert ids[0] == f"acrylic_box-root2-static_friction-{tag(0.2 + 0.15, 0.05)}-1"
    assert f"aluminium_cylinder-root2-size_std-{tag(0.2, 0.05, 'size_std=0.1')}-2" in ids
    assert f"acrylic_box-root2-rolling_friction-{tag(0.2, 0.05 + 0.03)}-2" in ids
    assert all(re.fullmatch(r"(acrylic_box|aluminium_cylinder)-root2-"
                            r"(static_friction|rolling_friction|size_std|cohesion)-"
                            r"[0-9a-f]{8}-[12]", i) for i in ids)
    assert len(set(ids)) == len(ids)
    # A refinement's point is named by its label instead of root<g>.
    refined = sensitivity(root=dict(ROOT, group=3, label="refine3"))
    assert refined[0]["run_id"] == f"acrylic_box-refine3-static_friction-{tag(0.35, 0.05)}-1"
    assert {p["root_group"] for p in refined} == {3}


def test_sensitivity_runs_share_the_seed_of_the_verification_run_they_pair_with():
    points = sensitivity()
    verification = dp.verify_points("v", {"roots": [{"x1": 0.4, "x2": 0.4, "admissible": False},
                                                    {"x1": 0.2, "x2": 0.05, "admissible": True}]},
                                    CONTAINERS, 2)
    base = {(q["container"], q["replicate"]): q["seed"] for q in verification}
    for p in points:
        assert p["seed"] == base[(p["container"], p["replicate"])]
        assert p["seed"] == digest_seed(f"v|{p['container']}|0.200000|0.050000|{p['replicate']}")
    # Common random numbers within a pair, different seeds between pairs and containers.
    assert len({p["seed"] for p in points}) == 4


def test_sensitivity_runs_take_the_seeds_they_are_given():
    seeds = {(c, rep): 1000 * i + rep for i, c in enumerate(CONTAINERS) for rep in (1, 2)}
    points = sensitivity(seeds=seeds)
    assert all(p["seed"] == seeds[(p["container"], p["replicate"])] for p in points)


def test_without_steps_only_the_candidates_are_run():
    points = sensitivity(steps={}, pairs=1)
    assert [p["parameter"] for p in points] == ["size_std", "cohesion"] * 2
    assert all((p["static_friction"], p["rolling_friction"]) == (0.2, 0.05) for p in points)


AFTER = {"group": 2, "x1": 0.25, "x2": 0.04, "effects": "size_std=0.12"}


def test_after_runs_sit_at_the_rounds_point_with_its_effect():
    points = lp.after_points("v", AFTER, CONTAINERS, 3, 2)
    assert len(points) == 2 * 3
    assert all(set(p) == set(lp.LOOP_FIELDS) for p in points)
    assert [(p["container"], p["replicate"]) for p in points] == \
        [(c, k) for c in CONTAINERS for k in (1, 2, 3)]
    for p in points:
        assert (p["stage"], p["static_friction"], p["rolling_friction"], p["effects"]) == \
            ("after", 0.25, 0.04, "size_std=0.12")
        assert (p["root_group"], p["parameter"], p["delta"]) == (2, "", "")


def test_after_run_ids_are_fixed_by_the_config_alone():
    points = lp.after_points("v", AFTER, CONTAINERS, 3, 2)
    assert [p["run_id"] for p in points] == lp.after_run_ids(CONTAINERS, 3, 2) == \
        [f"{c}-after2-{k}" for c in CONTAINERS for k in (1, 2, 3)]
    # Another point of the same round is the same runs: its table, not its ids, holds the point.
    other = lp.after_points("v", dict(AFTER, x1=0.3, effects="size_std=0.13"), CONTAINERS, 3, 2)
    assert [(p["run_id"], p["seed"]) for p in other] == [(p["run_id"], p["seed"]) for p in points]
    assert [p["static_friction"] for p in other] == [0.3] * 6


def test_after_runs_have_fresh_seeds_of_their_own_round():
    points = lp.after_points("v", AFTER, CONTAINERS, 3, 2)
    for p in points:
        assert p["seed"] == digest_seed(f"v|{p['container']}|after2|0.000000|0.000000|"
                                        f"{p['replicate']}")
    seeds = {p["seed"] for p in points}
    assert len(seeds) == len(points)
    # Not the verification's seeds at the same point, nor another round's.
    verification = {dp.seed_for("v", c, 0.25, 0.04, k) for c in CONTAINERS for k in (1, 2, 3)}
    assert not seeds & verification
    assert not seeds & {p["seed"] for p in lp.after_points("v", AFTER, CONTAINERS, 3, 3)}


def test_after_runs_list_every_run_the_rounds_allow_with_its_round_and_seed():
    runs = lp.after_runs("v", CONTAINERS, 2, 3)
    assert list(runs) == [i for k in (1, 2, 3) for i in lp.after_run_ids(CONTAINERS, 2, k)]
    assert runs["aluminium_cylinder-after3-2"] == (
        "aluminium_cylinder", 3, 2, lp.after_seed("v", "aluminium_cylinder", 3, 2))
    for k in (1, 2, 3):  # each round's seeds are those its table is written with
        table = lp.after_points("v", AFTER, CONTAINERS, 2, k)
        assert [runs[p["run_id"]] for p in table] == \
            [(p["container"], k, p["replicate"], p["seed"]) for p in table]
    # A replicate or a round the config does not allow is no after-run.
    assert "acrylic_box-after1-3" not in runs and "acrylic_box-after4-1" not in runs


CASE = {"name": "hidden-size", "effect": "size_std", "theta": "0.1", "static_friction": "0.2",
        "rolling_friction": 0.05, "replicates": 2}


def test_synthetic_runs_carry_the_hidden_effect_and_seeds_of_their_own():
    points = lp.synthetic_points("v", CASE, CONTAINERS)
    assert [p["run_id"] for p in points] == ["hidden-size-acrylic_box-1",
                                             "hidden-size-acrylic_box-2",
                                             "hidden-size-aluminium_cylinder-1",
                                             "hidden-size-aluminium_cylinder-2"]
    assert all(set(p) == set(lp.LOOP_FIELDS) for p in points)
    for p in points:
        assert (p["stage"], p["static_friction"], p["rolling_friction"], p["effects"]) == \
            ("synthetic", 0.2, 0.05, "size_std=0.1")
        assert p["seed"] == digest_seed(f"v|synthetic|hidden-size|{p['container']}|0.200000|"
                                        f"0.050000|{p['replicate']}")
    design = {dp.seed_for("v", c, 0.2, 0.05, k) for c in CONTAINERS for k in (1, 2)}
    assert not {p["seed"] for p in points} & design
    other = lp.synthetic_points("v", dict(CASE, name="other"), CONTAINERS)
    assert not {p["seed"] for p in other} & {p["seed"] for p in points}


def test_a_synthetic_case_without_an_effect_has_none():
    points = lp.synthetic_points("v", dict(CASE, effect="none", theta=0), ["acrylic_box"])
    assert [p["effects"] for p in points] == ["", ""]
    assert lp.synthetic_points("v", dict(CASE, theta=1), ["acrylic_box"])[0]["effects"] == \
        "size_std=1.0"


def test_a_loop_table_reads_back_with_numbers_as_numbers(tmp_path):
    points = sensitivity() + lp.after_points("v", AFTER, CONTAINERS, 2, 1)
    path = tmp_path / "design.csv"
    with open(path, "w") as f:
        w = csv.DictWriter(f, fieldnames=lp.LOOP_FIELDS, lineterminator="\n")
        w.writeheader()
        w.writerows(points)
    back = lp.read_points(str(path))
    assert len(back) == len(points)
    for p, q in zip(points, back):
        assert (q["run_id"], q["container"], q["effects"], q["parameter"]) == \
            (p["run_id"], p["container"], p["effects"], p["parameter"])
        # Exactly the floats written, so a point's tag is the same when read back.
        assert q["static_friction"] == p["static_friction"]
        assert q["rolling_friction"] == p["rolling_friction"]
        assert type(q["replicate"]) is int and q["replicate"] == p["replicate"]
        assert type(q["seed"]) is int and q["seed"] == p["seed"]
        if q["stage"] == "loop":
            assert tag(q["static_friction"], q["rolling_friction"], q["effects"]) in q["run_id"]


def test_a_loop_tables_row_is_found_by_its_run_id(tmp_path):
    points = lp.after_points("v", AFTER, CONTAINERS, 2, 1)
    path = tmp_path / "design.csv"
    with open(path, "w") as f:
        w = csv.DictWriter(f, fieldnames=lp.LOOP_FIELDS, lineterminator="\n")
        w.writeheader()
        w.writerows(points)
    row = lp.design_row(str(path), "aluminium_cylinder-after1-2")
    assert (row["container"], row["replicate"], row["seed"], row["effects"]) == (
        "aluminium_cylinder", 2, points[-1]["seed"], "size_std=0.12")
    assert row["static_friction"] == 0.25
    assert lp.design_row(str(path), "aluminium_cylinder-after2-2") is None
