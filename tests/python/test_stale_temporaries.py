"""Crash recovery (repose_workflow/provenance.py): a job killed while it wrote leaves a
temporary beside its output; the next run of that job removes it when its writer is gone, and
never one whose writer still runs or one that belongs to another output."""
import os
import subprocess
import sys

from repose_workflow import provenance as pv


def dead_pid():
    p = subprocess.Popen([sys.executable, "-c", "pass"])
    p.wait()
    return p.pid


def touch(d, name):
    path = os.path.join(d, name)
    open(path, "w").close()
    return path


def test_atomic_output_names_its_temporary_with_the_pid(tmp_path):
    out = str(tmp_path / "table.csv")
    with pv.atomic_output(out) as f:
        f.write("x\n")
        names = [n for n in os.listdir(tmp_path) if n.startswith(".")]
        assert len(names) == 1
        assert names[0].startswith(f".table.csv.{os.getpid()}.") and names[0].endswith(".tmp")
        assert pv.temporaries_of(out) == [(names[0], os.getpid())]
    assert os.listdir(tmp_path) == ["table.csv"]


def test_killed_writers_temporaries_are_removed_live_ones_kept(tmp_path):
    d = str(tmp_path)
    dead, live = dead_pid(), os.getpid()
    out, fig, h5 = (os.path.join(d, n) for n in ("fit.json", "surface.png", "result.h5"))
    stale = [touch(d, f".fit.json.{dead}.k2j4_x9a.tmp"),  # atomic_output
             touch(d, ".fit.json.abcd1234.tmp"),  # atomic_output before the PID was in the name
             touch(d, f".surface.{dead}.tmp.png"),  # atomic_tmp_path (figures)
             touch(d, f".result.h5.tmp.{dead}")]  # the engine's result writer
    kept = [touch(d, f".fit.json.{live}.q1w2e3r4.tmp"),  # its writer still runs
            touch(d, f".surface.{live}.tmp.png"),
            touch(d, f".other.json.{dead}.zzzzzzzz.tmp"),  # another output's
            touch(d, ".fit.json.notes"),  # not a temporary
            touch(d, "fit.json")]
    removed = pv.remove_stale_temporaries([out, fig, h5])
    assert sorted(removed) == sorted(stale)
    for p in stale:
        assert not os.path.exists(p)
    for p in kept:
        assert os.path.exists(p)
    # Nothing left to do the second time.
    assert pv.remove_stale_temporaries([out, fig, h5]) == []


def test_logs_what_it_removed(tmp_path):
    d = str(tmp_path)
    pid = dead_pid()
    touch(d, f".a.csv.{pid}.abcdefgh.tmp")
    lines = []
    pv.remove_stale_temporaries([os.path.join(d, "a.csv")], lines.append)
    assert lines == [f"removed .a.csv.{pid}.abcdefgh.tmp, left by process {pid}, which is no "
                     "longer running"]


def test_pid_alive():
    assert pv.pid_alive(os.getpid())
    assert pv.pid_alive(1)  # init: another user's process still counts as alive
    assert not pv.pid_alive(dead_pid())
    assert not pv.pid_alive(0)
