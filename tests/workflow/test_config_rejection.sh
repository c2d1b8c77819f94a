#!/usr/bin/env bash
# A config or variety that does not validate stops the workflow before any simulation, with a
# message that names the file and the field, and a non-zero exit.
source "$(dirname "$0")/lib.sh"
scratch_setup

# 1. A schema violation in a config file: replicates must be an integer >= 1.
printf 'results: %s/r1\ndesign:\n  replicates: 0\n' "$T" > "$T/bad.yaml"
out=$("$SNAKEMAKE" --cores 1 --configfile "$WORK/test.yaml" "$T/bad.yaml" 2>&1); rc=$?
if [ $rc -ne 0 ] && grep -q "bad.yaml" <<<"$out" && grep -q "design.replicates" <<<"$out"; then
  pass "schema: replicates 0 rejected naming $T/bad.yaml and design.replicates"
else
  fail "schema" "rc=$rc, output: $(tail -5 <<<"$out")"
fi
[ ! -e "$T/r1" ] && pass "schema: nothing written" || fail "schema" "results written"

# 2. An unknown key (a typo must not silently keep a default).
printf 'results: %s/r2\nverify:\n  replicate: 3\n' "$T" > "$T/typo.yaml"
out=$("$SNAKEMAKE" --cores 1 --configfile "$WORK/test.yaml" "$T/typo.yaml" 2>&1); rc=$?
if [ $rc -ne 0 ] && grep -q "typo.yaml" <<<"$out" && grep -q "'verify'" <<<"$out" && grep -q "replicate" <<<"$out"; then
  pass "schema: unknown key verify.replicate rejected naming the file"
else
  fail "schema typo" "rc=$rc, output: $(tail -5 <<<"$out")"
fi

# 3. A fixed figure level that is not a design level (checked beyond the schema).
printf 'results: %s/r3\nfigures:\n  fixed_static_friction: 0.2\n' "$T" > "$T/level.yaml"
out=$("$SNAKEMAKE" --cores 1 --configfile "$WORK/test.yaml" "$T/level.yaml" 2>&1); rc=$?
if [ $rc -ne 0 ] && grep -q "level.yaml" <<<"$out" && grep -q "figures.fixed_static_friction" <<<"$out"; then
  pass "config: figures.fixed_static_friction not a design level, rejected"
else
  fail "config level" "rc=$rc, output: $(tail -5 <<<"$out")"
fi

# 3b. The gate's refit on the surfaces without the surfaces' sensitivities.
printf 'results: %s/r3b\nloop:\n  base_refit: surfaces\n  calibration_sensitivity: runs\n' "$T" > "$T/refit.yaml"
out=$("$SNAKEMAKE" --cores 1 --configfile "$WORK/test.yaml" "$T/refit.yaml" 2>&1); rc=$?
if [ $rc -ne 0 ] && grep -q "refit.yaml" <<<"$out" && grep -q "loop.base_refit" <<<"$out"; then
  pass "config: loop.base_refit surfaces without surface sensitivities, rejected"
else
  fail "config base_refit" "rc=$rc, output: $(tail -5 <<<"$out")"
fi

# 4. A broken variety: a negative mix weight. `repose variety check` names the file and field;
#    no run file and no simulation result may exist afterwards.
mkdir -p "$T/varieties"
cp -r data/varieties/longdan5 "$T/varieties/"
/usr/bin/python3 - "$T/varieties/longdan5/variety.json" <<'PY'
import json, sys
p = sys.argv[1]; v = json.load(open(p)); v["mix"]["entries"][0]["weight"] = -13
json.dump(v, open(p, "w"), indent=1)
PY
printf 'results: %s/r4\nvariety: longdan5\nvarieties_dir: %s/varieties\n' "$T" "$T" > "$T/variety.yaml"
out=$("$SNAKEMAKE" --cores 1 --configfile config/smoke.yaml "$WORK/test.yaml" "$T/variety.yaml" 2>&1); rc=$?
if [ $rc -ne 0 ] && grep -q "variety.json" <<<"$out" && grep -q "weight" <<<"$out"; then
  pass "variety: negative mix weight stops the workflow naming variety.json and the weight"
else
  fail "variety" "rc=$rc, output: $(grep -i 'error\|weight' <<<"$out" | tail -5)"
fi
n=$(find "$T/r4" -name 'result.h5' -o -name 'run.json' 2>/dev/null | wc -l)
[ "$n" -eq 0 ] && pass "variety: no run prepared or simulated" || fail "variety" "$n run files exist"
finish
