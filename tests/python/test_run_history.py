"""run_history: the usual end time the engine's progress line counts against."""
from repose_workflow import run_history

HEADER = "run_id,container,end_time,stop_reason\n"


def write(tmp_path, rows):
    (tmp_path / "runs" / "a-1").mkdir(parents=True)
    p = tmp_path / "ledger.csv"
    p.write_text(HEADER + "".join(rows))
    return p


def test_median_of_the_containers_runs_at_rest(tmp_path):
    p = write(tmp_path, ["a-1,box,3.0,at_rest\n", "a-2,box,3.4,at_rest\n", "a-3,box,9.0,at_rest\n",
                         "a-4,box,7.0,max_time\n", "c-1,cyl,2.0,at_rest\n"])
    assert run_history.usual_end_time(str(p), "box") == 3.4
    # Too few runs of the cylinder to say what is usual.
    assert run_history.usual_end_time(str(p), "cyl") is None
    assert run_history.usual_end_time(str(p), "cyl", min_runs=1) == 2.0


def test_found_from_a_run_folder_and_absent_or_broken_is_none(tmp_path):
    p = write(tmp_path, ["a-1,box,3.0,at_rest\n"])
    assert run_history.find_ledger(str(tmp_path / "runs" / "a-1")) == str(p)
    assert run_history.usual_end_time(None, "box") is None
    p.write_text("run_id,container,end_time,stop_reason\nx,box,not-a-number,at_rest\n")
    assert run_history.usual_end_time(str(p), "box", min_runs=1) is None
    assert run_history.find_ledger(str(tmp_path / "elsewhere" / "deep" / "x" / "y" / "z")) is None
