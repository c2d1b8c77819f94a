"""The experiment registry (repose_workflow/experiments.py) on small made-up result trees: what
an invocation records, the snapshot, list/show/diff, and bad input (unknown id, damaged
database: exit 2, nothing changed)."""
import datetime
import json
import os
import sqlite3
import subprocess
import sys

import pytest

from repose_workflow import experiments as ex

REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
CLI = os.path.join(REPO, "scripts", "experiments.py")
UTC = datetime.timezone.utc
T0 = datetime.datetime(2026, 12, 22, 10, 0, 0, tzinfo=UTC)
CONTAINERS = ["acrylic_box", "aluminium_cylinder"]
ENGINE = {"path": "build/repose", "sha256": "e" * 64, "version": "0.1.0"}


def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(text)


def write_json(path, obj):
    write(path, json.dumps(obj))


def at(minutes):
    return T0 + datetime.timedelta(minutes=minutes)


def make_variety(root):
    v = os.path.join(root, "varieties", "tiny")
    write_json(os.path.join(v, "variety.json"), {"shapes": "shapes_10.json",
                                                 "measured": "measured.csv"})
    write_json(os.path.join(v, "shapes_10.json"), {"spheres": [1, 2]})
    write(os.path.join(v, "measured.csv"), "container,observable,value\n")
    return v


def make_results(r, shift=0.0, x2_se=0.004, loop_outcome="effect chosen"):
    """Result files as the rules write them (the keys experiments.py reads)."""
    for i, c in enumerate(CONTAINERS):
        write_json(f"{r}/fit/{c}.json", {
            "container": c, "response": "angle",
            "surface": {"coefficients": [11.5 + i + shift, 99.0, 48.7, 74.6, -103.0, -105.5],
                        "standard_errors": [1.5, 9.1, 39.9, 50.8, 14.4, 359.5],
                        "r_squared": 0.948, "adjusted_r_squared": 0.942}})
        write_json(f"{r}/fit/{c}.json.manifest.json", {"artefact": f"{c}.json"})
    write_json(f"{r}/roots.json", {"roots": [
        {"x1": 0.427, "x2": 0.0018, "kind": "root", "admissible": True,
         "inside_design_box": False, "standard_errors": [0.16, 0.028]},
        {"x1": 0.25, "x2": 0.05, "kind": "root", "admissible": True,
         "inside_design_box": True, "standard_errors": [0.02, 0.01]}]})
    write_json(f"{r}/calibration.json", {
        "schema": "repose.calibration/1", "outcome": "verified", "start": {"group": 2},
        "rounds": [],
        "final": {"source": "the paper's method", "x1": 0.25 + shift, "x2": 0.05,
                  "standard_errors": [0.02, x2_se], "verified": True,
                  "verification": [{"container": c, "error": -1.0 + shift + i,
                                    "error_uncertainty": 0.9, "z": (-1.0 + shift + i) / 0.9}
                                   for i, c in enumerate(CONTAINERS)]}})
    write_json(f"{r}/loop/summary.json", {"outcome": loop_outcome, "chosen": "aspect_scale",
                                          "verdict": "Residual beyond noise; candidate explains it"})
    write(f"{r}/report/index.html", "<html>report</html>")
    write(f"{r}/design.csv", "run_id,stage\n")
    write_json(f"{r}/design.csv.manifest.json", {"artefact": "design.csv"})
    write(f"{r}/figures/angle_vs_factors.png", "png")


def make_run(r, stage, run_id, end, cpu=12.5):
    write_json(f"{r}/{stage}/{run_id}/result.h5.manifest.json",
               {"artefact": "result.h5", "end_utc": end.isoformat(timespec="milliseconds")})
    write(f"{r}/{stage}/{run_id}/result.h5", "h5")
    write(f"{r}/benchmarks/simulate/{stage}/{run_id}.tsv",
          f"s\th:m:s\tmax_rss\tcpu_time\n20.0\t0:00:20\t60.0\t{cpu}\n")


def write_ledger(r, runs):
    write(f"{r}/ledger.csv", "run_id,stage\n" + "".join(f"{i},{s}\n" for s, i in runs))


@pytest.fixture
def tree(tmp_path):
    root = str(tmp_path)
    return {"root": root, "variety": make_variety(root), "results": f"{root}/results/tiny",
            "materials": f"{root}/materials.json"}


def invocation(tree, config, start, end, status="success", **kw):
    write_json(tree["materials"], {"corn": 1})
    eid = ex.on_start(tree["results"], config, ["snakemake", "--cores", "2"], tree["variety"],
                      [tree["materials"]], ENGINE, tree["root"], start=start)
    return ex.on_end(tree["results"], eid, status, end=end, **kw)


CONFIG = {"variety": "tiny", "design": {"replicates": 5, "containers": CONTAINERS}}


def two_experiments(tree):
    r = tree["results"]
    make_results(r)
    make_run(r, "runs", "acrylic_box-s0.1-1", at(5), cpu=10.0)
    make_run(r, "verify", "acrylic_box-v-1", at(6), cpu=2.5)
    write_ledger(r, [("runs", "acrylic_box-s0.1-1"), ("verify", "acrylic_box-v-1")])
    a = invocation(tree, CONFIG, at(0), at(10))
    # The second: three replicates, a shapes file edited; one new run, the others reused.
    make_results(r, shift=1.0, loop_outcome="no effect")
    make_run(r, "runs", "acrylic_box-s0.3-1", at(25), cpu=4.0)
    write_ledger(r, [("runs", "acrylic_box-s0.1-1"), ("verify", "acrylic_box-v-1"),
                     ("runs", "acrylic_box-s0.3-1")])
    write_json(os.path.join(tree["variety"], "shapes_10.json"), {"spheres": [1, 2.4]})
    b = invocation(tree, {**CONFIG, "design": {**CONFIG["design"], "replicates": 3}},
                   at(20), at(30))
    return a, b


def cli(*args):
    return subprocess.run([sys.executable, CLI, *args], capture_output=True, text=True)


def test_an_invocation_records_its_identity_counts_and_outcomes(tree):
    r = tree["results"]
    make_results(r)
    make_run(r, "runs", "acrylic_box-s0.1-1", at(-60))  # made by an earlier invocation
    make_run(r, "runs", "acrylic_box-s0.3-1", at(5), cpu=10.0)
    make_run(r, "verify", "acrylic_box-v-1", at(6), cpu=2.5)
    e = invocation(tree, CONFIG, at(0), at(10))
    assert e["id"] == f"20261222T100000Z-{ex.config_sha256(CONFIG)[:8]}"
    assert e["status"] == "success" and e["start_utc"].startswith("2026-12-22T10:00:00")
    assert e["command"] == ["snakemake", "--cores", "2"]
    assert e["config"] == CONFIG and e["config_sha256"] == ex.config_sha256(CONFIG)
    assert e["engine"] == ENGINE
    assert e["simulations_made"] == 2 and e["simulations_reused"] == 1
    assert e["engine_cpu_time_s"] == 12.5
    assert [x["run"] for x in e["runs"]] == ["runs/acrylic_box-s0.3-1", "verify/acrylic_box-v-1"]
    shapes = os.path.join(tree["variety"], "shapes_10.json")
    assert e["inputs"][shapes] == ex.sha256_file(shapes)
    assert e["inputs"][tree["materials"]] == ex.sha256_file(tree["materials"])
    assert e["data_sha256"] == ex.folder_hashes(tree["variety"])[0]
    assert e["git_commit"] is None and e["git_dirty"] is None  # tmp_path is no checkout
    o = e["outcomes"]
    assert o["fits"]["acrylic_box"]["r_squared"] == 0.948
    assert len(o["roots"]) == 2 and o["calibration"]["root_group"] == 2
    assert o["calibration"]["x1"] == 0.25
    assert o["verification"][1] == {"container": "aluminium_cylinder", "error": 0.0,
                                    "error_uncertainty": 0.9, "z": 0.0}
    assert o["loop"]["outcome"] == "effect chosen"
    assert e["report"] == f"{r}/report/index.html"


def test_the_data_hash_covers_every_file_of_the_variety_folder(tree):
    before = ex.folder_hashes(tree["variety"])[0]
    write(os.path.join(tree["variety"], "notes", "extra.txt"), "x")
    assert ex.folder_hashes(tree["variety"])[0] != before


def test_git_state_of_a_checkout(tmp_path):
    repo = str(tmp_path)
    subprocess.run(["git", "init", "-q", repo], check=True)
    write(os.path.join(repo, "a.txt"), "1")
    env = {**os.environ, "GIT_AUTHOR_NAME": "t", "GIT_AUTHOR_EMAIL": "t@t",
           "GIT_COMMITTER_NAME": "t", "GIT_COMMITTER_EMAIL": "t@t"}
    subprocess.run(["git", "-C", repo, "add", "a.txt"], check=True)
    subprocess.run(["git", "-C", repo, "commit", "-qm", "a"], check=True, env=env)
    commit, dirty = ex.git_state(repo)
    assert len(commit) == 40 and dirty is False
    write(os.path.join(repo, "a.txt"), "2")
    assert ex.git_state(repo) == (commit, True)


def test_the_snapshot_keeps_the_small_artefacts_and_survives_a_later_invocation(tree):
    a, b = two_experiments(tree)
    snap = a["snapshot"]
    assert snap == os.path.join(tree["results"], "experiments", a["id"])
    kept = set(a["snapshot_files"])
    assert {"calibration.json", "roots.json", "design.csv", "design.csv.manifest.json",
            "ledger.csv", "fit/acrylic_box.json", "fit/acrylic_box.json.manifest.json",
            "figures/angle_vs_factors.png", "report/index.html", "loop/summary.json"} <= kept
    assert not any(p.startswith(("runs/", "verify/", "benchmarks/")) for p in kept)
    # The second invocation rewrote calibration.json; the first's copy is as it was.
    with open(os.path.join(snap, "calibration.json")) as f:
        assert json.load(f)["final"]["x1"] == 0.25
    assert b["snapshot"] != snap and os.path.isdir(b["snapshot"])
    assert not [n for n in os.listdir(os.path.dirname(snap)) if n.startswith(".")]
    with pytest.raises(ex.RegistryError, match="exists already"):
        ex.take_snapshot(tree["results"], a["id"])


def test_a_failed_invocation_is_recorded_without_a_snapshot(tree):
    make_results(tree["results"])
    e = invocation(tree, CONFIG, at(0), at(1), status="error")
    assert e["status"] == "error" and e["snapshot"] is None
    assert not os.path.exists(os.path.join(tree["results"], "experiments"))


def test_the_same_config_started_in_the_same_second_gets_a_new_id(tree):
    a = invocation(tree, CONFIG, at(0), at(1))
    b = invocation(tree, CONFIG, at(0), at(1))
    assert b["id"] == a["id"] + "-2"


def test_list_shows_each_experiment_with_what_changed(tree):
    a, b = two_experiments(tree)
    p = cli("list", "--results", tree["results"])
    assert p.returncode == 0, p.stderr
    lines = p.stdout.splitlines()
    assert len(lines) == 2
    assert lines[0].startswith(a["id"]) and "first experiment" in lines[0]
    assert "design.replicates 5->3; input shapes_10.json |" in lines[1] and b["id"] in lines[1]
    assert "(1.2500, 0.0500)" in lines[1] and "no effect" in lines[1]
    assert "acrylic_box 0±0.9" in lines[1] and b["snapshot"] in lines[1]


def test_diff_names_the_changed_key_input_and_outcomes(tree):
    a, b = two_experiments(tree)
    p = cli("diff", a["id"], b["id"][:17], "--results", tree["results"])
    assert p.returncode == 0, p.stderr
    out = p.stdout
    assert "design.replicates: 5 -> 3" in out
    assert "shapes_10.json" in out.split("inputs whose hash differs:")[1].split("engine:")[0]
    assert "materials.json" not in out
    assert "engine: same" in out
    lines = {ln.split()[0]: ln for ln in out.splitlines() if ln.startswith("  ")}
    # mu_s moved by 1.0 with u = hypot(0.02, 0.02): beyond it; mu_r did not move.
    assert "| 1 | yes" in lines["calibration.mu_s"]
    assert "| 0 | no" in lines["calibration.mu_r"]
    assert "| changed" in lines["loop.outcome"]
    assert "| same" in lines["calibration.outcome"]
    assert "fit.acrylic_box.r_squared" in lines and "n/a" in lines["fit.acrylic_box.r_squared"]


def test_show_prints_everything_recorded_and_checks_the_snapshot(tree):
    a, _ = two_experiments(tree)
    p = cli("show", a["id"], "--results", tree["results"])
    assert p.returncode == 0, p.stderr
    for text in ("command     snakemake --cores 2", "design.replicates = 5",
                 "made runs/acrylic_box-s0.1-1", "calibration.mu_s = 0.25 ± 0.02",
                 "all as recorded", "loop verdict: Residual beyond noise",
                 "root group 1: (0.427, 0.0018) root, admissible True, inside the design box False",
                 "chosen: root group 2, the paper's method, 0 refinement rounds, outcome verified", "engine CPU time 12.5"):
        assert text in p.stdout, text
    write(os.path.join(a["snapshot"], "roots.json"), "{}")
    assert "1 changed or absent: roots.json" in cli("show", a["id"], "--results",
                                                     tree["results"]).stdout
    # The roots of the manifests' chain, recorded at the end, against the live tree.
    assert a["chain_roots"] and "fit/acrylic_box.json.manifest.json" in a["chain_roots"]
    assert "root manifests: all as recorded" in p.stdout
    write_json(f"{tree['results']}/fit/acrylic_box.json.manifest.json", {"artefact": "x"})
    assert "differ now or are absent in" in cli("show", a["id"], "--results",
                                                tree["results"]).stdout


def test_an_unknown_id_exits_2_naming_it(tree):
    two_experiments(tree)
    db = ex.db_path(tree["results"])
    before = open(db, "rb").read()
    p = cli("show", "nosuchid", "--results", tree["results"])
    assert p.returncode == 2 and "'nosuchid'" in p.stderr and db in p.stderr
    assert "Traceback" not in p.stderr
    assert open(db, "rb").read() == before


@pytest.mark.parametrize("damage", ["truncate", "garbage", "empty"])
def test_a_damaged_database_exits_2_and_changes_nothing(tree, damage):
    two_experiments(tree)
    db = ex.db_path(tree["results"])
    data = open(db, "rb").read()
    damaged = {"truncate": data[:len(data) // 2 + 100], "garbage": b"not a database" * 100,
               "empty": b""}[damage]
    with open(db, "wb") as f:
        f.write(damaged)
    for args in (["list"], ["show", "x"], ["diff", "a", "b"]):
        p = cli(*args, "--results", tree["results"])
        assert p.returncode == 2, (args, p.stdout, p.stderr)
        assert db in p.stderr and "Traceback" not in p.stderr
    assert open(db, "rb").read() == damaged
    assert sorted(os.listdir(tree["results"])).count("experiments.sqlite-journal") == 0


def test_a_damaged_database_stops_the_workflow_with_a_clear_error(tree):
    db = ex.db_path(tree["results"])
    write(db, "not a database" * 100)
    with pytest.raises(ex.RegistryError, match="experiments.sqlite"):
        ex.on_start(tree["results"], CONFIG, [], tree["variety"], [], ENGINE, tree["root"])


def test_no_registry_exits_2(tree):
    p = cli("list", "--results", tree["results"])
    assert p.returncode == 2 and "no experiment registry" in p.stderr
    assert not os.path.exists(tree["results"])


def test_a_failed_write_records_nothing(tree):
    eid = ex.on_start(tree["results"], CONFIG, [], tree["variety"], [], ENGINE, tree["root"],
                      start=at(0))
    con = sqlite3.connect(ex.db_path(tree["results"]))
    with pytest.raises(ex.RegistryError, match="nothing was recorded"):
        ex._write(con, ex.db_path(tree["results"]), [
            ("UPDATE experiments SET status = 'success' WHERE id = ?", (eid,)),
            ("INSERT INTO runs VALUES (?, ?, ?, ?)", (eid, "r", None, None)),
            ("INSERT INTO runs VALUES (?, ?, ?, ?)", (eid, "r", None, None))])  # duplicate key
    assert con.execute("SELECT status FROM experiments").fetchone()[0] == "running"
    assert con.execute("SELECT count(*) FROM runs").fetchone()[0] == 0


def test_the_summary_block(tree):
    make_results(tree["results"], x2_se=None)
    e = invocation(tree, CONFIG, at(0), at(1))
    text = "\n".join(ex.summary_lines(e))
    assert e["id"] in text
    assert "mu_s = 0.2500 ± 0.0200" in text and "mu_r = 0.0500 (no standard error" in text
    assert "verification acrylic_box: error -1, u 0.9" in text
    assert "loop verdict: effect chosen" in text
    assert "report: " + e["report"] in text


def test_the_summary_of_a_partial_invocation(tree):
    e = invocation(tree, CONFIG, at(0), at(1))
    text = "\n".join(ex.summary_lines(e))
    assert "not made in this invocation" in text and "report: - (not made)" in text


def test_without_a_ledger_every_run_folder_present_counts(tree):
    r = tree["results"]
    make_run(r, "runs", "a-1", at(-5))
    make_run(r, "loop", "a-root1-size_std-1", at(3), cpu=7.0)
    write_json(f"{r}/runs/a-2/result.h5.manifest.json", {"end_utc": "not a time"})
    made, reused = ex.simulations(r, at(0), at(10))
    assert made == {"loop/a-root1-size_std-1": (at(3).isoformat(timespec="milliseconds"), 7.0)}
    assert reused == ["runs/a-1", "runs/a-2"]


def test_the_history_page_lists_every_experiment_and_the_last_diff(tree):
    from repose_workflow import experiment_history
    a, b = two_experiments(tree)
    path = experiment_history.write(tree["results"], "tiny")
    assert path == os.path.join(tree["results"], "experiments", "history.html")
    page = open(path, encoding="utf-8").read()
    rows = page.split("<tr>")[2:]
    assert len(rows) == 2
    assert a["id"] in rows[0] and "first experiment" in rows[0]
    assert b["id"] in rows[1] and "design.replicates 5-&gt;3; input shapes_10.json" in rows[1]
    assert "(1.2500, 0.0500)" in rows[1] and "no effect" in rows[1]
    assert f'href="{os.path.basename(b["snapshot"])}/report/index.html"' in rows[1]
    diff = page.split("<pre>")[1].split("</pre>")[0]
    assert diff.startswith(f"diff {a['id']} -&gt; {b['id']}")
    assert "design.replicates: 5 -&gt; 3" in diff
    # Rewritten in place: no temporary left beside it.
    assert sorted(n for n in os.listdir(os.path.dirname(path)) if n.startswith(".")) == []


def test_the_history_page_of_one_experiment_has_nothing_to_compare(tree):
    from repose_workflow import experiment_history
    make_results(tree["results"])
    invocation(tree, CONFIG, at(0), at(10))
    page = open(experiment_history.write(tree["results"], "tiny"), encoding="utf-8").read()
    assert page.count("<tr>") == 2 and "<pre>" not in page
    assert "nothing to compare" in page
