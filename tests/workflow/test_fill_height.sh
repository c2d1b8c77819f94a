#!/usr/bin/env bash
# Rule fill_height, the fill-height (volume) calibration's check, on Longdan No. 5 itself (one
# fill of 500 kernels, about 10 s of one core): at the variety's own volume scales the fill
# lands within 2 % of its 56.1 mm target, and the scales it proposes are the present ones times
# target / measured. With every scale 10 % larger (kernels swelled by a new shapes file, say)
# Snakemake runs the check again, the fill rises by about 10 % and is reported outside the
# tolerance with scales that undo it.
source "$(dirname "$0")/lib.sh"
scratch_setup
mkdir -p "$T/varieties"
cp -r data/varieties/longdan5 "$T/varieties/"
run_fill() {
  "$SNAKEMAKE" --profile workflow/profiles/smoke --configfile "$WORK/test.yaml" \
    --config variety=longdan5 varieties_dir="$T/varieties" results="$T/results" \
    --cores 1 -- "$T/results/longdan5/checks/fill_height.json" > "$T/fill.log" 2>&1
}
if ! run_fill; then
  fail "fill_height" "the rule failed: $(tail -5 "$T/fill.log")"
  finish
fi
F=$T/results/longdan5/checks/fill_height.json
why=$(/usr/bin/python3 - "$F" "$T/varieties/longdan5/variety.json" <<'CHECK'
import json, sys
f, v = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
r = f["target_height_m"] / f["fill_height_m"]
if f["count"] != 500 or f["container"] != "acrylic_box":
    print(f"poured {f['count']} kernels in {f['container']}")
elif not f["within_tolerance"] or abs(r - 1) > 0.02:
    print(f"fill {f['fill_height_m']} m against {f['target_height_m']} m")
else:
    for t, s in v["volume_scale"].items():
        if isinstance(s, float) and abs(f["volume_scale_for_target"][t] - s * r) > 1e-12:
            print(f"{t}: proposed {f['volume_scale_for_target'][t]}, expected {s * r}")
CHECK
)
h1=$(/usr/bin/python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["fill_height_m"])' "$F")
h1_mm=$(/usr/bin/python3 -c "print(f\"{$h1 * 1e3:.1f}\")")
[ -z "$why" ] && pass "fill_height: Longdan No. 5 fills to $h1_mm mm at its scales, within 2 % of 56.1 mm" \
  || fail "fill_height at the variety's scales" "$why"

/usr/bin/python3 - "$T/varieties/longdan5/variety.json" <<'EDIT'
import json, sys
v = json.load(open(sys.argv[1]))
for t, s in v["volume_scale"].items():
    if isinstance(s, float):
        v["volume_scale"][t] = s * 1.1
json.dump(v, open(sys.argv[1], "w"), indent=2)
EDIT
run_fill || { fail "fill_height again" "$(tail -5 "$T/fill.log")"; finish; }
why=$(/usr/bin/python3 - "$F" "$h1" <<'CHECK'
import json, sys
f, h1 = json.load(open(sys.argv[1])), float(sys.argv[2])
rise = f["fill_height_m"] / h1 - 1
if not 0.06 < rise < 0.14:
    print(f"fill {f['fill_height_m']} m after scales x 1.1, was {h1} m ({rise:+.1%})")
elif f["within_tolerance"]:
    print("a fill 10 % high is reported within tolerance")
elif not 0.85 < f["target_over_measured"] < 0.95:
    print(f"target / measured {f['target_over_measured']}")
CHECK
)
[ -z "$why" ] && pass "fill_height: scales x 1.1 re-run the check, raise the fill and are reported outside 2 % with scales that undo it" \
  || fail "fill_height after scales x 1.1" "$why"
finish
