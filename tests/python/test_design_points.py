"""The experimental design's run ids and seeds (repose_workflow/design_points.py): the seed
formula of docs/workflow.md "Run ids and seeds", the design's and the verification's run ids,
the point tag that keeps one id from naming two points, and the guard that stops on a run
made with another seed."""
import hashlib
import json
import re

import pytest

from repose_workflow import design_points as dp

DESIGN = {"containers": ["acrylic_box", "aluminium_cylinder"],
          "static_friction": [0.1, 0.3, 0.5], "rolling_friction": [0.01, 0.05],
          "replicates": 2}


def digest_seed(key):
    """The seed worked out from the digest's bits, not the module's arithmetic: the 31 bits
    after the first of SHA-256(key) (that is, its first four bytes with the top bit cleared)."""
    bits = "".join(f"{byte:08b}" for byte in hashlib.sha256(key.encode()).digest())
    return int(bits[1:32], 2)


def roots(*entries):
    return {"roots": [{"x1": x1, "x2": x2, "admissible": ok} for x1, x2, ok in entries]}


def test_the_seed_is_the_documented_hash_of_what_the_run_is():
    key = "paper|aluminium_cylinder|0.300000|0.050000|2"
    assert dp.seed_for("paper", "aluminium_cylinder", 0.3, 0.05, 2) == digest_seed(key)
    # Pinned, so that a change of the formula (every existing run's seed) cannot pass unseen.
    assert dp.seed_for("paper", "aluminium_cylinder", 0.3, 0.05, 2) == 801999311


def test_the_seed_reads_the_factors_to_six_decimals():
    seed = dp.seed_for("v", "acrylic_box", 0.3, 0.05, 1)
    assert dp.seed_for("v", "acrylic_box", 0.3000000004, 0.0500000004, 1) == seed
    assert dp.seed_for("v", "acrylic_box", 0.300001, 0.05, 1) != seed
    assert dp.seed_for("v", "acrylic_box", 0.3, 0.050001, 1) != seed
    # An integer level in the config is the same run as its float.
    assert dp.seed_for("v", "acrylic_box", 0, 1, 1) == dp.seed_for("v", "acrylic_box", 0.0, 1.0, 1)


def test_the_seed_changes_with_each_part_of_the_run_and_fits_31_bits():
    base = ("v", "acrylic_box", 0.3, 0.05, 1)
    variants = [("w",) + base[1:], ("v", "aluminium_cylinder") + base[2:],
                base[:2] + (0.1,) + base[3:], base[:3] + (0.01, 1), base[:4] + (2,)]
    seeds = [dp.seed_for(*base)] + [dp.seed_for(*v) for v in variants]
    assert len(set(seeds)) == len(seeds)
    assert all(0 <= s < 2 ** 31 for s in seeds)


def test_the_design_is_the_full_factorial_containers_outermost():
    points = dp.design_points("v", DESIGN)
    assert len(points) == 2 * 3 * 2 * 2
    order = [(p["container"], p["static_friction"], p["rolling_friction"], p["replicate"])
             for p in points]
    assert order == [(c, s, r, k) for c in DESIGN["containers"]
                     for s in DESIGN["static_friction"] for r in DESIGN["rolling_friction"]
                     for k in (1, 2)]
    assert all(set(p) == set(dp.FIELDS) for p in points)
    assert {p["stage"] for p in points} == {"runs"}
    assert {p["root_group"] for p in points} == {""}


def test_design_run_ids_name_container_factors_and_replicate():
    points = dp.design_points("v", DESIGN)
    ids = [p["run_id"] for p in points]
    assert "aluminium_cylinder-s0.300-r0.050-2" in ids
    assert ids[0] == "acrylic_box-s0.100-r0.010-1"
    assert all(re.fullmatch(r"(acrylic_box|aluminium_cylinder)-s\d\.\d{3}-r\d\.\d{3}-[12]", i)
               for i in ids)
    assert len(set(ids)) == len(ids)


def test_every_design_run_has_its_own_seed_from_the_formula():
    points = dp.design_points("v", DESIGN)
    for p in points:
        key = (f"v|{p['container']}|{p['static_friction']:.6f}|{p['rolling_friction']:.6f}|"
               f"{p['replicate']}")
        assert p["seed"] == digest_seed(key)
    assert len({p["seed"] for p in points}) == len(points)
    assert not {p["seed"] for p in points} & {p["seed"] for p in dp.design_points("w", DESIGN)}


def test_adding_levels_or_replicates_keeps_every_existing_run_and_seed():
    small = {p["run_id"]: p["seed"] for p in dp.design_points("v", DESIGN)}
    bigger = dict(DESIGN, static_friction=[0.05] + DESIGN["static_friction"] + [0.7],
                  rolling_friction=DESIGN["rolling_friction"] + [0.09], replicates=4)
    big = {p["run_id"]: p["seed"] for p in dp.design_points("v", bigger)}
    assert len(big) == 2 * 5 * 3 * 4
    assert {k: big[k] for k in small} == small


def test_the_point_tag_is_eight_hex_digits_of_the_points_hash():
    assert dp.point_tag(0.2, 0.05) == hashlib.sha256(b"0.2|0.05|").hexdigest()[:8]
    assert dp.point_tag(0.2, 0.05) == "583064e9"
    assert dp.point_tag(0.2, 0.05, "size_std=0.1") == \
        hashlib.sha256(b"0.2|0.05|size_std=0.1").hexdigest()[:8]
    assert re.fullmatch(r"[0-9a-f]{8}", dp.point_tag(0.123, 0.0456, "cohesion=1.5"))


def test_the_point_tag_tells_apart_points_the_design_id_would_not():
    tag = dp.point_tag(0.2, 0.05)
    # Past the design id's three decimals and the seed's six: the tag reads mu to 17 digits.
    assert dp.point_tag(0.2 + 1e-9, 0.05) != tag
    assert dp.point_tag(0.2, 0.05 + 1e-9) != tag
    assert dp.point_tag(0.2, 0.05, "size_std=0.1") != tag
    assert dp.point_tag(0.2, 0.05, "size_std=0.2") != dp.point_tag(0.2, 0.05, "size_std=0.1")
    assert dp.point_tag(0.05, 0.2) != tag


def test_verification_runs_every_admissible_root_in_every_container():
    r = roots((0.418, 0.405, False), (0.2, 0.05, True), (0.142, 0.01, True))
    points = dp.verify_points("v", r, ["acrylic_box", "aluminium_cylinder"], 3)
    assert len(points) == 2 * 2 * 3
    # g is the root's position in roots.json, counting the inadmissible ones skipped.
    assert [p["root_group"] for p in points] == [2] * 6 + [3] * 6
    assert {p["stage"] for p in points} == {"verify"}
    assert all(set(p) == set(dp.FIELDS) for p in points)
    assert [(p["container"], p["replicate"]) for p in points[:6]] == \
        [(c, k) for c in ("acrylic_box", "aluminium_cylinder") for k in (1, 2, 3)]
    assert {(p["static_friction"], p["rolling_friction"]) for p in points[6:]} == {(0.142, 0.01)}


def test_verification_run_ids_carry_the_root_group_and_the_points_tag():
    r = roots((0.418, 0.405, False), (0.2, 0.05, True))
    points = dp.verify_points("v", r, ["acrylic_box"], 2)
    assert [p["run_id"] for p in points] == [f"acrylic_box-root2-{dp.point_tag(0.2, 0.05)}-1",
                                             f"acrylic_box-root2-{dp.point_tag(0.2, 0.05)}-2"]
    assert points[0]["run_id"] == "acrylic_box-root2-583064e9-1"
    # A root that moves keeps its group but gets new runs: one id never names two points.
    moved = dp.verify_points("v", roots((0.418, 0.405, False), (0.2000001, 0.05, True)),
                             ["acrylic_box"], 2)
    assert not {p["run_id"] for p in moved} & {p["run_id"] for p in points}


def test_verification_seeds_follow_the_formula_at_the_root():
    r = roots((0.2, 0.05, True))
    points = dp.verify_points("v", r, ["acrylic_box", "aluminium_cylinder"], 2)
    for p in points:
        assert p["seed"] == digest_seed(f"v|{p['container']}|0.200000|0.050000|{p['replicate']}")
    assert len({p["seed"] for p in points}) == 4
    assert [p["seed"] for p in dp.verify_points("v", r, ["acrylic_box", "aluminium_cylinder"],
                                                2)] == [p["seed"] for p in points]


def test_no_admissible_root_means_no_verification_runs():
    assert dp.verify_points("v", roots((0.4, 0.4, False)), ["acrylic_box"], 3) == []
    assert dp.verify_points("v", {"roots": []}, ["acrylic_box"], 3) == []


def run_folder(tmp_path, content):
    folder = tmp_path / "acrylic_box-root1-583064e9-1"
    folder.mkdir()
    if content is not None:
        (folder / "run.json").write_text(content)
    return str(folder / "measurement.json")


POINT = {"run_id": "acrylic_box-root1-583064e9-1", "seed": "1234"}  # as read from a CSV table


def test_a_run_made_with_the_designs_seed_passes(tmp_path):
    path = run_folder(tmp_path, json.dumps({"seed": 1234, "container": "acrylic_box"}))
    assert dp.made_as_designed(POINT, path, "round_runs") is None
    assert dp.made_as_designed(dict(POINT, seed=1234), path, "round_runs") is None


def test_a_run_with_another_seed_stops_naming_the_run_and_both_seeds(tmp_path):
    path = run_folder(tmp_path, json.dumps({"seed": 4321}))
    with pytest.raises(SystemExit) as e:
        dp.made_as_designed(POINT, path, "loop_tables")
    message = str(e.value)
    assert message.startswith("loop_tables: ")
    assert "run.json" in message and "4321" in message and "1234" in message
    assert POINT["run_id"] in message and "stale run" in message


def test_a_run_json_without_a_seed_stops(tmp_path):
    path = run_folder(tmp_path, json.dumps({"container": "acrylic_box"}))
    with pytest.raises(SystemExit, match="field 'seed': None"):
        dp.made_as_designed(POINT, path, "collect_verification")


@pytest.mark.parametrize("content", [None, "{not json"])
def test_a_missing_or_unreadable_run_json_stops(tmp_path, content):
    path = run_folder(tmp_path, content)
    with pytest.raises(SystemExit, match=r"^round_runs: .*run\.json: not readable JSON"):
        dp.made_as_designed(POINT, path, "round_runs")


def test_a_run_json_that_is_not_an_object_stops_naming_it(tmp_path):
    path = run_folder(tmp_path, json.dumps([1234]))
    with pytest.raises(SystemExit, match=r"^measure: .*run\.json: expected a JSON object, found list"):
        dp.made_as_designed(POINT, path, "measure")
