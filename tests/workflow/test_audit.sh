#!/usr/bin/env bash
# repose audit: clean on the smoke results; after one intermediate file is changed it names that
# file as CHANGED and what was made from it as STALE, and exits non-zero. The hash chain: every
# manifest has its digest and its inputs' manifests' hashes; an edited params or seed record is
# TAMPERED, a leaf rewritten with its manifest is caught at its consumers, a malformed manifest
# is one INVALID, and the blast radius reaches the report. A kept evidence folder's manifests,
# older than the chain, are one UNCHAINED note.
source "$(dirname "$0")/lib.sh"
AUDIT=${REPOSE_AUDIT:-$REPO/build/repose}

# Kept evidence from before the hash chain: a note, no TAMPERED or INVALID, no abort.
EV=studies/longdan5-calibration/evidence
out=$("$AUDIT" audit "$EV/results/longdan5" --root "$EV" 2>&1); rc=$?
if [ $rc -le 1 ] && grep -q "^UNCHAINED .*manifests predate the hash chain" <<<"$out" \
   && ! grep -q "^\(TAMPERED\|INVALID\) " <<<"$out" && grep -q "^audit .* manifests" <<<"$out"; then
  pass "kept evidence before the chain: one UNCHAINED note, nothing TAMPERED or INVALID ($(tail -1 <<<"$out" | cut -c1-120))"
else
  fail "kept evidence before the chain" "rc=$rc: $(grep -v "^MISSING\|^DOWNSTREAM" <<<"$out" | head -5)"
fi
[ -s "$R/runs.csv" ] || { fail "audit" "needs the smoke results (test_smoke_pipeline.sh)"; finish; }
out=$("$AUDIT" audit "$R" 2>&1); rc=$?
[ $rc -eq 0 ] && pass "audit clean: $(tail -1 <<<"$out")" || fail "audit clean" "rc=$rc: $(head -5 <<<"$out")"

# A run's provenance names the simulation digest it was made with, in its manifest and its file
sim=$("$ENGINE" version | sed -n 's/.*(simulation \([0-9a-f]\{64\}\)).*/\1/p')
h5=$(ls "$R"/runs/*/result.h5 | head -1)
why=$(/usr/bin/python3 - "$h5" "$sim" "$ENGINE" <<'CHECK'
import json, sys, h5py
h5, sim, engine = sys.argv[1:]
m = json.load(open(h5 + ".manifest.json"))
with h5py.File(h5) as f:
    meta = f["/meta"].attrs["engine_simulation_hash"]
meta = meta.decode() if isinstance(meta, bytes) else str(meta)
recorded = m["engine"]["simulation_sha256"]
if recorded != sim:
    print("manifest", recorded, "engine", sim)
elif meta != sim:
    print("result.h5 /meta", meta, "engine", sim)
elif any(i["path"] == engine for i in m["inputs"]):
    print("the engine is among its inputs")
elif m.get("threads") != 1:  # config/paper.yaml's simulation.threads, which smoke.yaml keeps
    print("threads recorded", m.get("threads"), "expected 1")
CHECK
)
[ -z "$why" ] && [ -n "$sim" ] && pass "a run records the simulation digest (manifest and /meta) and its thread count" \
  || fail "run provenance" "${why:-no simulation digest from $ENGINE version}"

cp "$R/runs.csv" "$WORK/runs.csv.orig"
sed -i '2s/,[0-9]\([0-9]\)\./,9\1./' "$R/runs.csv"   # one digit of one angle
cmp -s "$R/runs.csv" "$WORK/runs.csv.orig" && sed -i '$ s/$/ /' "$R/runs.csv"
out=$("$AUDIT" audit "$R" 2>&1); rc=$?
[ $rc -ne 0 ] && pass "audit exits $rc after a change" || fail "audit change" "exit 0"
grep -q "^CHANGED .*runs.csv" <<<"$out" && pass "audit names runs.csv as CHANGED" \
  || fail "audit changed" "$(head -5 <<<"$out")"
grep -q "^STALE .*fit/acrylic_box.json.*runs.csv" <<<"$out" && pass "audit names fit/acrylic_box.json STALE (input runs.csv)" \
  || fail "audit stale" "$(head -5 <<<"$out")"
cp "$WORK/runs.csv.orig" "$R/runs.csv"

# A deleted artefact and a leftover temporary file are named too
mv "$R/roots.json" "$WORK/roots.json.orig"
touch "$R/.result.h5.tmp.999"
out=$("$AUDIT" audit "$R" 2>&1); rc=$?
{ grep -q "^MISSING .*roots.json" <<<"$out" && grep -q "^TEMPORARY .*result.h5.tmp.999" <<<"$out"; } \
  && pass "audit names a missing roots.json and a leftover temporary file" || fail "audit missing" "$(head -5 <<<"$out")"
mv "$WORK/roots.json.orig" "$R/roots.json"; rm -f "$R/.result.h5.tmp.999"
"$AUDIT" audit "$R" > /dev/null 2>&1 && pass "audit clean again after restoring" || fail "audit restore" "still dirty"

# The hash chain as the workflow wrote it
chain=$(/usr/bin/python3 - "$R" <<'PY'
import json, os, sys
sys.path.insert(0, "workflow/scripts")
from repose_workflow import provenance as pv
n = pinned = 0
bad = []
for d, dirs, files in os.walk(sys.argv[1]):
    dirs[:] = [x for x in dirs if x not in ("logs", "benchmarks", "experiments", ".snakemake")]
    for f in files:
        if not f.endswith(pv.MANIFEST_SUFFIX):
            continue
        n += 1
        m = json.load(open(os.path.join(d, f)))
        if m.get("schema") != pv.SCHEMA or m.get("digest") != pv.manifest_digest(m):
            bad.append(f)
        for i in m["inputs"]:
            if os.path.isfile(i["path"] + pv.MANIFEST_SUFFIX):
                pinned += 1
                if i.get("manifest_sha256") != pv.sha256_file(i["path"] + pv.MANIFEST_SUFFIX):
                    bad.append(f"{f}:{i['path']}")
print(n, pinned, " ".join(bad[:5]))
PY
)
read -r n_manifests n_pinned chain_bad <<<"$chain"
[ -z "$chain_bad" ] && [ "${n_pinned:-0}" -gt 0 ] \
  && pass "every manifest ($n_manifests) has its digest; $n_pinned inputs record their manifest's sha256" \
  || fail "hash chain written" "$chain"
clean_summary=$("$AUDIT" audit "$R" 2>&1 | tail -1)

edit_manifest() {  # manifest, python statement on m; no new digest unless the statement makes one
  /usr/bin/python3 - "$1" "$2" <<'PY'
import json, sys
sys.path.insert(0, "workflow/scripts")
from repose_workflow import provenance as pv
m = json.load(open(sys.argv[1]))
exec(sys.argv[2])
pv.write_json(sys.argv[1], m)
PY
}
fitm=$R/fit/acrylic_box.json.manifest.json
cp -p "$fitm" "$WORK/fitm.orig"
edit_manifest "$fitm" 'm["params"]["edited_by_hand"] = True'
out=$("$AUDIT" audit "$R" 2>&1); rc=$?
if [ $rc -eq 1 ] && grep -q "^TAMPERED .*fit/acrylic_box.json.manifest.json: .*field 'params' edited" <<<"$out" \
   && ! grep -q "^CHANGED " <<<"$out" && grep -q "^DOWNSTREAM .*report/index.html" <<<"$out"; then
  pass "an edited params record is TAMPERED, naming the manifest and the field; the report is downstream"
else
  fail "edited params" "rc=$rc: $(head -5 <<<"$out")"
fi
cp -p "$WORK/fitm.orig" "$fitm"
h5m=$h5.manifest.json
cp -p "$h5m" "$WORK/h5m.orig"
edit_manifest "$h5m" 'm["seed"] = m["seed"] + 1'
out=$("$AUDIT" audit "$R" 2>&1)
grep -q "^TAMPERED .*result.h5.manifest.json: .*field 'seed' edited" <<<"$out" \
  && pass "an edited seed record is TAMPERED" || fail "edited seed" "$(head -5 <<<"$out")"
cp -p "$WORK/h5m.orig" "$h5m"

# runs.csv and its manifest rewritten together, consistently: only the consumers' records of its
# manifest tell; the blast radius is everything made from it, not only what read it.
cp -p "$R/runs.csv" "$R/runs.csv.manifest.json" "$WORK/"
sed -i '2s/,[0-9]\([0-9]\)\./,9\1./' "$R/runs.csv"
cmp -s "$R/runs.csv" "$WORK/runs.csv" && sed -i '$ s/$/ /' "$R/runs.csv"
edit_manifest "$R/runs.csv.manifest.json" \
  'm["sha256"] = pv.sha256_file(m["path"]); m["bytes"] = __import__("os").path.getsize(m["path"]); m["digest"] = pv.manifest_digest(m)'
out=$("$AUDIT" audit "$R" 2>&1); rc=$?
direct=$(grep -c "^STALE .*its input [^ ]*/runs.csv changed since it was made.*; and so did its manifest" <<<"$out")
radius=$(grep "^DOWNSTREAM [^ ]*/runs.csv:" <<<"$out" | sed -n 's/.*: \([0-9]*\) artefacts\? below .* made from it.*/\1/p')
if [ $rc -eq 1 ] && ! grep -q "^\(CHANGED\|TAMPERED\) .*runs.csv" <<<"$out" && [ "$direct" -gt 0 ] \
   && [ "${radius:-0}" -gt "$direct" ] && grep -q "^DOWNSTREAM [^ ]*/runs.csv:.*report/index.html" <<<"$out"; then
  pass "runs.csv rewritten with its manifest: STALE at its $direct consumers, $radius artefacts downstream up to the report"
else
  fail "leaf and manifest rewritten" "rc=$rc direct=$direct radius=$radius: $(head -6 <<<"$out")"
fi
cp -p "$WORK/runs.csv" "$WORK/runs.csv.manifest.json" "$R/"

# A manifest that lost an input's path: one INVALID naming it and the field; the rest is audited
edit_manifest "$fitm" 'del m["inputs"][0]["path"]'
out=$("$AUDIT" audit "$R" 2>&1); rc=$?
if [ $rc -eq 1 ] && [ "$(grep -c "^INVALID " <<<"$out")" = 1 ] \
   && grep -q "^INVALID .*fit/acrylic_box.json.manifest.json: field 'inputs\[0\].path': missing" <<<"$out" \
   && [ "$(tail -1 <<<"$out" | cut -d: -f2 | cut -d, -f1)" = "$(cut -d: -f2 <<<"$clean_summary" | cut -d, -f1)" ]; then
  pass "a manifest without an input's path is one INVALID naming the field; every manifest still audited"
else
  fail "malformed manifest" "rc=$rc: $(head -4 <<<"$out"); $(tail -1 <<<"$out") vs $clean_summary"
fi
cp -p "$WORK/fitm.orig" "$fitm"
"$AUDIT" audit "$R" > /dev/null 2>&1 && pass "audit clean after the chain's checks" \
  || fail "audit after chain checks" "$("$AUDIT" audit "$R" 2>&1 | head -5)"

# A run whose job was killed left the engine's temporary beside it: the re-run removes it, logs
# that, and makes the same result (one thread): every dataset and attribute equal but the run's
# own clock (/meta start_utc, end_utc, wall_time_s) and HDF5's object times. The originals go
# back afterwards, mtimes and all, with the run's benchmark, so that the later tests find nothing
# to re-run and the audit nothing changed.
run_dir=$(dirname "$h5"); id=$(basename "$run_dir"); stage=$(basename "$(dirname "$run_dir")")
bench=$R/benchmarks/simulate/$stage/$id.tsv  # the report's timing table reads it
mkdir -p "$WORK/killed" && cp -p "$h5" "$h5.manifest.json" "$bench" "$WORK/killed/"
rm "$h5" "$h5.manifest.json" && touch "$run_dir/.result.h5.tmp.999"
if smoke --rerun-incomplete "$h5" > "$WORK/killed.log" 2>&1; then  # an option ends --configfile
  if [ -e "$run_dir/.result.h5.tmp.999" ]; then
    fail "killed job's temporary" "still in $run_dir after the re-run"
  elif ! grep -q "removed .result.h5.tmp.999" "$R/logs/simulate/$stage/$id.log"; then
    fail "killed job's temporary" "removed, but not said in $R/logs/simulate/$stage/$id.log"
  elif differ=$(/usr/bin/python3 - "$WORK/killed/result.h5" "$h5" <<'PY'
import sys, h5py, numpy as np
CLOCK = {("/meta", "start_utc"), ("/meta", "end_utc"), ("/meta", "wall_time_s")}
a, b = h5py.File(sys.argv[1], "r"), h5py.File(sys.argv[2], "r")
names = []
a.visit(names.append)
differ = [n for n in names if n not in b or type(a[n]) is not type(b[n])
          or (isinstance(a[n], h5py.Dataset) and not np.array_equal(a[n][()], b[n][()]))]
for o in ["/"] + ["/" + n for n in names if n in b]:
    keys = set(a[o].attrs) | set(b[o].attrs)
    differ += [f"{o}@{k}" for k in sorted(keys) if (o, k) not in CLOCK and not (
        k in a[o].attrs and k in b[o].attrs
        and np.array_equal(np.asarray(a[o].attrs[k]), np.asarray(b[o].attrs[k])))]
print(" ".join(differ[:5]))
sys.exit(0 if len(names) > 10 and not differ else 1)
PY
); [ $? -ne 0 ]; then
    fail "killed job's temporary" "removed, but the re-run made another result: ${differ:-too few objects}"
  else
    pass "a re-run removes a killed job's temporary, says so in its log, and makes the same result"
  fi
else
  fail "killed job's temporary" "re-run failed: $(grep -i error "$WORK/killed.log" | tail -3)"
fi
# The two runs' manifests show that they made the same numbers: the data digest, which leaves
# out the clock, is the same, whatever HDF5's own bytes do.
same=$(/usr/bin/python3 -c 'import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:])
print(bool(a.get("data_sha256")) and a["data_sha256"] == b.get("data_sha256"), a["sha256"] == b["sha256"])' \
  "$WORK/killed/result.h5.manifest.json" "$h5.manifest.json" 2>&1)
[ "${same%% *}" = True ] && pass "the re-run's manifest records the same data_sha256 (file sha256 equal: ${same#* })" \
  || fail "data digest of the re-run" "$same"
rm -f "$run_dir/.result.h5.tmp.999"
cp -p "$WORK/killed/result.h5" "$WORK/killed/result.h5.manifest.json" "$run_dir/"
cp -p "$WORK/killed/$id.tsv" "$bench"
"$AUDIT" audit "$R" > /dev/null 2>&1 && pass "audit clean with the first run's files back" \
  || fail "audit after re-run" "$("$AUDIT" audit "$R" 2>&1 | head -5)"
finish
