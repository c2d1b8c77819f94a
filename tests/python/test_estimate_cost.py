"""scripts/estimate-cost.py: the count comes from Snakemake's plan, the time from the variety's
ledger; without a ledger no time is guessed; a failed dry run is one line and exit 0."""
import importlib.util
import os

import pytest

REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
spec = importlib.util.spec_from_file_location("estimate_cost",
                                              os.path.join(REPO, "scripts", "estimate-cost.py"))
est = importlib.util.module_from_spec(spec)
spec.loader.exec_module(est)


@pytest.fixture
def results(tmp_path):
    d = tmp_path / "results" / "tiny"
    d.mkdir(parents=True)
    return d


def run(monkeypatch, capsys, results, plan, cores=4):
    monkeypatch.setattr(est, "planned_simulations", lambda args: plan)
    assert est.main(["--cores", str(cores), "--results", str(results), "--", "-j", "1"]) == 0
    return capsys.readouterr().out


def test_time_is_the_ledger_median_over_the_runs_side_by_side(monkeypatch, capsys, results):
    # 30, 60, 90 s: median 60; 10 runs, 4 cores at 2 threads: 2 side by side, 300 s = 5 min.
    (results / "ledger.csv").write_text("run_id,wall_time_s\na,30\nb,90\nc,60\nd,\ne,bad\n")
    out = run(monkeypatch, capsys, results, (10, 2))
    assert "10 simulations to make now" in out
    assert "median 60 s a run of 3 earlier runs here, 2 side by side: about 5 min" in out


def test_no_ledger_no_time(monkeypatch, capsys, results):
    out = run(monkeypatch, capsys, results, (90, 1))
    assert "90 simulations to make now" in out and "no earlier run" in out and "min" not in out


def test_nothing_to_make_and_a_failed_dry_run(monkeypatch, capsys, results):
    assert "no simulation to make now" in run(monkeypatch, capsys, results, (0, 1))
    assert "the dry run failed" in run(monkeypatch, capsys, results, None)


def test_the_job_stats_line_is_read(monkeypatch):
    class Done:
        returncode = 0
        stdout = "Job stats:\njob   count  min threads  max threads\nsimulate   90   1   2\n"
        stderr = ""
    monkeypatch.setattr(est.subprocess, "run", lambda *a, **k: Done)
    assert est.planned_simulations([]) == (90, 2)
