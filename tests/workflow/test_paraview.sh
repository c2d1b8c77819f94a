#!/usr/bin/env bash
# A heap the workflow made opens in ParaView as it ships: Debian's pvpython (with a private X
# server, scripts/pvpython-headless.sh, as docs/paraview.md says) reads a smoke run's final.xdmf with one vertex cell per sphere, the
# per-sphere arrays and the walls as their own grid, and renders it to a PNG that is not blank.
source "$(dirname "$0")/lib.sh"
[ -s "$R/runs.csv" ] || { fail "paraview" "needs the smoke results (test_smoke_pipeline.sh)"; finish; }
command -v pvpython >/dev/null && command -v Xvfb >/dev/null \
  || { fail "paraview" "pvpython or Xvfb missing (scripts/install-deps.sh installs them)"; finish; }
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
for run in $(ls -d "$R"/runs/*/ | head -1) $(ls -d "$R"/runs/aluminium_cylinder*/ 2>/dev/null | head -1); do
  id=$(basename "$run")
  [ -s "$run/final.xdmf" ] || { fail "paraview $id" "no final.xdmf beside result.h5"; continue; }
  out=$(timeout 300 bash scripts/pvpython-headless.sh scripts/pv_check_xdmf.py "$run/final.xdmf" --png "$T/$id.png" 2>&1)
  rc=$?
  printf '%s\n' "$out" > "$T/$id.out"
  why=$(/usr/bin/python3 - "$run/result.h5" "$T/$id.png" "$rc" "$T/$id.out" <<'CHECK'
import re, sys
import h5py
import matplotlib.image
h5, png, rc, log = sys.argv[1:]
out = open(log).read()
with h5py.File(h5) as f:
    m = f["/final/sphere_radius"].shape[0]
    walls = len(f["/walls"].attrs["names"])
s = re.search(r"^spheres: points (\d+) cells (\d+) arrays (.*)$", out, re.M)
w = re.search(r"^walls: points (\d+) cells (\d+) arrays (.*)$", out, re.M)
want = {"radius:1", "clump:1", "template:1", "velocity:3", "angular_velocity:3", "orientation:4"}
if rc != "0":
    print(f"pvpython exit {rc}: {out[-400:]}")
elif not s or int(s[1]) != m or int(s[2]) != m:
    print(f"spheres grid {s and s.group(0)}, result.h5 has {m} spheres")
elif not want <= set(s[3].split()):
    print(f"sphere arrays {s[3]}, missing {sorted(want - set(s[3].split()))}")
elif not w or int(w[2]) < walls or "wall:1" not in w[3].split():
    print(f"walls grid {w and w.group(0)} for {walls} walls")
else:
    img = matplotlib.image.imread(png)
    if img.ndim != 3 or img.shape[0] < 100 or img[..., :3].std() < 0.02:
        print(f"render {png}: shape {img.shape}, colour sd {img[..., :3].std():.3f} (blank?)")
CHECK
)
  [ -z "$why" ] && pass "paraview opens and renders $id ($(grep '^spheres:' <<<"$out" | cut -d' ' -f1-5))" \
    || fail "paraview $id" "$why"
done
finish
