#!/usr/bin/python3
"""The bad-input corpus (tests/corpus/README.md): runs every case of cases.txt against the built
engine, each in a fresh temporary folder holding a copy of base/ with the case's mutations
applied, and checks the exit code, that stderr names the file and the field, and, for a refused
input, that nothing was written (no new, changed or removed file, no temporary).

usage: run_corpus.py [--engine build/repose] [--only ID,...] [--family P,...] [--exclude P,...]
                     [--keep] [-v] [-j N]
Exit 0 when every case passes, 1 otherwise (one line per failing case).
"""
import argparse
import concurrent.futures
import hashlib
import json
import os
import re
import shlex
import shutil
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
SNAKEMAKE = os.environ.get("SNAKEMAKE", "/usr/bin/snakemake")


def parse_cases(path):
    """cases.txt: '@NAME command' lines define command aliases, '#' lines are comments, every
    other line is  id | command | mutations | rc | file | field  (cells split on ' | ')."""
    aliases, cases = {}, []
    with open(path) as f:
        for ln, line in enumerate(f, 1):
            line = line.rstrip("\n")
            if not line.strip() or line.startswith("#"):
                continue
            if line.startswith("@"):
                name, cmd = line[1:].split(" ", 1)
                aliases[name] = cmd.strip()
                continue
            cells = line.split(" | ")
            if len(cells) != 6:
                sys.exit(f"{path}:{ln}: {len(cells)} cells, expected 6 (separated by ' | ')")
            cid, cmd, mut, rc, file_, field = (c.strip() for c in cells)
            if any(c["id"] == cid for c in cases):
                sys.exit(f"{path}:{ln}: case id '{cid}' given twice")
            words = cmd.split(" ", 1)
            if words[0] in aliases:
                cmd = aliases[words[0]] + ("" if len(words) == 1 else " " + words[1])
            cases.append({"id": cid, "cmd": cmd, "mut": mut, "rc": int(rc),
                          "file": "" if file_ == "-" else file_,
                          "field": "" if field == "-" else field, "line": ln})
    return cases


# --- mutations ---------------------------------------------------------------------------------

def split_path(path):
    return [int(k) if re.fullmatch(r"\d+", k) else k for k in path.split(".")] if path else []


def json_edit(file, path, value=None, delete=False):
    with open(file) as f:
        doc = json.load(f)
    keys = split_path(path)
    node = doc
    for k in keys[:-1]:
        node = node[k]
    if delete:
        del node[keys[-1]]
    elif not keys:
        doc = value
    elif isinstance(node, list) and keys[-1] == len(node):
        node.append(value)
    else:
        node[keys[-1]] = value
    with open(file, "w") as f:
        json.dump(doc, f, indent=1)


def h5_edit(op, file, target, value=None):
    import h5py
    import numpy as np
    with h5py.File(file, "r+") as h5:
        if op == "h5del":
            del h5[target]
        elif op == "h5set":  # replace a dataset by the given JSON array (its dtype from the data)
            if target in h5:
                del h5[target]
            data = np.array(value)
            if data.dtype.kind == "U":
                data = data.astype("S")
            h5.create_dataset(target, data=data)
        elif op == "h5attr":  # set an attribute: group@name
            obj, name = target.split("@")
            if name in h5[obj].attrs:
                del h5[obj].attrs[name]
            if value is not None:
                h5[obj].attrs[name] = np.bytes_(value) if isinstance(value, str) else value
        elif op == "h5scale":  # multiply a dataset's values
            h5[target][...] = h5[target][...] * value
        elif op == "h5fill":  # set every value of a dataset
            h5[target][...] = value
        elif op == "h5type":  # rewrite a dataset with another dtype (e.g. "S8": strings)
            data = h5[target][...].astype(value)
            del h5[target]
            h5.create_dataset(target, data=data)
        elif op == "h5rows":  # keep the first N rows of every dataset of a group
            for name in list(h5[target]):
                data = h5[target][name][:value]
                del h5[target][name]
                h5[target].create_dataset(name, data=data)
        elif op == "h5group":  # replace an object by an empty group
            del h5[target]
            h5.create_group(target)


def write_binary_stl(path, count=None):
    import struct
    vertices = [tuple(float(x) for x in line.split()[1:4])
                for line in open(path) if line.strip().startswith("vertex")]
    facets = [vertices[k:k + 3] for k in range(0, len(vertices), 3)]
    out = b"corpus binary stl".ljust(80, b" ")
    out += struct.pack("<I", len(facets) if count is None else count)
    for f in facets:
        out += struct.pack("<3f", 0, 0, 0) + b"".join(struct.pack("<3f", *v) for v in f) + b"\0\0"
    open(path, "wb").write(out)


def unescape(s):
    return s.encode().decode("unicode_escape")


def apply(op_text, work):
    """One mutation; the forms are listed in README.md."""
    op, _, arg = op_text.strip().partition(" ")
    arg = arg.strip()
    p = lambda rel: os.path.join(work, rel)
    if op in ("set", "del"):
        target, _, value = arg.partition("=")
        file, _, path = target.partition(":")
        if op == "del":
            json_edit(p(file), path, delete=True)
        else:
            json_edit(p(file), path, json.loads(value))
    elif op == "sub":  # textual: FILE:OLD=>NEW (the first occurrence; OLD must be there)
        file, _, rest = arg.partition(":")
        old, _, new = rest.partition("=>")
        text = open(p(file), encoding="latin-1").read()
        old, new = unescape(old), unescape(new)
        if old not in text:
            raise ValueError(f"sub: '{old}' not in {file}")
        open(p(file), "w", encoding="latin-1").write(text.replace(old, new, 1))
    elif op == "write":  # FILE=TEXT (backslash escapes)
        file, _, text = arg.partition("=")
        os.makedirs(os.path.dirname(p(file)) or work, exist_ok=True)
        open(p(file), "w", encoding="latin-1").write(unescape(text))
    elif op == "append":
        file, _, text = arg.partition("=")
        open(p(file), "a", encoding="latin-1").write(unescape(text))
    elif op == "bytes":  # FILE=N: N zero bytes
        file, _, n = arg.partition("=")
        open(p(file), "wb").write(b"\0" * int(n))
    elif op == "rm":
        path = p(arg)
        shutil.rmtree(path) if os.path.isdir(path) and not os.path.islink(path) else os.remove(path)
    elif op == "mkdir":
        os.makedirs(p(arg))
    elif op == "ln":  # TARGET=>LINK
        target, _, link = arg.partition("=>")
        os.symlink(target.replace("{tmp}", work), p(link))
    elif op == "cp":  # FROM=>TO
        src, _, dst = arg.partition("=>")
        shutil.copytree(p(src), p(dst)) if os.path.isdir(p(src)) else shutil.copy(p(src), p(dst))
    elif op == "stlbin":  # FILE[=COUNT]: the ASCII STL rewritten as binary (header count COUNT)
        file, _, count = arg.partition("=")
        write_binary_stl(p(file), int(count) if count else None)
    elif op in ("h5del", "h5set", "h5attr", "h5scale", "h5fill", "h5type", "h5rows", "h5group"):
        target, _, value = arg.partition("=")
        file, _, obj = target.partition(":")
        h5_edit(op, p(file), obj, json.loads(value) if value else None)
    else:
        raise ValueError(f"unknown mutation '{op}'")


# --- the tree before and after ----------------------------------------------------------------

def snapshot(root):
    out = {}
    for d, dirs, files in os.walk(root):
        for name in dirs + files:
            path = os.path.join(d, name)
            rel = os.path.relpath(path, root)
            if os.path.islink(path):
                out[rel] = ("link", os.readlink(path))
            elif os.path.isdir(path):
                out[rel] = ("dir",)
            else:
                with open(path, "rb") as f:
                    out[rel] = ("file", hashlib.sha256(f.read()).hexdigest())
    return out


def changes(before, after):
    added = sorted(set(after) - set(before))
    removed = sorted(set(before) - set(after))
    changed = sorted(k for k in set(before) & set(after) if before[k] != after[k])
    return ([f"+{k}" for k in added] + [f"-{k}" for k in removed] + [f"~{k}" for k in changed])


# --- one case ----------------------------------------------------------------------------------

def make_base(engine, base_dir):
    """base/ plus the generated state.h5: a synthetic cone heap that `repose measure` measures."""
    import h5py
    import numpy as np
    shutil.copytree(os.path.join(HERE, "base"), base_dir, symlinks=True)
    r, slope = 0.003, np.tan(np.radians(30))
    centres = []
    for i in range(-15, 16):
        for j in range(-15, 16):
            x, y = 2 * r * i, 2 * r * j
            top = 0.05 - slope * np.hypot(x, y)
            z = r
            while z + r <= top:
                centres.append((x, y, z))
                z += 2 * r
    centres = np.array(centres)
    inside = centres[np.hypot(centres[:, 0], centres[:, 1]) <= 0.024]
    mass = 1180 * 4 / 3 * np.pi * r ** 3
    with h5py.File(os.path.join(base_dir, "state.h5"), "w") as h5:
        h5.attrs["format"] = np.bytes_("repose-result")
        h5.attrs["format_version"] = np.int64(1)
        g = h5.create_group("templates/0")
        g.attrs["name"] = np.bytes_("sphere")
        g.attrs["mass"] = mass
        g.create_dataset("spheres", data=np.array([[0, 0, 0, r]]))
        for name, c in (("final", centres), ("release", inside[inside[:, 2] < 0.03])):
            s = h5.create_group(name)
            s.attrs["time"] = 1.0
            n = len(c)
            s.create_dataset("position", data=c)
            s.create_dataset("orientation", data=np.tile([1.0, 0, 0, 0], (n, 1)))
            s.create_dataset("velocity", data=np.zeros((n, 3)))
            s.create_dataset("angular_velocity", data=np.zeros((n, 3)))
            s.create_dataset("template", data=np.zeros(n, dtype=np.int32))
            s.create_dataset("scale", data=np.ones(n))
            s.create_dataset("sphere_position", data=c)
            s.create_dataset("sphere_radius", data=np.full(n, r))
            s.create_dataset("sphere_clump", data=np.arange(n, dtype=np.int32))


def run_case(case, engine, base_dir, keep):
    work = tempfile.mkdtemp(prefix=f"corpus-{case['id']}-")
    try:
        tree = os.path.join(work, "in")
        shutil.copytree(base_dir, tree, symlinks=True)
        for m in filter(None, (s.strip() for s in case["mut"].split(" ; "))):
            if m != "-":
                try:
                    apply(m.replace("{tmp}", tree), tree)
                except Exception as e:  # a broken case, not an engine failure: say which
                    return [f"mutation '{m}' failed: {e!r}"], "", 0.0, work
        before = snapshot(tree)
        cmd = case["cmd"].replace("{tmp}", tree).replace("{repo}", REPO)
        argv = shlex.split(cmd)
        if argv[0] == "repose":
            argv[0] = engine
        elif argv[0] == "snakemake":
            argv[0] = SNAKEMAKE
        cwd = REPO if argv[0] == SNAKEMAKE else tree
        env = dict(os.environ, OMP_NUM_THREADS="1")
        t0 = time.time()
        p = subprocess.run(argv, cwd=cwd, env=env, stdin=subprocess.DEVNULL,
                           capture_output=True, text=True, errors="replace", timeout=600)
        elapsed = time.time() - t0
        problems = []
        if p.returncode != case["rc"]:
            problems.append(f"exit {p.returncode}, expected {case['rc']}")
        err = p.stderr + (p.stdout if argv[0] == SNAKEMAKE else "")
        for what in ("file", "field"):
            if case[what] and case[what] not in err:
                problems.append(f"stderr lacks the {what} '{case[what]}'")
        if case["rc"] == 0 and "--out" in argv[:-1]:
            out = os.path.join(cwd, argv[argv.index("--out") + 1])
            if not os.path.exists(out):
                problems.append(f"exit 0 but no {argv[argv.index('--out') + 1]}")
        if case["rc"] != 0:
            written = changes(before, snapshot(tree))
            if written:
                problems.append("wrote " + " ".join(written[:5]))
        last = (err.strip().splitlines() or [""])[-1][:300] if case["rc"] != 0 else ""
        for line in err.strip().splitlines():
            if "error" in line:
                last = line[:300]
                break
        return problems, last, elapsed, work
    finally:
        if not keep:
            shutil.rmtree(work, ignore_errors=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--engine", default=os.path.join(REPO, "build", "repose"))
    ap.add_argument("--cases", default=os.path.join(HERE, "cases.txt"))
    ap.add_argument("--only", default="", help="comma-separated case ids")
    ap.add_argument("--family", default="", help="run the cases whose id starts so (comma-separated)")
    ap.add_argument("--exclude", default="", help="leave out the cases whose id starts so")
    ap.add_argument("--keep", action="store_true", help="keep each case's folder")
    ap.add_argument("--jobs", "-j", type=int, default=os.cpu_count() or 1,
                    help="cases run side by side (default: the number of CPUs)")
    ap.add_argument("--verbose", "-v", action="store_true", help="print every case's message")
    a = ap.parse_args()
    engine = os.path.abspath(a.engine)
    if not os.access(engine, os.X_OK):
        sys.exit(f"run_corpus: no engine at {engine} (build first, or --engine)")
    cases = parse_cases(a.cases)
    if a.only:
        want = set(a.only.split(","))
        cases = [c for c in cases if c["id"] in want]
    if a.family:
        cases = [c for c in cases if c["id"].startswith(tuple(a.family.split(",")))]
    if a.exclude:
        cases = [c for c in cases if not c["id"].startswith(tuple(a.exclude.split(",")))]
    base_root = tempfile.mkdtemp(prefix="corpus-base-")
    failed = 0
    t0 = time.time()
    try:
        base_dir = os.path.join(base_root, "base")
        make_base(engine, base_dir)
        # Each case in its own folder: they run side by side (the engine is single-threaded).
        with concurrent.futures.ThreadPoolExecutor(max_workers=a.jobs) as pool:
            results = list(pool.map(lambda c: run_case(c, engine, base_dir, a.keep), cases))
        for c, (problems, message, elapsed, work) in zip(cases, results):
            if problems:
                failed += 1
                print(f"FAIL {c['id']} (cases.txt:{c['line']}): {'; '.join(problems)}"
                      f"\n     {message}" + (f"\n     kept {work}" if a.keep else ""))
            elif a.verbose:
                print(f"PASS {c['id']} ({elapsed:.1f} s) {message}")
    finally:
        shutil.rmtree(base_root, ignore_errors=True)
    n_ok = sum(1 for c in cases if c["rc"] == 0)
    print(f"corpus: {len(cases) - failed} of {len(cases)} cases pass ({n_ok} valid inputs, "
          f"{len(cases) - n_ok} refusals) in {time.time() - t0:.0f} s")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
