#!/usr/bin/env bash
# A config or variety that does not validate stops the workflow before any simulation, with a
# message that names the file and the field, and a non-zero exit.
source "$(dirname "$0")/lib.sh"
scratch_setup

# rejected NAME CONFIG TEXT...: the config file stops the workflow, exit non-zero, with a message
# naming the file and every TEXT (the field).
rejected() {
  local name=$1 file=$2 ok=1
  shift 2
  out=$("$SNAKEMAKE" --cores 1 --configfile "$WORK/test.yaml" "$file" 2>&1); rc=$?
  [ $rc -ne 0 ] && grep -q "$file" <<<"$out" || ok=0
  for text in "$@"; do grep -q "$text" <<<"$out" || ok=0; done
  [ $ok -eq 1 ] && pass "$name" || fail "$name" "rc=$rc, output: $(tail -5 <<<"$out")"
}

# 1. A schema violation in a config file: replicates must be an integer >= 1.
printf 'results: %s/r1\ndesign:\n  replicates: 0\n' "$T" > "$T/bad.yaml"
rejected "schema: replicates 0 rejected naming $T/bad.yaml and design.replicates" "$T/bad.yaml" \
  "design.replicates"
[ ! -e "$T/r1" ] && pass "schema: nothing written" || fail "schema" "results written"

# 2. An unknown key (a typo must not silently keep a default).
printf 'results: %s/r2\nverify:\n  replicate: 3\n' "$T" > "$T/typo.yaml"
rejected "schema: unknown key verify.replicate rejected naming the file" "$T/typo.yaml" \
  "'verify'" "replicate"

# 3. A fixed figure level that is not a design level (checked beyond the schema).
printf 'results: %s/r3\nfigures:\n  fixed_static_friction: 0.2\n' "$T" > "$T/level.yaml"
rejected "config: figures.fixed_static_friction not a design level, rejected" "$T/level.yaml" \
  "figures.fixed_static_friction"

# 3b. The gate's refit on the surfaces without the surfaces' sensitivities.
printf 'results: %s/r3b\nloop:\n  base_refit: surfaces\n  calibration_sensitivity: runs\n' "$T" \
  > "$T/refit.yaml"
rejected "config: loop.base_refit surfaces without surface sensitivities, rejected" \
  "$T/refit.yaml" "loop.base_refit"

# 3c. A step box that is neither the design's nor none.
printf 'results: %s/r3c\nloop:\n  step_box: sideways\n' "$T" > "$T/step_box.yaml"
rejected "schema: loop.step_box not design or none, rejected" "$T/step_box.yaml" "step_box" \
  "sideways"

# 3d. Choosing in the box with no step box.
printf 'results: %s/r3d\nloop:\n  step_box: none\n  choice: in_box\n' "$T" > "$T/choice.yaml"
rejected "config: loop.choice in_box without the step box, rejected" "$T/choice.yaml" \
  "loop.choice" "step_box: design"

# 3d'. An effect the engine does not have: which exist follows its contact-model registry, so
#      the engine is asked before any job runs; a registered model's switch is accepted.
printf 'results: %s/r3k\nloop:\n  candidates:\n    - {effect: size_std, step: 0.05}\n    - {effect: rolling_model_sticky, step: 1}\n' "$T" > "$T/effect.yaml"
rejected "config: loop.candidates[1].effect unknown to the engine, rejected" "$T/effect.yaml" \
  "loop.candidates.1.effect" "rolling_model_sticky" "rolling_model_epsd2"
[ ! -e "$T/r3k" ] && pass "unknown effect: nothing written" || fail "unknown effect" "results written"
printf 'results: %s/r3l\nloop:\n  candidates:\n    - {effect: rolling_model_epsd2, step: 1}\n' "$T" > "$T/epsd2.yaml"
out=$("$SNAKEMAKE" -n --cores 1 --configfile "$WORK/test.yaml" "$T/epsd2.yaml" 2>&1); rc=$?
[ $rc -eq 0 ] && pass "config: a registered model's switch (rolling_model_epsd2) is a candidate" \
  || fail "rolling_model_epsd2 candidate" "rc=$rc: $(tail -5 <<<"$out")"

# 3e. NaN and inf pass every minimum and maximum of plain JSON Schema; the workflow's validator
#     refuses them by name (before, NaN reached repose prepare).
printf 'results: %s/r3e\nanalysis:\n  admissible_static_friction_max: .nan\n' "$T" > "$T/nan.yaml"
rejected "schema: NaN admissible_static_friction_max rejected" "$T/nan.yaml" \
  "analysis.admissible_static_friction_max" "not a finite number"
printf 'results: %s/r3f\nrefine:\n  tolerance_u: .inf\n' "$T" > "$T/inf.yaml"
rejected "schema: inf refine.tolerance_u rejected" "$T/inf.yaml" "refine.tolerance_u" \
  "not a finite number"
printf 'results: %s/r3g\ndesign:\n  static_friction: [0.2, .nan, 0.6]\n' "$T" > "$T/nan_level.yaml"
rejected "schema: NaN design level rejected" "$T/nan_level.yaml" "design.static_friction.1" \
  "not a finite number"

# 3h. A variety name that leaves the varieties folder or the results folder: '.', '..', a slash,
#     a trailing newline (Python's '$' matches before one).
for bad in "'.'" "'..'" "'../longdan5'" "'longdan5/x'" "\"longdan5\\n\"" "'.hidden'"; do
  printf 'results: %s/r3h\nvariety: %s\n' "$T" "$bad" > "$T/name.yaml"
  rejected "schema: variety $bad rejected" "$T/name.yaml" "'variety'"
done
[ ! -e "$T/r3h" ] && pass "schema: nothing written for a bad variety name" \
  || fail "schema" "results written for a bad variety name"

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
