"""provenance.Job on its own (repose_workflow/provenance.py), with Snakemake's own InputFiles,
Params and friends standing in for a script rule's `snakemake` object, without the engine: a
manifest records every read input with its sha256 and not an order-only input
(ORDER_ONLY_INPUTS: prepare's `checkpoint`, whose remaking re-runs nothing, so the audit must
not call the job's artefacts stale for it), and an artefact output with no declared manifest
stops the job as a workflow bug."""
import json
import re

import pytest
from snakemake.io import InputFiles, Log, OutputFiles, Params, Wildcards

from repose_workflow.provenance import Job, sha256_file


def smk(t, declare_manifest):
    class Smk:
        rule = "collect_runs"
        input = InputFiles(fromdict={"table": f"{t}/table.csv",
                                     "checkpoint": f"{t}/prepared.done"})
        output = OutputFiles(fromdict={"runs": f"{t}/runs.csv",
                                       **({"runs_manifest": f"{t}/runs.csv.manifest.json"}
                                          if declare_manifest else {})})
        params = Params(fromdict={"response": "angle"})
        wildcards = Wildcards(fromdict={"variety": "tiny"})
        log = Log(fromdict={"log": f"{t}/logs/collect_runs.log"})
    return Smk


def run_job(t, declare_manifest):
    (t / "table.csv").write_text("a,b\n1,2\n")
    (t / "prepared.done").write_text("")
    job = Job(smk(t, declare_manifest))
    (t / "runs.csv").write_text("run_id\nx\n")
    job.finish()


def test_a_manifest_records_the_read_inputs_with_their_sha256_and_not_the_checkpoint(tmp_path):
    run_job(tmp_path, declare_manifest=True)
    m = json.loads((tmp_path / "runs.csv.manifest.json").read_text())
    assert m["sha256"] == sha256_file(str(tmp_path / "runs.csv"))
    assert m["inputs"] == [{"path": f"{tmp_path}/table.csv",
                            "sha256": sha256_file(str(tmp_path / "table.csv"))}]


def test_an_artefact_output_without_a_declared_manifest_stops_the_job(tmp_path):
    with pytest.raises(SystemExit, match=re.escape(
            f"workflow bug: rule collect_runs output {tmp_path}/runs.csv has no declared "
            "manifest")):
        run_job(tmp_path, declare_manifest=False)
    assert not (tmp_path / "runs.csv.manifest.json").exists()
