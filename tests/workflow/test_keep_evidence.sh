#!/usr/bin/env bash
# scripts/keep-evidence.py on a made-up results folder, in a second: it must keep the stage
# tables, JSON, text checks, figures and report with their manifests, leave out the run
# directories (a directory with a run.json), meshes, logs and the experiment snapshots, pack the
# per-job timing files into one archive (the same bytes each time, its SHA-256 recorded), add
# --also files and folders, keep each at its path relative to --root, say
# where it came from, and refuse a destination that exists, a missing source, a source outside
# --root or too much to keep, leaving nothing behind.
source "$(dirname "$0")/lib.sh"
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
S=$T/results/case_c
mkdir -p "$S/loop/round1" "$S/runs/acrylic_box-s0.100-r0.010-1" "$S/loop/acrylic_box-root1-size_std-1" \
  "$S/benchmarks/loop" "$S/report" "$S/figures" "$S/checks" "$S/logs" "$T/answers"
echo '{"outcome": "within noise"}' > "$S/loop/summary.json"
echo '{"artefact": "summary.json"}' > "$S/loop/summary.json.manifest.json"
printf 'run_id,seed\nx,1\n' > "$S/ledger.csv"
printf 's\n1.0\n' > "$S/benchmarks/loop/design.tsv"
echo '{}' > "$S/loop/round1/recalibration.json"
echo '<html></html>' > "$S/report/index.html"; printf '\x89PNG' > "$S/figures/profile_fit.png"
echo 'variety ok' > "$S/checks/variety.txt"; echo 'log' > "$S/logs/fit.log"
for d in runs/acrylic_box-s0.100-r0.010-1 loop/acrylic_box-root1-size_std-1; do
  echo '{}' > "$S/$d/run.json"; echo '{}' > "$S/$d/measurement.json"; : > "$S/$d/result.h5"
done
# The experiment registry's snapshot of an earlier invocation: not kept.
mkdir -p "$S/experiments/20261222T100000Z-1a2b3c4d" && echo '{}' > "$S/experiments/20261222T100000Z-1a2b3c4d/roots.json"
echo '{"effect": "none"}' > "$T/answers/case_c.json"
mkdir -p "$T/varieties/case_c" && printf 'container,observable\n' > "$T/varieties/case_c/measured.csv"
: > "$T/varieties/case_c/kernel.stl"
echo '{"artefact": "case_c.json"}' > "$T/answers/case_c.json.manifest.json"
KEEP="/usr/bin/python3 scripts/keep-evidence.py"

out=$($KEEP "$S" "$T/kept" --also "$T/answers/case_c.json" --also "$T/varieties/case_c" --root "$T" 2>&1); rc=$?
got=$(cd "$T/kept" 2>/dev/null && find . -type f | sort | tr '\n' ' ')
want="./EVIDENCE.md ./answers/case_c.json ./answers/case_c.json.manifest.json ./benchmarks.tar.gz ./results/case_c/checks/variety.txt ./results/case_c/figures/profile_fit.png ./results/case_c/ledger.csv ./results/case_c/loop/round1/recalibration.json ./results/case_c/loop/summary.json ./results/case_c/loop/summary.json.manifest.json ./results/case_c/report/index.html ./varieties/case_c/measured.csv "
if [ $rc -eq 0 ] && [ "$got" = "$want" ] && grep -q "2 run directories left out" "$T/kept/EVIDENCE.md" \
  && grep -qF "audit $T/kept/results/case_c --root $T/kept" "$T/kept/EVIDENCE.md" \
  && cmp -s "$S/loop/summary.json" "$T/kept/results/case_c/loop/summary.json"; then
  pass "keep-evidence keeps the tables, manifests, checks, figures and report, not the runs, meshes or logs"
else
  fail "keep-evidence keeps the tables, manifests, checks, figures and report, not the runs, meshes or logs" "rc=$rc: $out; kept: $got"
fi

sum=$(sha256sum "$T/kept/benchmarks.tar.gz" | cut -d' ' -f1)
sleep 1; touch "$S/benchmarks/loop/design.tsv"
out=$($KEEP "$S" "$T/again" --root "$T" 2>&1); rc=$?
mkdir -p "$T/unpacked" && tar -xzf "$T/kept/benchmarks.tar.gz" -C "$T/unpacked"
if [ $rc -eq 0 ] && grep -q "sha256 $sum" "$T/kept/EVIDENCE.md" \
  && [ "$(sha256sum "$T/again/benchmarks.tar.gz" | cut -d' ' -f1)" = "$sum" ] \
  && cmp -s "$S/benchmarks/loop/design.tsv" "$T/unpacked/results/case_c/benchmarks/loop/design.tsv"; then
  pass "keep-evidence packs the timing files into one archive, the same bytes each time, that unpacks at their paths"
else
  fail "keep-evidence packs the timing files into one archive, the same bytes each time, that unpacks at their paths" \
    "rc=$rc: $out; sha $sum; $(ls -R "$T/unpacked" | head)"
fi

out=$($KEEP "$S" "$T/kept" --root "$T" 2>&1); rc=$?
if [ $rc -ne 0 ] && grep -q "kept: exists already" <<<"$out"; then
  pass "keep-evidence refuses a destination that exists"
else
  fail "keep-evidence refuses a destination that exists" "rc=$rc: $out"
fi

out=$($KEEP "$T/results/nothing" "$T/kept2" --root "$T" 2>&1); rc=$?
out2=$($KEEP "$S" "$T/kept3" --root "$T" --max-kib 0 2>&1); rc2=$?
out3=$($KEEP "$S" "$T/kept4" --root "$T/answers" 2>&1); rc3=$?
left=$(find "$T" -maxdepth 1 \( -name '.keep-evidence-*' -o -name 'kept[234]' \) | wc -l)
if [ $rc -ne 0 ] && grep -q "results/nothing: no such results folder" <<<"$out" \
  && [ $rc2 -ne 0 ] && grep -q "more than --max-kib 0" <<<"$out2" \
  && [ $rc3 -ne 0 ] && grep -q "case_c: not under --root" <<<"$out3" && [ "$left" -eq 0 ]; then
  pass "keep-evidence names a missing source, one outside --root and a size over the limit, and leaves nothing"
else
  fail "keep-evidence names a missing source, one outside --root and a size over the limit, and leaves nothing" \
    "rc=$rc: $out; rc=$rc2: $out2; rc=$rc3: $out3; left $left"
fi
finish
