#!/usr/bin/env python3
"""Writes the lifted-cylinder multi-sphere case for both repose and LIGGGHTS 3.8.

Input: a run file assembled by `repose prepare` for the aluminium cylinder (the mission's own
case: the variety's multi-sphere templates and mix, the materials and interactions, the
54 mm shell standing on an aluminium floor, the insertion region). The same templates, mix,
materials, stiffness scale, time step, skin, kernel count, insertion schedule, lift and simulated
time go into

  cyl.json   a repose run file (rolling model `cdt`, one thread) for `repose bench`;
  cyl_setup.json  the same stopped after one step (its CPU time is the set-up's);
  in.cyl     a LIGGGHTS input (run with -var nsteps N): `particletemplate/multisphere` per template (files tmpl_*.txt),
             `particledistribution/discrete/numberbased` with the mix, `insert/rate/region` in the
             same batches, `fix multisphere`, a zplane floor and the shell as an STL mesh
             (cyl.stl) lifted by `move/mesh linear/variable` at the same time and speed.

Each engine places its kernels with its own random generator, so the two heaps are replicates of
one experiment, not the same trajectory. The shell is exact in repose and a prism of --segments
flat facets in LIGGGHTS (facets at the shell's radius).

usage: make_cylinder.py RUN.json OUTDIR [--kernels N] [--fill-time S] [--batches B]
                         [--release S] [--lift-speed V] [--end S] [--seed N] [--segments K]
Prints: kernels spheres_per_kernel_mean dt steps
"""
import argparse
import json
import math
import os


def rayleigh_time(r, m, scale):
    return math.pi * r * math.sqrt(m["density"] / (m["shear_modulus"] * scale)) / (
        0.1631 * m["poisson_ratio"] + 0.8766)


def prime_at_least(n):
    # LIGGGHTS wants every random seed to be a prime above 10000.
    n = max(n, 10007)
    while any(n % d == 0 for d in range(2, int(n ** 0.5) + 1)):
        n += 1
    return n


def write_stl(path, radius, height, segments):
    # Open prism: every facet's plane at `radius` from the axis (vertices slightly outside).
    rv = radius / math.cos(math.pi / segments)
    pts = [(rv * math.cos(2 * math.pi * (k + 0.5) / segments),
            rv * math.sin(2 * math.pi * (k + 0.5) / segments)) for k in range(segments)]
    with open(path, "w") as f:
        f.write("solid cylinder\n")
        for k in range(segments):
            (x0, y0), (x1, y1) = pts[k], pts[(k + 1) % segments]
            a = 2 * math.pi * (k + 1) / segments
            n = (math.cos(a), math.sin(a), 0.0)
            for tri in (((x0, y0, 0), (x1, y1, 0), (x1, y1, height)),
                        ((x0, y0, 0), (x1, y1, height), (x0, y0, height))):
                f.write("facet normal %.9g %.9g %.9g\nouter loop\n" % n)
                for v in tri:
                    f.write("vertex %.9g %.9g %.9g\n" % v)
                f.write("endloop\nendfacet\n")
        f.write("endsolid cylinder\n")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("run")
    ap.add_argument("outdir")
    ap.add_argument("--kernels", type=int, default=200)
    ap.add_argument("--fill-time", type=float, default=0.25)
    ap.add_argument("--batches", type=int, default=10)
    ap.add_argument("--release", type=float, default=0.45)
    ap.add_argument("--lift-speed", type=float, default=0.1)
    ap.add_argument("--end", type=float, default=1.2)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--segments", type=int, default=72)
    a = ap.parse_args()
    run = json.load(open(a.run))
    os.makedirs(a.outdir, exist_ok=True)

    scale = run["time"].get("stiffness_scale", 1.0)
    frac = run["time"].get("step_fraction", 0.2)
    mats = run["materials"]
    names = list(mats)
    kernel_mat = run["templates"][0]["material"]
    rmin = min(s[3] for t in run["templates"] for s in t["spheres"])
    dt = frac * rayleigh_time(rmin, mats[kernel_mat], scale)
    steps = int(round(a.end / dt))
    skin = 0.1 * rmin

    walls = {w["type"]: w for w in run["walls"]}
    shell, floor = walls["cylinder"], walls["plane"]
    assert floor["normal"] == [0, 0, 1] and floor["point"][2] == 0, "floor must be z = 0"
    assert shell["axis"] == [0, 0, 1] and shell["base"][:2] == [0, 0], "shell on the z axis"
    ins = run["insertions"][0]
    # Half a millimetre inside the shell, for both engines (LIGGGHTS's overlap check at insertion
    # sees only particles, not the mesh).
    reg = dict(ins["region"], radius=ins["region"]["radius"] - 0.0005)
    assert reg["type"] == "cylinder" and reg["center"] == [0, 0]
    mix = ins["mix"]
    # The shell is cut to 20 mm above the insertion region in both engines: no kernel gets higher,
    # and LIGGGHTS bins its whole domain, which has to hold the lifted mesh.
    shell = dict(shell, height=min(shell["height"], reg["z_max"] + 0.02))

    # --- repose
    r = dict(run)
    r["name"] = "bench-cylinder"
    r["seed"] = a.seed
    r["threads"] = 1
    r["contact"] = {"rolling": "cdt"}
    r["time"] = {"step": dt, "stiffness_scale": scale}
    r["skin"] = skin
    r["insertions"] = [dict(ins, region=reg, count=a.kernels, start=0, duration=a.fill_time,
                            batches=a.batches, velocity=[0, 0, 0])]
    r["walls"] = [floor, dict(shell, motion={"start": a.release,
                                             "velocity": [0, 0, a.lift_speed]})]
    r["output"] = {"timeseries_interval": 1.0, "snapshot_interval": 0, "progress_interval": 1000}
    r["stop"] = {"max_time": (steps + 0.5) * dt}
    r.pop("source", None)
    with open(os.path.join(a.outdir, "cyl.json"), "w") as f:
        json.dump(r, f, indent=1)
    # The same case stopped after one step: its CPU time is the set-up's.
    with open(os.path.join(a.outdir, "cyl_setup.json"), "w") as f:
        json.dump(dict(r, stop={"max_time": 1.5 * dt}), f, indent=1)

    # --- LIGGGHTS
    def E(m):
        return 2 * m["shear_modulus"] * scale * (1 + m["poisson_ratio"])

    wall_mat = shell["material"]
    assert floor["material"] == wall_mat
    types = [kernel_mat, wall_mat]
    inter = {}
    for it in run["interactions"]:
        p, q = it["pair"]
        inter[(p, q)] = inter[(q, p)] = it

    dummy = {"restitution": 0.5, "static_friction": 0.3, "rolling_friction": 0.0}

    def table(key):
        # wall material with itself never meets: LIGGGHTS still wants a value
        out = []
        for p in types:
            for q in types:
                it = inter.get((p, q))
                if it is None:
                    assert p == q == wall_mat, f"no interaction {p}-{q} in the run file"
                    out.append(dummy[key])
                else:
                    out.append(it[key])
        return " ".join("%.17g" % v for v in out)

    tfix, dist = [], []
    total_w = sum(mix.values())
    spheres_per_kernel = 0.0
    for n, t in enumerate(run["templates"], 1):
        fn = "tmpl_%d.txt" % n
        with open(os.path.join(a.outdir, fn), "w") as f:
            for s in t["spheres"]:
                f.write("%.17g %.17g %.17g %.17g\n" % tuple(s))
        tfix.append(f"fix pts{n} all particletemplate/multisphere {prime_at_least(15485863 + 1000 * n)} atom_type 1 "
                    f"density constant {mats[kernel_mat]['density']!r} nspheres {len(t['spheres'])} "
                    f"ntry 1000000 spheres file {fn} scale 1.0 type {n}")
        w = mix.get(t["name"], 0) / total_w
        dist.append(f"pts{n} {w!r}")
        spheres_per_kernel += w * len(t["spheres"])
    fill_steps = a.fill_time / a.batches / dt
    every = max(1, int(round(fill_steps)))
    per_batch = a.kernels / a.batches
    rate = per_batch / (every * dt)
    release_step = int(math.ceil(a.release / dt))
    write_stl(os.path.join(a.outdir, "cyl.stl"), shell["radius"], shell["height"], a.segments)
    half = 0.12  # the heap of 400 kernels spreads to ~70 mm; LIGGGHTS drops what leaves
    top = shell["height"] + a.lift_speed * max(0.0, a.end - a.release) + 0.01
    model = "model hertz tangential history rolling_friction cdt"
    with open(os.path.join(a.outdir, "in.cyl"), "w") as f:
        f.write(f"""# lifted cylinder, multi-sphere kernels (written by tests/bench/make_cylinder.py)
atom_style granular
atom_modify map array
boundary f f f
newton off
communicate single vel yes
units si
soft_particles yes
region domain block {-half} {half} {-half} {half} -0.001 {top:.6g} units box
create_box 2 domain
neighbor {skin!r} bin
neigh_modify delay 0
fix m1 all property/global youngsModulus peratomtype {E(mats[kernel_mat])!r} {E(mats[wall_mat])!r}
fix m2 all property/global poissonsRatio peratomtype {mats[kernel_mat]['poisson_ratio']} {mats[wall_mat]['poisson_ratio']}
fix m3 all property/global coefficientRestitution peratomtypepair 2 {table('restitution')}
fix m4 all property/global coefficientFriction peratomtypepair 2 {table('static_friction')}
fix m5 all property/global coefficientRollingFriction peratomtypepair 2 {table('rolling_friction')}
pair_style gran {model}
pair_coeff * *
timestep {dt!r}
fix gravi all gravity 9.81 vector 0.0 0.0 -1.0
fix floor all wall/gran {model} primitive type 2 zplane 0.0
fix cad all mesh/surface file cyl.stl type 2
variable zero equal 0
variable vz equal (step>={release_step})*{a.lift_speed!r}
fix lift all move/mesh mesh cad linear/variable v_zero v_zero v_vz
fix shell all wall/gran {model} mesh n_meshes 1 meshes cad
""")
        f.write("\n".join(tfix) + "\n")
        f.write(f"fix pdd all particledistribution/discrete/numberbased {prime_at_least(32452843 + 1000 * a.seed)} "
                f"{len(dist)} {' '.join(dist)}\n")
        f.write(f"""region ins cylinder z 0 0 {reg['radius']!r} {reg['z_min']!r} {reg['z_max']!r} units box
fix ins all insert/rate/region seed {prime_at_least(86028121 + 1000 * a.seed)} distributiontemplate pdd nparticles {a.kernels} particlerate {rate!r} insert_every {every} overlapcheck yes all_in yes orientation random vel constant 0 0 0 region ins ntry_mc 10000
fix integr all multisphere
thermo_style custom step atoms
thermo_modify lost ignore norm no
thermo ${{nsteps}}
dump final all custom ${{nsteps}} final.dump x y z radius
run ${{nsteps}}
""")
    print(a.kernels, "%.4f" % spheres_per_kernel, repr(dt), steps)


if __name__ == "__main__":
    main()
