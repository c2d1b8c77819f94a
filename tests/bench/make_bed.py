#!/usr/bin/env python3
"""Writes one sphere-bed case for both engines from the same initial state.

A lattice of slightly size-dispersed corn spheres, each offset at random, is dropped into an
open box (five aluminium planes) and settles under gravity. The same positions, radii,
materials, step and step count go into a repose run file (bed.json) and a LIGGGHTS data file +
input script (bed.data, in.bed), so the two engines differ only in their implementation.

usage: make_bed.py OUTDIR [--steps N]   (prints the number of spheres and the step)
"""
import argparse
import json
import math
import os
import random

# Materials at the pipeline's usual stiffness scale (G/100) written out as the scaled moduli,
# so that both engines get exactly the same numbers. LIGGGHTS takes Young's modulus: E = 2G(1+nu).
CORN = {"poisson_ratio": 0.4, "shear_modulus": 1.37e6, "density": 1180.0}
ALU = {"poisson_ratio": 0.34, "shear_modulus": 2.5e8, "density": 2700.0}
E_CORN = 2 * CORN["shear_modulus"] * (1 + CORN["poisson_ratio"])
E_ALU = 2 * ALU["shear_modulus"] * (1 + ALU["poisson_ratio"])
# restitution, static friction, rolling friction: corn-corn, corn-aluminium (the paper's Table 1)
CC = (0.37, 0.3, 0.05)
CA = (0.729, 0.342, 0.0515)

R_MEAN, R_SPREAD = 0.0025, 0.1  # radius 2.5 mm, uniform +-10 %
SPACING = 0.006   # lattice pitch: the largest diameter plus twice the random offset, and a gap
JITTER = 0.0002   # random offset of each lattice site, each axis
NX = NY = 14
NZ = 10
BOX = NX * SPACING  # square box side
TOP = 0.1           # LIGGGHTS domain height (nothing reaches it)
SKIN = 0.00025      # Verlet skin, both engines
STEP_FRACTION = 0.2


def rayleigh_time(r, m):
    return math.pi * r * math.sqrt(m["density"] / m["shear_modulus"]) / (
        0.1631 * m["poisson_ratio"] + 0.8766)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("outdir")
    ap.add_argument("--steps", type=int, default=7000)
    ap.add_argument("--seed", type=int, default=7)
    a = ap.parse_args()
    rng = random.Random(a.seed)
    r_min = R_MEAN * (1 - R_SPREAD)
    dt = STEP_FRACTION * rayleigh_time(r_min, CORN)

    spheres = []
    for k in range(NZ):
        for j in range(NY):
            for i in range(NX):
                r = R_MEAN * (1 + R_SPREAD * rng.uniform(-1, 1))
                p = [(i + 0.5) * SPACING + rng.uniform(-JITTER, JITTER),
                     (j + 0.5) * SPACING + rng.uniform(-JITTER, JITTER),
                     (k + 0.5) * SPACING + rng.uniform(-JITTER, JITTER)]
                spheres.append((p, r))

    os.makedirs(a.outdir, exist_ok=True)
    planes = [("bottom", [0, 0, 0], [0, 0, 1]), ("x0", [0, 0, 0], [1, 0, 0]),
              ("x1", [BOX, 0, 0], [-1, 0, 0]), ("y0", [0, 0, 0], [0, 1, 0]),
              ("y1", [0, BOX, 0], [0, -1, 0])]
    run = {
        "name": "bench-sphere-bed",
        "seed": a.seed,
        "threads": 1,
        "time": {"step": dt},
        "contact": {"rolling": "cdt"},
        "skin": SKIN,
        "materials": {"corn": CORN, "aluminium": ALU},
        "interactions": [
            {"pair": ["corn", "corn"], "restitution": CC[0], "static_friction": CC[1],
             "rolling_friction": CC[2]},
            {"pair": ["corn", "aluminium"], "restitution": CA[0], "static_friction": CA[1],
             "rolling_friction": CA[2]},
        ],
        "templates": [{"name": "ball", "material": "corn", "spheres": [[0, 0, 0, R_MEAN]]}],
        "walls": [{"name": n, "type": "plane", "material": "aluminium", "point": p, "normal": nv}
                  for n, p, nv in planes],
        "particles": [{"template": "ball", "position": p, "scale": r / R_MEAN}
                      for p, r in spheres],
        "output": {"timeseries_interval": 1.0, "progress_interval": 1000},
        # Half a step of slack so that both engines take exactly `steps` steps.
        "stop": {"max_time": (a.steps + 0.5) * dt},
    }
    with open(os.path.join(a.outdir, "bed.json"), "w") as f:
        json.dump(run, f, indent=1)

    with open(os.path.join(a.outdir, "bed.data"), "w") as f:
        f.write("sphere bed for repose vs LIGGGHTS\n\n%d atoms\n2 atom types\n\n" % len(spheres))
        f.write("0 %.6g xlo xhi\n0 %.6g ylo yhi\n0 %.6g zlo zhi\n\nAtoms\n\n" % (BOX, BOX, TOP))
        for n, (p, r) in enumerate(spheres, 1):
            # atom_style granular: id type diameter density x y z
            f.write("%d 1 %.17g %.17g %.17g %.17g %.17g\n" % (n, 2 * r, CORN["density"], *p))

    def pairs(a11, a12):
        return "%.17g %.17g %.17g 0.5" % (a11, a12, a12)  # 2-2 (wall-wall) never used

    with open(os.path.join(a.outdir, "in.bed"), "w") as f:
        f.write(f"""# sphere bed for repose vs LIGGGHTS (written by tests/bench/make_bed.py)
atom_style granular
atom_modify map array
boundary f f f
newton off
communicate single vel yes
units si
soft_particles yes
processors * 1 1
read_data bed.data
neighbor {SKIN} bin
neigh_modify delay 0
fix m1 all property/global youngsModulus peratomtype {E_CORN!r} {E_ALU!r}
fix m2 all property/global poissonsRatio peratomtype {CORN['poisson_ratio']} {ALU['poisson_ratio']}
fix m3 all property/global coefficientRestitution peratomtypepair 2 {pairs(CC[0], CA[0])}
fix m4 all property/global coefficientFriction peratomtypepair 2 {pairs(CC[1], CA[1])}
fix m5 all property/global coefficientRollingFriction peratomtypepair 2 {pairs(CC[2], CA[2])}
pair_style gran model hertz tangential history rolling_friction cdt
pair_coeff * *
timestep {dt!r}
fix gravi all gravity 9.81 vector 0.0 0.0 -1.0
""")
        for n, p, nv in planes:
            axis = "xyz"[[abs(c) for c in nv].index(1)]
            off = p["xyz".index(axis)]
            f.write(f"fix w_{n} all wall/gran model hertz tangential history rolling_friction cdt "
                    f"primitive type 2 {axis}plane {off!r}\n")
        f.write(f"""fix integr all nve/sphere
compute cn all contact/atom
compute ncontact all reduce sum c_cn
compute zmean all reduce ave z
thermo_style custom step atoms ke c_ncontact c_zmean
thermo_modify lost ignore norm no
thermo {a.steps}
run {a.steps}
""")
    print(len(spheres), repr(dt))


if __name__ == "__main__":
    main()
