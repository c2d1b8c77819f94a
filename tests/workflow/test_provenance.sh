#!/usr/bin/env bash
# workflow/scripts/repose_workflow/provenance.py's Job on its own, with Snakemake's own InputFiles, Params and
# friends standing in for a script rule's `snakemake` object, in a second and without the engine:
# a manifest must record every read input with its sha256, must not record an order-only input
# (ORDER_ONLY_INPUTS: prepare's `checkpoint`, whose remaking re-runs nothing, so the audit must
# not call the job's artefacts stale for it), and an artefact output with no declared manifest
# must stop the job as a workflow bug.
source "$(dirname "$0")/lib.sh"
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
cat > "$T/job.py" <<'PY'
import json, os, sys
sys.path.insert(0, os.path.join(sys.argv[1], "workflow", "scripts"))
from snakemake.io import InputFiles, Log, OutputFiles, Params, Wildcards
from repose_workflow.provenance import Job, sha256_file

t, declare_manifest = sys.argv[2], sys.argv[3] == "yes"


class Smk:
    rule = "collect_runs"
    input = InputFiles(fromdict={"table": f"{t}/table.csv", "checkpoint": f"{t}/prepared.done"})
    output = OutputFiles(fromdict={"runs": f"{t}/runs.csv",
                                   **({"runs_manifest": f"{t}/runs.csv.manifest.json"}
                                      if declare_manifest else {})})
    params = Params(fromdict={"response": "angle"})
    wildcards = Wildcards(fromdict={"variety": "tiny"})
    log = Log(fromdict={"log": f"{t}/logs/collect_runs.log"})


job = Job(Smk)
with open(f"{t}/runs.csv", "w") as f:
    f.write("run_id\nx\n")
job.finish()
m = json.load(open(f"{t}/runs.csv.manifest.json"))
print(json.dumps({"inputs": m["inputs"], "sha": m["sha256"] == sha256_file(f"{t}/runs.csv"),
                  "table_sha": sha256_file(f"{t}/table.csv")}))
PY
printf 'a,b\n1,2\n' > "$T/table.csv"
: > "$T/prepared.done"

out=$(/usr/bin/python3 "$T/job.py" "$REPO" "$T" yes 2>&1); rc=$?
if [ $rc -eq 0 ] && /usr/bin/python3 -c "import json, sys
r = json.loads(sys.argv[1].splitlines()[-1])
assert r['sha'], 'artefact sha256'
assert r['inputs'] == [{'path': sys.argv[2] + '/table.csv', 'sha256': r['table_sha']}], r['inputs']
" "$out" "$T" 2>"$T/why"; then
  pass "a manifest records the read inputs with their sha256 and not the order-only checkpoint"
else
  fail "a manifest records the read inputs with their sha256 and not the order-only checkpoint" \
    "rc=$rc: $out $(cat "$T/why")"
fi

rm -f "$T/runs.csv.manifest.json"
out=$(/usr/bin/python3 "$T/job.py" "$REPO" "$T" no 2>&1); rc=$?
if [ $rc -ne 0 ] && grep -q "workflow bug: rule collect_runs output $T/runs.csv has no declared manifest" <<<"$out" \
  && [ ! -e "$T/runs.csv.manifest.json" ]; then
  pass "an artefact output without a declared manifest stops the job as a workflow bug"
else
  fail "an artefact output without a declared manifest stops the job as a workflow bug" "rc=$rc: $out"
fi
finish
