#!/usr/bin/python3
"""Keeps the small, readable artefacts of one results folder (a variety or a synthetic case) in a
folder that can be committed, so that numbers quoted from a long run can still be checked after
the machine that held the run is gone (the development machine need not keep anything between
sittings).

    /usr/bin/python3 scripts/keep-evidence.py SOURCE DEST [--also PATH]... [--root DIR]
                                              [--max-kib N]

Kept: every .json, .csv, .tsv, .yaml, .md and .txt file under SOURCE, and the figures (.png) and
the self-contained HTML report, so that what the report showed can still be read; all outside the
run directories (a directory holding a run.json: its result.h5, state and measurement are the
bulk; ledger.csv lists every run, and the kept manifests hold the sha256 of every file the kept
artefacts were made from, the runs' files included). --also adds files from elsewhere (a synthetic case's
sealed answer, proof.json), each with its manifest, or folders, kept as SOURCE is (a synthetic
case's variety folder). Each file keeps its path relative to --root (default: the current
directory, where the workflow ran), so `repose audit DEST/<SOURCE> --root DEST` checks the kept
files against their manifests and each other, and names as MISSING only what was left out.
Snakemake's per-job timing files (SOURCE/benchmarks, one file per job) are packed into one archive,
DEST/benchmarks.tar.gz, whose SHA-256 EVIDENCE.md records; `tar -xzf benchmarks.tar.gz` in DEST
puts them back at their paths. DEST/EVIDENCE.md says where it came from. DEST must not exist; it is written under a temporary
name and renamed, so a failure leaves nothing behind.
"""
import argparse
import datetime
import gzip
import hashlib
import os
import platform
import shutil
import subprocess
import sys
import tarfile
import tempfile

KEPT = (".json", ".csv", ".tsv", ".yaml", ".md", ".txt", ".png", ".html")
MANIFEST = ".manifest.json"


def fail(message):
    sys.exit(f"keep-evidence: {message}")


def kept_files(source):
    """Paths under source, relative to it, that are kept; and the run directories left out."""
    files, runs = [], 0
    for top, dirs, names in os.walk(source):
        if "run.json" in names and top != source:
            runs += 1
            dirs[:] = []
            continue
        if top == source:
            # The experiment registry's snapshots of earlier invocations (docs/workflow.md,
            # "Experiments"): evidence keeps the folder as it is now.
            dirs[:] = [d for d in dirs if d != "experiments"]
        dirs.sort()
        files += [os.path.relpath(os.path.join(top, n), source) for n in sorted(names)
                  if n.endswith(KEPT) and not n.startswith(".")]
    return files, runs


def pack(tmp, rel):
    """Packs tmp/rel (a folder) into tmp/benchmarks.tar.gz and removes it; returns the number of
    files packed and the archive's SHA-256. Members are sorted, owned by 0 and dated 0, so the
    same files make the same archive."""
    folder = os.path.join(tmp, rel)
    names = []
    for top, dirs, files in os.walk(folder):
        dirs.sort()
        names += [os.path.join(top, n) for n in sorted(files)]
    archive = os.path.join(tmp, "benchmarks.tar.gz")

    def normalised(info):
        info.uid = info.gid = 0
        info.uname = info.gname = ""
        info.mtime = 0
        return info

    with open(archive, "wb") as raw:
        # mtime=0 in the gzip header too, or the archive's hash would change with the clock.
        with gzip.GzipFile(fileobj=raw, mode="wb", mtime=0) as gz:
            with tarfile.open(fileobj=gz, mode="w") as tar:
                for n in names:
                    tar.add(n, arcname=os.path.relpath(n, tmp), recursive=False,
                            filter=normalised)
    shutil.rmtree(folder)
    with open(archive, "rb") as f:
        return len(names), hashlib.sha256(f.read()).hexdigest()


def git_commit(path):
    try:
        out = subprocess.run(["git", "-C", path, "rev-parse", "HEAD"], capture_output=True,
                             text=True, check=True)
        dirty = subprocess.run(["git", "-C", path, "status", "--porcelain", "--untracked-files=no"],
                               capture_output=True, text=True, check=True).stdout.strip()
        return out.stdout.strip() + (" (with uncommitted changes)" if dirty else "")
    except (OSError, subprocess.CalledProcessError):
        return "unknown (not a git checkout)"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("source")
    ap.add_argument("dest")
    ap.add_argument("--also", action="append", default=[], metavar="PATH")
    ap.add_argument("--root", default=".", help="the folder the workflow ran in (default: .)")
    ap.add_argument("--max-kib", type=int, default=4096,
                    help="refuse to keep more than this (default 4096)")
    a = ap.parse_args()
    if not os.path.isdir(a.source):
        fail(f"{a.source}: no such results folder")
    if os.path.exists(a.dest):
        fail(f"{a.dest}: exists already; evidence is kept once, remove it first to remake it")
    for f in a.also:
        if not os.path.exists(f):
            fail(f"--also {f}: no such file or folder")
    root = os.path.abspath(a.root)

    def under_root(path):
        rel = os.path.relpath(os.path.abspath(path), root)
        if rel == ".." or rel.startswith("../"):
            fail(f"{path}: not under --root {a.root}; give the folder the workflow ran in")
        return rel

    files, runs = kept_files(a.source)
    if not files:
        fail(f"{a.source}: no .json/.csv/.tsv/.yaml/.md/.txt/.png/.html artefact to keep")
    source_rel = under_root(a.source)
    pairs = [(os.path.join(a.source, f), os.path.join(source_rel, f)) for f in files]
    for f in a.also:
        if os.path.isdir(f):
            more, n = kept_files(f)
            runs += n
            pairs += [(os.path.join(f, x), os.path.join(under_root(f), x)) for x in more]
            continue
        for p in (f, f + MANIFEST) if os.path.exists(f + MANIFEST) else (f,):
            pairs.append((p, under_root(p)))
    total = sum(os.path.getsize(p) for p, _ in pairs)
    if total > a.max_kib * 1024:
        fail(f"{a.source}: {total / 1024:.0f} KiB to keep, more than --max-kib {a.max_kib}")

    parent = os.path.dirname(os.path.abspath(a.dest))
    os.makedirs(parent, exist_ok=True)
    tmp = tempfile.mkdtemp(prefix=".keep-evidence-", dir=parent)
    try:
        for src, rel in pairs:
            out = os.path.join(tmp, rel)
            os.makedirs(os.path.dirname(out), exist_ok=True)
            shutil.copy2(src, out)
        packed = None
        if os.path.isdir(os.path.join(tmp, source_rel, "benchmarks")):
            packed = pack(tmp, os.path.join(source_rel, "benchmarks"))
        now = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
        with open(os.path.join(tmp, "EVIDENCE.md"), "w") as f:
            f.write(f"# Evidence kept from {os.path.abspath(a.source)}\n\n"
                    f"- kept {now} by scripts/keep-evidence.py, on {platform.node()} "
                    f"({os.cpu_count()} CPUs, {platform.machine()})\n"
                    f"- the checkout that made it: {git_commit(a.source)}\n"
                    f"- {len(pairs)} files, {total / 1024:.0f} KiB; {runs} run directories left "
                    f"out (ledger.csv lists the runs; the kept manifests hold the sha256 of every "
                    f"file the kept artefacts were made from)\n")
            if a.also:
                f.write("- from elsewhere: " + ", ".join(under_root(x) for x in a.also) + "\n")
            f.write(f"\nEach file is at its path relative to the folder the workflow ran in "
                    f"({root}). To check the kept files against their manifests and each "
                    f"other:\n\n    build/repose audit {a.dest}/{source_rel} --root {a.dest}\n\n"
                    f"It names as MISSING what was left out: the run directories' files that "
                    f"the kept manifests record as inputs, the engine binary, and the checkout's "
                    f"own files (data/paper, the report template) that the figures and report "
                    f"were made from, each with the kept artefacts made from it (DOWNSTREAM). "
                    f"Anything else (CHANGED, STALE, TAMPERED, INVALID) is a kept file that "
                    f"differs from what its manifests record.\n")
            if packed:
                f.write(f"\n- benchmarks.tar.gz: {source_rel}/benchmarks (Snakemake's per-job "
                        f"timing files, {packed[0]} files) packed into one archive; sha256 "
                        f"{packed[1]}. `tar -xzf benchmarks.tar.gz` here puts them back.\n")
        os.rename(tmp, a.dest)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    print(f"keep-evidence: {a.dest}: {len(pairs)} files, {total / 1024:.0f} KiB "
          f"({runs} run directories left out)")


if __name__ == "__main__":
    main()
