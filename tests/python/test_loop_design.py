"""Checkpoint loop_design (workflow/scripts/write_loop_design.py) on Longdan No. 5's own
full-scale calibration (tests/data/loop_design: calibration.json and roots.json of the run of
2026-12-24): two measured angles, a refined calibration rejected at an interior point where the
two local surfaces' gradients are parallel (chi^2 15.6 on 1 dof). The loop must then hold the
parameter the angles determine least (mu_r here) and plan sensitivity runs, not call the
residual untestable; a calibration that verified, or one held at no bound whose test is exact,
plans none."""
import copy
import csv
import json
import os
import runpy

import pytest
from snakemake.io import InputFiles, Log, OutputFiles, Params, Wildcards

REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
DATA = os.path.join(REPO, "tests", "data", "loop_design")
SCRIPT = os.path.join(REPO, "workflow", "scripts", "write_loop_design.py")
CANDIDATES = {"size_std": 0.1, "wall_static_friction": 0.3, "cohesion": 500.0}


def run(tmp_path, calibration):
    cal = tmp_path / "calibration.json"
    cal.write_text(json.dumps(calibration))
    measured = tmp_path / "measured.csv"
    measured.write_text("container,observable,replicate,value,unit\n"
                        + "".join(f"{c},angle,{k},{v},deg\n" for c, v in
                                  (("acrylic_box", 22.7), ("aluminium_cylinder", 26.6))
                                  for k in (1, 2)))
    out = tmp_path / "loop"

    class Smk:
        rule = "loop_design"
        scriptdir = os.path.join(REPO, "workflow", "scripts")
        input = InputFiles(fromdict={"calibration": str(cal),
                                     "roots": os.path.join(DATA, "roots.json"),
                                     "measured": str(measured)})
        output = OutputFiles(fromdict={
            "root": str(out / "root.json"), "root_m": str(out / "root.json.manifest.json"),
            "design": str(out / "design.csv"),
            "design_m": str(out / "design.csv.manifest.json")})
        params = Params(fromdict={
            "variety": "longdan5", "containers": ["acrylic_box", "aluminium_cylinder"],
            "replicates": 5, "design_box": [0.1, 0.5, 0.01, 0.09], "pairs": 3,
            "steps": {"static_friction": 0.05, "rolling_friction": 0.02},
            "calibration_sensitivity": "surfaces", "candidates": CANDIDATES})
        wildcards = Wildcards(fromdict={})
        log = Log(fromdict={"log": str(tmp_path / "logs" / "design.log")})

    os.makedirs(out, exist_ok=True)
    runpy.run_path(SCRIPT, init_globals={"snakemake": Smk})
    with open(out / "design.csv") as f:
        return json.loads((out / "root.json").read_text()), list(csv.DictReader(f))


@pytest.fixture
def parallel():
    with open(os.path.join(DATA, "calibration_parallel.json")) as f:
        return json.load(f)


def test_a_rejection_on_parallel_gradients_holds_mu_r_and_plans_runs(tmp_path, parallel):
    assert parallel["final"]["test"]["free_parameters"] == 2 and parallel["final"]["test"]["dof"] == 1
    root, runs = run(tmp_path, parallel)
    assert root["testable"] is True
    # se 0.388 over a window 0.2 wide against 2.27 over 0.04: mu_r is the one the angles lack.
    assert root["held"] == ["rolling_friction"]
    assert "parallel gradients" in root["held_why"] and "rolling_friction" in root["held_why"]
    # One common-seed pair set per candidate and container (surfaces give mu_s, mu_r).
    assert len(runs) == len(CANDIDATES) * 2 * 3
    assert {r["parameter"] for r in runs} == set(CANDIDATES)


def test_a_verified_calibration_plans_no_runs(tmp_path, parallel):
    cal = copy.deepcopy(parallel)
    cal["final"]["verified"] = True
    root, runs = run(tmp_path, cal)
    assert root["testable"] is False and root["held"] == [] and runs == []


def test_an_exact_calibration_is_not_held(tmp_path, parallel):
    cal = copy.deepcopy(parallel)
    cal["final"]["test"].update(exact=True, rejected=False, dof=0, chi_square=0.0)
    root, runs = run(tmp_path, cal)
    assert root["testable"] is False and root["held"] == [] and runs == []


def test_the_wider_relative_uncertainty_is_the_one_held(tmp_path, parallel):
    cal = copy.deepcopy(parallel)
    cal["final"]["standard_errors"] = [0.9, 0.01]   # mu_s now the worse determined
    root, _ = run(tmp_path, cal)
    assert root["held"] == ["static_friction"]
