#!/usr/bin/env bash
# Rules discrepancy and round_discrepancy, run by Snakemake on the real inputs of the power
# study's draw q6 (tests/data/loop_q6: hidden size_std 0.25, candidate limit 0.3). What the rules
# add to `repose discrepancy` must reach it:
# - at the root, every candidate's strength range (what `repose effects` accepts, an exclusive
#   bound moved just inside, within loop.candidates' limit) and the in-box choice; size_std is
#   chosen at 0.2648, inside its range;
# - in round 2, from round 1's runs at size_std 0.2648, the strength they were made at: the
#   step held in the box then stops size_std at its limit 0.3 exactly (the unbounded step goes
#   to 0.316), with mu_r held at the design's lower bound 0.01, and mu_s refitted for it (a
#   change of 0.118 rather than the 0.1225 of the fit that left size_std free).
# - a switch among the candidates (here cohesion's rows relabelled rolling_model_epsd, a step of
#   1, as `repose effects` lists it) reaches the engine as --switch, and its step in the box
#   sets it on, at exactly 1, where the unbounded fit asks for a fraction.
source "$(dirname "$0")/lib.sh"
scratch_setup
FIX=tests/data/loop_q6
LOOP=$T/results/tiny_synthetic_q6/loop
mkdir -p "$T/varieties" "$LOOP"
cp -r "$FIX/variety" "$T/varieties/tiny_synthetic_q6"
cp -r "$FIX/loop/." "$LOOP/"
cat > "$T/q6.yaml" <<YAML
results: $T/results
varieties_dir: $T/varieties
variety: tiny_synthetic_q6
YAML
printf '{"round": 1, "unmeasured": []}\n' > "$LOOP/round1/unmeasured.json"
# Checkpoint loop_design's outputs, all of them, so that its root (and the fits it lists) are read.
for f in root.json design.csv; do echo '{}' > "$LOOP/$f.manifest.json"; done
out=$("$SNAKEMAKE" "$LOOP/discrepancy.json" "$LOOP/round2/discrepancy.json" --cores 1 \
  --allowed-rules discrepancy round_discrepancy \
  --configfile config/smoke.yaml config/loop_smoke.yaml "$WORK/test.yaml" "$T/q6.yaml" 2>&1); rc=$?
if [ $rc -ne 0 ] || [ ! -s "$LOOP/round2/discrepancy.json" ]; then
  fail "loop discrepancy rules ran on q6's inputs" \
    "rc=$rc: $(tail -5 <<<"$out") $(tail -3 "$T"/results/tiny_synthetic_q6/logs/loop/discrepancy.log \
    "$T"/results/tiny_synthetic_q6/logs/loop/round2/discrepancy.log 2>/dev/null)"
  finish
fi
checks=$(/usr/bin/python3 - "$LOOP" <<'PY' 2>&1
import json, sys
loop = sys.argv[1]
root = json.load(open(f"{loop}/discrepancy.json"))
r2 = json.load(open(f"{loop}/round2/discrepancy.json"))
failed = 0


def check(ok, name, found):
    global failed
    failed += not ok
    print(("PASS " if ok else "FAIL ") + name + ("" if ok else f": {found}"))


def in_box(d, name):
    return next(c for c in d["candidates"] if c["parameter"] == name)["augmented_in_box"]


check(root["inputs"]["strength_ranges"] == ["aspect_scale=-0.499999,", "cohesion=0.0,",
                                            "size_std=0.0,0.3"]
      and root["inputs"]["strengths"] == [] and root["inputs"]["switches"] == []
      and root["inputs"]["choose"] == "in-box",
      "loop discrepancy: every candidate's strength range reaches repose discrepancy",
      {k: root["inputs"][k] for k in ("strength_ranges", "strengths", "choose")})
step = in_box(root, "size_std")["parameters"][2]
check(root["decision"]["chosen"] == "size_std" and abs(step["change"] - 0.2648) < 5e-5
      and step["at_bound"] is None,
      "loop discrepancy: size_std is chosen at 0.2648, inside its range", step)
theta0 = 0.2647931375384338
box = in_box(r2, "size_std")
p = {q["parameter"]: q for q in box["parameters"]}
free = {q["parameter"]: q for q in next(c for c in r2["candidates"]
                                        if c["parameter"] == "size_std")["augmented"]["parameters"]}
check(r2["inputs"]["strengths"] == [f"size_std={theta0!r}"]
      and box["strength_range"] == {"lower": 0.0, "upper": 0.3, "from": theta0, "switch": False}
      and abs(theta0 + p["size_std"]["change"] - 0.3) < 1e-12
      and p["size_std"]["at_bound"] == "upper" and theta0 + free["size_std"]["change"] > 0.31,
      "loop discrepancy: round 2's step holds size_std at its limit 0.3, from the runs' 0.2648",
      {"strengths": r2["inputs"]["strengths"], "range": box["strength_range"],
       "theta": theta0 + p["size_std"]["change"], "free": theta0 + free["size_std"]["change"]})
check(p["rolling_friction"]["at_bound"] == "lower" and p["static_friction"]["at_bound"] is None
      and abs(p["static_friction"]["change"] - 0.118) < 5e-4,
      "loop discrepancy: with size_std held, mu_s is refitted for it (change 0.118, mu_r at 0.01)",
      {k: (q["change"], q["at_bound"]) for k, q in p.items()})
sys.exit(1 if failed else 0)
PY
)
rc=$?
echo "$checks"
if [ $rc -ne 0 ]; then
  FAILED=$((FAILED + 1))
  grep -q '^FAIL' <<<"$checks" || fail "loop discrepancy checks" "$(tail -2 <<<"$checks")"
fi

# The same root with a switch among the candidates.
SW=$T/results_switch/tiny_synthetic_q6/loop
mkdir -p "$SW"
cp -r "$FIX/loop/." "$SW/"
sed -i 's/^cohesion,20000.0,/rolling_model_epsd,1,/' "$SW/sensitivity.csv"
for f in root.json design.csv; do echo '{}' > "$SW/$f.manifest.json"; done
sed "s|^results: .*|results: $T/results_switch|" "$T/q6.yaml" > "$T/q6_switch.yaml"
out=$("$SNAKEMAKE" "$SW/discrepancy.json" --cores 1 --allowed-rules discrepancy \
  --configfile config/smoke.yaml config/loop_smoke.yaml "$WORK/test.yaml" "$T/q6_switch.yaml" 2>&1)
rc=$?
if [ $rc -ne 0 ]; then
  fail "loop discrepancy with a switch among the candidates" "rc=$rc: $(tail -5 <<<"$out")"
  finish
fi
/usr/bin/python3 - "$SW/discrepancy.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
c = next(c for c in d["candidates"] if c["parameter"] == "rolling_model_epsd")
box = (c.get("augmented_in_box") or {})
theta = next((q for q in box.get("parameters", []) if q["parameter"] == "rolling_model_epsd"), {})
free = next((q["change"] for q in (c.get("augmented") or {}).get("parameters", [])
             if q["parameter"] == "rolling_model_epsd"), None)
ok = (d["inputs"]["switches"] == ["rolling_model_epsd"]
      and "rolling_model_epsd=0.0,1.0" in d["inputs"]["strength_ranges"]
      and box.get("strength_range", {}).get("switch") is True
      and abs(theta.get("change", 0) - 1.0) < 1e-12 and theta.get("at_bound", 1) is None
      and free is not None and 0.0 < free < 1.0)
found = {"switches": d["inputs"]["switches"], "theta": theta, "unbounded": free}
print(("PASS " if ok else "FAIL ") + "loop discrepancy: a switch reaches the engine as --switch "
      "and its step in the box sets it on" + ("" if ok else f": {found}"))
sys.exit(0 if ok else 1)
PY
[ $? -eq 0 ] || FAILED=$((FAILED + 1))
finish
