"""The manifests' hash chain as repose_workflow/provenance.py writes it: the canonical JSON and
digest (the same bytes and digest the engine's audit re-takes, tests/unit/audit), the digest of
an HDF5 file's numbers without the run's clock, and the roots the experiment registry records."""
import hashlib
import json
import os

import h5py
import numpy as np

from repose_workflow import experiments as ex
from repose_workflow import provenance as pv

# The manifest of tests/unit/audit/test_audit.cpp's "canonical_json writes the bytes Python's
# canonical_json writes": both sides must give this digest.
SAMPLE = {"schema": "repose.manifest/2", "artefact": "x.csv", "sha256": "ab", "inputs": [],
          "params": {"mu_s": 0.1, "tiny": 1e-05, "edge": 0.0001, "big": 1e16, "not_big": 1e15,
                     "neg": -0.0, "third": 1 / 3, "n": -7, "u": 18446744073709551615,
                     "huge": 1.5e300, "t": True, "z": None},
          "text": "μ \"q\" \\ \n\t\x01 é/"}


def test_the_digest_is_the_one_the_engine_takes():
    d = pv.manifest_digest(SAMPLE)
    assert d["sha256"] == "1d180427d1db886ad32d79b1624d5996d7d4e97db6155d6104ed231c3b15b176"
    assert d["fields"]["params"] == "27966d2f59d588d0"
    # The digest leaves itself out, so a manifest with it has the same one.
    assert pv.manifest_digest({**SAMPLE, "digest": d}) == d


def write_result(path, start, seed=1, positions=None):
    with h5py.File(path, "w") as f:
        meta = f.create_group("meta")
        meta.attrs["start_utc"] = start
        meta.attrs["end_utc"] = start + "Z"
        meta.attrs["wall_time_s"] = float(len(start))
        meta.attrs["seed"] = seed
        meta.attrs["engine_simulation_hash"] = "abc"
        pos = np.arange(3000, dtype="<f8").reshape(1000, 3) if positions is None else positions
        f.create_dataset("frames/0/positions", data=pos, chunks=(100, 3))
        f.create_dataset("names", data=np.array([b"kernel", b"wall"], dtype=object),
                         dtype=h5py.string_dtype())
        f["frames/0"].attrs["time_s"] = 0.5


def test_the_data_digest_ignores_the_clock_and_hdf5s_bytes(tmp_path):
    a, b = str(tmp_path / "a.h5"), str(tmp_path / "b.h5")
    write_result(a, "2026-12-25T00:00:00")
    write_result(b, "2026-12-25T01:02:03.456")
    assert pv.sha256_file(a) != pv.sha256_file(b)
    assert pv.h5_data_sha256(a) == pv.h5_data_sha256(b)
    # Slabs of any size hash as one stream.
    assert pv.h5_data_sha256(a, slab_bytes=1000) == pv.h5_data_sha256(a)
    # Another number anywhere, or another attribute but the clock, is another digest.
    c, d = str(tmp_path / "c.h5"), str(tmp_path / "d.h5")
    pos = np.arange(3000, dtype="<f8").reshape(1000, 3)
    pos[999, 2] += 1e-12
    write_result(c, "2026-12-25T00:00:00", positions=pos)
    write_result(d, "2026-12-25T00:00:00", seed=2)
    assert len({pv.h5_data_sha256(x) for x in (a, c, d)}) == 3
    # Big-endian storage of the same numbers is the same data.
    e = str(tmp_path / "e.h5")
    write_result(e, "2026-12-25T00:00:00", positions=pos.astype(">f8"))
    assert pv.h5_data_sha256(e) == pv.h5_data_sha256(c)


def manifest(path, inputs=()):
    m = {"schema": pv.SCHEMA, "artefact": os.path.basename(path), "sha256": "0" * 64,
         "inputs": [{"path": i, "sha256": "0" * 64} for i in inputs]}
    m["digest"] = pv.manifest_digest(m)
    pv.write_json(path + pv.MANIFEST_SUFFIX, m)
    with open(path, "w") as f:
        f.write("x")


def test_the_registry_records_the_manifests_no_artefact_was_made_from(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # input paths are relative to where the workflow runs
    r = "results/tiny"
    os.makedirs(f"{r}/fit")
    os.makedirs(f"{r}/report")
    os.makedirs(f"{r}/experiments/old")
    manifest(f"{r}/runs.csv")
    manifest(f"{r}/fit/a.json", [f"{r}/runs.csv", "data/paper/x.csv"])
    manifest(f"{r}/report/index.html", [f"{r}/fit/a.json", f"{r}/runs.csv"])
    manifest(f"{r}/experiments/old/report.html")  # a snapshot: no artefact of a rule
    with open(f"{r}/report/index.html.manifest.json", "rb") as f:
        report = hashlib.sha256(f.read()).hexdigest()
    assert ex.chain_roots(r) == {os.path.join("report", "index.html.manifest.json"): report}
