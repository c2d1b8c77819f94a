"""The experiment registry: one row per invocation of the workflow, in SQLite.

``<results>/<variety>/experiments.sqlite`` records, for each invocation (an *experiment*): its
id (UTC start time and the first 8 hex digits of the merged config's SHA-256), start and end
time, host, command line, the merged config and its hash, the hash of every file of the variety
folder and of the other inputs, the engine's identity, the checkout's git commit and whether its
tracked files were changed, its status, the simulations it made and reused with their engine CPU
time, and its outcomes read from the result files (fits, roots, calibration, verification, the
loop's verdict, the report). At a successful end its small artefacts are copied to
``<results>/<variety>/experiments/<id>/`` (the snapshot), which no later invocation writes.

The workflow calls ``on_start`` and ``on_end`` from its onstart/onsuccess/onerror handlers
(workflow/Snakefile); ``scripts/experiments.py list|show|diff`` reads the registry (``main``).
Every write is one transaction; a registry that cannot be read is a ``RegistryError`` naming
the file, never a traceback (docs/workflow.md, "Experiments").
"""
import argparse
import csv
import datetime
import glob
import hashlib
import json
import math
import os
import shlex
import shutil
import socket
import sqlite3
import subprocess
import sys

SCHEMA = "repose.experiments/1"
DB_NAME = "experiments.sqlite"
SNAPSHOT_DIR = "experiments"
# What a snapshot keeps, relative to the variety's results folder: the top-level tables and JSON
# (their manifests are *.json too), the fits, figures and report, and the loop's summary. Not the
# run folders (the bulk, shared between experiments), logs or benchmarks.
SNAPSHOT_GLOBS = ("*.csv", "*.json", "fit/**", "figures/**", "report/**", "loop/summary.json",
                  "loop/summary.json.manifest.json")

# The roots of the manifests' hash chain (on_end, chain_roots). A registry made before them gets
# the table from the first invocation that writes, so its schema stays repose.experiments/1;
# where the table is not there, no roots are recorded.
CHAIN_TABLE = """chain_roots (experiment TEXT NOT NULL REFERENCES experiments(id),
  path TEXT NOT NULL, manifest_sha256 TEXT NOT NULL, PRIMARY KEY (experiment, path));
"""

TABLES = """
CREATE TABLE meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE experiments (
  id TEXT PRIMARY KEY, variety TEXT, results TEXT, status TEXT NOT NULL,
  start_utc TEXT NOT NULL, end_utc TEXT, host TEXT, command TEXT, config TEXT,
  config_sha256 TEXT, data_sha256 TEXT, engine TEXT, git_commit TEXT, git_dirty INTEGER,
  simulations_made INTEGER, simulations_reused INTEGER, engine_cpu_time_s REAL,
  outcomes TEXT, report TEXT, snapshot TEXT, message TEXT);
CREATE TABLE inputs (experiment TEXT NOT NULL REFERENCES experiments(id), path TEXT NOT NULL,
  sha256 TEXT, PRIMARY KEY (experiment, path));
CREATE TABLE runs (experiment TEXT NOT NULL REFERENCES experiments(id), run TEXT NOT NULL,
  end_utc TEXT, cpu_time_s REAL, PRIMARY KEY (experiment, run));
CREATE TABLE snapshot_files (experiment TEXT NOT NULL REFERENCES experiments(id),
  path TEXT NOT NULL, sha256 TEXT NOT NULL, PRIMARY KEY (experiment, path));
""" + "CREATE TABLE " + CHAIN_TABLE
# Folders of a results tree that hold no artefacts of a rule, as `repose audit` skips them.
NOT_ARTEFACTS = ("logs", "benchmarks", ".snakemake", SNAPSHOT_DIR)
MANIFEST_SUFFIX = ".manifest.json"


class RegistryError(Exception):
    """A registry that cannot be read or written, or an unknown experiment: the message names
    the file or the id."""


# ---------------------------------------------------------------------------------------------
# Small pure helpers


def utc_now():
    return datetime.datetime.now(datetime.timezone.utc)


def iso(t):
    return t.isoformat(timespec="milliseconds")


def parse_time(s):
    """An ISO time as the manifests write it (with an offset); None if it is not one."""
    try:
        t = datetime.datetime.fromisoformat(s)
    except (TypeError, ValueError):
        return None
    return t if t.tzinfo else t.replace(tzinfo=datetime.timezone.utc)


def canonical_json(obj):
    return json.dumps(obj, sort_keys=True, separators=(",", ":"), default=str)


def config_sha256(config):
    return hashlib.sha256(canonical_json(config).encode()).hexdigest()


def experiment_id(start, config_hash, taken=()):
    """'20261222T134501Z-1a2b3c4d'; a suffix -2, -3, ... if that is taken."""
    base = f"{start.strftime('%Y%m%dT%H%M%SZ')}-{config_hash[:8]}"
    eid, n = base, 1
    while eid in taken:
        n += 1
        eid = f"{base}-{n}"
    return eid


def sha256_file(path):
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def folder_hashes(folder):
    """Every file under folder (hidden ones too), relative path -> SHA-256, and one digest of
    them all (over the sorted 'path sha256' lines)."""
    files = {}
    for top, dirs, names in os.walk(folder):
        dirs.sort()
        for n in sorted(names):
            p = os.path.join(top, n)
            if os.path.isfile(p):
                files[os.path.relpath(p, folder)] = sha256_file(p)
    digest = hashlib.sha256("".join(f"{p} {h}\n" for p, h in sorted(files.items())).encode())
    return digest.hexdigest(), files


def flatten(obj, prefix=""):
    """Nested mappings as dotted keys; lists and scalars as values."""
    if isinstance(obj, dict) and obj:
        out = {}
        for k, v in obj.items():
            out.update(flatten(v, f"{prefix}{k}."))
        return out
    return {prefix[:-1]: obj}


def git_state(repo):
    """(commit, dirty) of the checkout at repo: dirty when a tracked file differs from the
    commit; (None, None) when repo is not a git checkout."""
    try:
        commit = subprocess.run(["git", "-C", repo, "rev-parse", "HEAD"], capture_output=True,
                                text=True, check=True).stdout.strip()
        status = subprocess.run(["git", "-C", repo, "status", "--porcelain",
                                 "--untracked-files=no"], capture_output=True, text=True,
                                check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return None, None
    return commit, bool(status)


# ---------------------------------------------------------------------------------------------
# The database


def db_path(results):
    return os.path.join(results, DB_NAME)


def _check(con, path):
    try:
        ok = con.execute("PRAGMA quick_check").fetchone()
        if not ok or ok[0] != "ok":
            raise RegistryError(f"{path}: damaged experiment registry (SQLite quick_check: "
                                f"{ok[0] if ok else 'no answer'}); move it aside to start a "
                                "new one")
        row = con.execute("SELECT value FROM meta WHERE key = 'schema'").fetchone()
    except sqlite3.DatabaseError as e:
        raise RegistryError(f"{path}: not a readable experiment registry ({e}); move it aside "
                            "to start a new one") from None
    if not row or row[0] != SCHEMA:
        raise RegistryError(f"{path}: not an experiment registry of schema {SCHEMA} "
                            f"(found {row[0] if row else 'none'})")


def connect(path, write=False):
    """A connection to the registry at path, checked. Read-only unless write; with write, a
    missing (or empty) file is made with the tables, in one transaction."""
    if not write:
        if not os.path.isfile(path):
            raise RegistryError(f"{path}: no experiment registry (the workflow makes it on its "
                                "first invocation)")
        if os.path.getsize(path) == 0:
            raise RegistryError(f"{path}: empty file, not an experiment registry (truncated?)")
        try:
            con = sqlite3.connect(f"file:{os.path.abspath(path)}?mode=ro", uri=True, timeout=30)
        except sqlite3.Error as e:
            raise RegistryError(f"{path}: cannot open the experiment registry ({e})") from None
        _check(con, path)
        return con
    new = not os.path.exists(path) or os.path.getsize(path) == 0
    os.makedirs(os.path.dirname(path) or ".", exist_ok=True)
    try:
        con = sqlite3.connect(path, timeout=30)
        if new:
            with con:
                con.executescript("BEGIN;" + TABLES +
                                  f"INSERT INTO meta VALUES ('schema', '{SCHEMA}'); COMMIT;")
    except sqlite3.Error as e:
        raise RegistryError(f"{path}: cannot write the experiment registry ({e})") from None
    _check(con, path)
    try:
        with con:
            con.execute("CREATE TABLE IF NOT EXISTS " + CHAIN_TABLE)
    except sqlite3.Error as e:
        raise RegistryError(f"{path}: cannot write the experiment registry ({e})") from None
    return con


def _write(con, path, statements):
    """Run (sql, args) pairs as one transaction: all or none."""
    try:
        with con:
            for sql, args in statements:
                con.execute(sql, args)
    except sqlite3.Error as e:
        raise RegistryError(f"{path}: writing the experiment registry failed, nothing was "
                            f"recorded ({e})") from None


# ---------------------------------------------------------------------------------------------
# What the workflow records


def input_hashes(paths):
    """path -> SHA-256 of each file named (None if absent); a folder adds each of its files."""
    out = {}
    for p in paths:
        if os.path.isdir(p):
            for rel, h in folder_hashes(p)[1].items():
                out[os.path.join(p, rel)] = h
        else:
            out[p] = sha256_file(p) if os.path.isfile(p) else None
    return out


def on_start(results, config, argv, variety_dir, inputs, engine, repo, start=None):
    """Record the experiment as running; returns its id. ``inputs``: further files whose hashes
    are recorded (materials, containers, engine defaults); ``engine``: its identity (dict)."""
    start = start or utc_now()
    path = db_path(results)
    con = connect(path, write=True)
    try:
        chash = config_sha256(config)
        taken = {r[0] for r in con.execute("SELECT id FROM experiments")}
        eid = experiment_id(start, chash, taken)
        data_hash, data_files = folder_hashes(variety_dir)
        hashes = {os.path.join(variety_dir, rel): h for rel, h in data_files.items()}
        hashes.update(input_hashes(inputs))
        commit, dirty = git_state(repo)
        rows = [("INSERT INTO experiments (id, variety, results, status, start_utc, host, "
                 "command, config, config_sha256, data_sha256, engine, git_commit, git_dirty) "
                 "VALUES (?, ?, ?, 'running', ?, ?, ?, ?, ?, ?, ?, ?, ?)",
                 (eid, config.get("variety"), results, iso(start), socket.gethostname(),
                  json.dumps(list(argv)), canonical_json(config), chash, data_hash,
                  canonical_json(engine), commit, None if dirty is None else int(dirty)))]
        rows += [("INSERT INTO inputs VALUES (?, ?, ?)", (eid, p, h)) for p, h in hashes.items()]
        _write(con, path, rows)
    finally:
        con.close()
    return eid


def read_cpu_time(benchmark):
    """cpu_time of a Snakemake benchmark file; None if absent or unreadable."""
    try:
        with open(benchmark) as f:
            rows = list(csv.DictReader(f, delimiter="\t"))
        return sum(float(r["cpu_time"]) for r in rows) if rows else None
    except (OSError, KeyError, ValueError):
        return None


def simulations(results, start, end):
    """Run folders (stage/run_id) with a result.h5 manifest: those whose end time falls in
    [start, end] as {run: (end_utc, cpu_time_s)}, and the runs used (the ledger's, or all
    present when there is no ledger) that were made before."""
    made, present = {}, set()
    for m in sorted(glob.glob(os.path.join(results, "*", "*", "result.h5.manifest.json"))):
        stage, run_id = m.split(os.sep)[-3:-1]
        if stage in (SNAPSHOT_DIR, "logs", "benchmarks"):
            continue
        run = f"{stage}/{run_id}"
        present.add(run)
        try:
            with open(m) as f:
                end_utc = json.load(f).get("end_utc")
        except (OSError, ValueError):
            continue
        t = parse_time(end_utc)
        if t is not None and start <= t <= end:
            cpu = read_cpu_time(os.path.join(results, "benchmarks", "simulate", stage,
                                             f"{run_id}.tsv"))
            made[run] = (end_utc, cpu)
    used = present
    ledger = os.path.join(results, "ledger.csv")
    if os.path.isfile(ledger):
        try:
            with open(ledger) as f:
                used = {f"{r['stage']}/{r['run_id']}" for r in csv.DictReader(f)}
        except (OSError, KeyError, csv.Error):
            pass
    return made, sorted(used - set(made))


def _load(path):
    try:
        with open(path) as f:
            return json.load(f)
    except FileNotFoundError:
        return None
    except (OSError, ValueError) as e:
        return {"unreadable": f"{path}: {e}"}


def read_outcomes(results):
    """The outcomes found in the results folder; a part whose file is absent is left out."""
    out = {}
    fits = {}
    for f in sorted(glob.glob(os.path.join(results, "fit", "*.json"))):
        if f.endswith(".manifest.json"):
            continue
        d = _load(f) or {}
        s = d.get("surface", {}) if isinstance(d, dict) else {}
        name = d.get("container") or os.path.basename(f)[:-5]
        fits[name] = {"response": d.get("response"), "coefficients": s.get("coefficients"),
                      "standard_errors": s.get("standard_errors"),
                      "r_squared": s.get("r_squared"),
                      "adjusted_r_squared": s.get("adjusted_r_squared"),
                      **({"unreadable": d["unreadable"]} if "unreadable" in d else {})}
    if fits:
        out["fits"] = fits
    roots = _load(os.path.join(results, "roots.json"))
    if isinstance(roots, dict):
        out["roots"] = [{"group": k, **{key: r.get(key) for key in (
            "x1", "x2", "kind", "admissible", "inside_design_box", "standard_errors")}}
            for k, r in enumerate(roots.get("roots", []), start=1)]
    cal = _load(os.path.join(results, "calibration.json"))
    if isinstance(cal, dict) and "final" in cal:
        final = cal["final"]
        out["calibration"] = {
            "outcome": cal.get("outcome"), "source": final.get("source"),
            "root_group": (cal.get("start") or {}).get("group"),
            "x1": final.get("x1"), "x2": final.get("x2"),
            "standard_errors": final.get("standard_errors"), "verified": final.get("verified"),
            "rounds": len(cal.get("rounds", []))}
        out["verification"] = [{k: v.get(k) for k in ("container", "error", "error_uncertainty",
                                                      "z")} for v in final.get("verification", [])]
    loop = _load(os.path.join(results, "loop", "summary.json"))
    if isinstance(loop, dict):
        out["loop"] = {"outcome": loop.get("outcome"), "chosen": loop.get("chosen"),
                       "verdict": loop.get("verdict")}
    report = os.path.join(results, "report", "index.html")
    if os.path.isfile(report):
        out["report"] = report
    return out


def chain_roots(results):
    """The manifests that pin the hash chain (docs/workflow.md, "The hash chain"): those of the
    artefacts below results that no other artefact there records as an input (the report, the
    loop's summary, the engine's snapshots.xdmf of each run, ...), as {path relative to results:
    SHA-256 of the manifest's bytes}. Each records the manifests of its inputs, and they of
    theirs, so these digests pin every manifest the roots were made from. Input paths are
    relative to the current directory, where the workflow runs. An unreadable manifest is left
    out (``repose audit`` names it)."""
    made, read = {}, set()
    for top, dirs, names in os.walk(results):
        dirs[:] = sorted(d for d in dirs if d not in NOT_ARTEFACTS)
        for n in sorted(names):
            if not n.endswith(MANIFEST_SUFFIX):
                continue
            m = _load(os.path.join(top, n))
            if not isinstance(m, dict) or "unreadable" in m:
                continue
            made[os.path.realpath(os.path.join(top, n[:-len(MANIFEST_SUFFIX)]))] = \
                os.path.join(top, n)
            for i in m.get("inputs") or []:
                if isinstance(i, dict) and isinstance(i.get("path"), str):
                    read.add(os.path.realpath(i["path"]))
    return {os.path.relpath(p, results): sha256_file(p)
            for a, p in sorted(made.items()) if a not in read}


def take_snapshot(results, eid):
    """Copy the small artefacts to experiments/<eid>/ (written under a temporary name, then
    renamed); returns (its path, {relative path: sha256})."""
    dest = os.path.join(results, SNAPSHOT_DIR, eid)
    if os.path.exists(dest):
        raise RegistryError(f"{dest}: a snapshot of experiment {eid} exists already")
    files = set()
    for pattern in SNAPSHOT_GLOBS:
        for p in glob.glob(os.path.join(results, pattern), recursive=True):
            if os.path.isfile(p) and not os.path.basename(p).startswith("."):
                files.add(os.path.relpath(p, results))
    tmp = os.path.join(results, SNAPSHOT_DIR, f".{eid}.tmp{os.getpid()}")
    hashes = {}
    try:
        for rel in sorted(files):
            os.makedirs(os.path.dirname(os.path.join(tmp, rel)), exist_ok=True)
            shutil.copy2(os.path.join(results, rel), os.path.join(tmp, rel))
            hashes[rel] = sha256_file(os.path.join(tmp, rel))
        os.makedirs(tmp, exist_ok=True)
        os.rename(tmp, dest)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return dest, hashes


def on_end(results, eid, status, start=None, end=None, snapshot=True, message=None):
    """Record the end of experiment eid: status 'success' or 'error', the simulations, the
    outcomes, and (on success) the snapshot. Returns the experiment as ``get`` does."""
    end = end or utc_now()
    path = db_path(results)
    con = connect(path, write=True)
    try:
        row = con.execute("SELECT start_utc FROM experiments WHERE id = ?", (eid,)).fetchone()
        if row is None:
            raise RegistryError(f"{path}: no experiment {eid} to finish")
        start = start or parse_time(row[0])
        made, reused = simulations(results, start, end)
        cpus = [c for _, c in made.values() if c is not None]
        outcomes = read_outcomes(results)
        roots = chain_roots(results)
        snap, hashes = (None, {})
        if snapshot and status == "success":
            snap, hashes = take_snapshot(results, eid)
        rows = [("UPDATE experiments SET status = ?, end_utc = ?, simulations_made = ?, "
                 "simulations_reused = ?, engine_cpu_time_s = ?, outcomes = ?, report = ?, "
                 "snapshot = ?, message = ? WHERE id = ?",
                 (status, iso(end), len(made), len(reused), round(sum(cpus), 3) if cpus else
                  (0.0 if not made else None), canonical_json(outcomes), outcomes.get("report"),
                  snap, message, eid))]
        rows += [("INSERT INTO runs VALUES (?, ?, ?, ?)", (eid, r, e, c))
                 for r, (e, c) in made.items()]
        rows += [("INSERT INTO snapshot_files VALUES (?, ?, ?)", (eid, p, h))
                 for p, h in hashes.items()]
        rows += [("INSERT INTO chain_roots VALUES (?, ?, ?)", (eid, p, h))
                 for p, h in roots.items()]
        try:
            _write(con, path, rows)
        except RegistryError:
            if snap:
                shutil.rmtree(snap, ignore_errors=True)
            raise
        return get(con, path, eid)
    finally:
        con.close()


# ---------------------------------------------------------------------------------------------
# Reading


def _experiment(con, row):
    cols = [d[0] for d in con.execute("SELECT * FROM experiments LIMIT 0").description]
    e = dict(zip(cols, row))
    for k in ("command", "config", "engine", "outcomes"):
        e[k] = json.loads(e[k]) if e.get(k) else None
    e["inputs"] = dict(con.execute("SELECT path, sha256 FROM inputs WHERE experiment = ? "
                                   "ORDER BY path", (e["id"],)).fetchall())
    e["runs"] = [{"run": r, "end_utc": t, "cpu_time_s": c} for r, t, c in con.execute(
        "SELECT run, end_utc, cpu_time_s FROM runs WHERE experiment = ? ORDER BY run",
        (e["id"],))]
    e["snapshot_files"] = dict(con.execute("SELECT path, sha256 FROM snapshot_files WHERE "
                                           "experiment = ? ORDER BY path", (e["id"],)).fetchall())
    has_chain = con.execute("SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = "
                            "'chain_roots'").fetchone()
    e["chain_roots"] = dict(con.execute(
        "SELECT path, manifest_sha256 FROM chain_roots WHERE experiment = ? ORDER BY path",
        (e["id"],)).fetchall()) if has_chain else {}
    return e


def all_experiments(con, path):
    try:
        return [_experiment(con, r) for r in con.execute(
            "SELECT * FROM experiments ORDER BY start_utc, id").fetchall()]
    except (sqlite3.DatabaseError, ValueError) as e:
        raise RegistryError(f"{path}: damaged experiment registry ({e})") from None


def get(con, path, eid):
    """The experiment eid (or the one whose id starts with eid)."""
    exps = all_experiments(con, path)
    hits = [e for e in exps if e["id"] == eid] or [e for e in exps if e["id"].startswith(eid)]
    if len(hits) != 1:
        why = "no experiment" if not hits else f"{len(hits)} experiments start with"
        raise RegistryError(f"{path}: {why} '{eid}' (known: "
                            f"{', '.join(e['id'] for e in exps) or 'none'})")
    return hits[0]


def fmt_num(x, digits=4):
    if x is None:
        return "-"
    if isinstance(x, float):
        return f"{x:.{digits}g}"
    return str(x)


def outcome_values(outcomes):
    """Every outcome as name -> (value, standard uncertainty or None), for the diff."""
    o = outcomes or {}
    out = {}
    for c, f in sorted((o.get("fits") or {}).items()):
        se = f.get("standard_errors") or []
        for i, b in enumerate(f.get("coefficients") or []):
            out[f"fit.{c}.b{i}"] = (b, se[i] if i < len(se) else None)
        for k in ("r_squared", "adjusted_r_squared"):
            if f.get(k) is not None:
                out[f"fit.{c}.{k}"] = (f[k], None)
    roots = o.get("roots") or []
    out["roots.count"] = (len(roots), None) if "roots" in o else (None, None)
    for r in roots:
        se = r.get("standard_errors") or [None, None]
        out[f"root{r['group']}.mu_s"] = (r.get("x1"), se[0])
        out[f"root{r['group']}.mu_r"] = (r.get("x2"), se[1])
    cal = o.get("calibration")
    if cal:
        se = cal.get("standard_errors") or [None, None]
        out["calibration.mu_s"] = (cal.get("x1"), se[0])
        out["calibration.mu_r"] = (cal.get("x2"), se[1])
        out["calibration.outcome"] = (cal.get("outcome"), None)
        out["calibration.root_group"] = (cal.get("root_group"), None)
    for v in o.get("verification") or []:
        out[f"verification.{v['container']}.error"] = (v.get("error"), v.get("error_uncertainty"))
    if o.get("loop"):
        out["loop.outcome"] = (o["loop"].get("outcome"), None)
        out["loop.chosen"] = (o["loop"].get("chosen"), None)
    out["report"] = (o.get("report"), None)
    return out


def compare_value(a, b):
    """(difference text, whether it exceeds the combined uncertainty: 'yes'/'no'/'n/a'/'')."""
    (va, ua), (vb, ub) = a, b
    num = (int, float)
    if isinstance(va, num) and isinstance(vb, num) and not isinstance(va, bool) \
            and not isinstance(vb, bool):
        d = vb - va
        if ua is None or ub is None or not all(map(math.isfinite, (ua, ub))):
            return fmt_num(d), "n/a"
        combined = math.hypot(ua, ub)
        return fmt_num(d), ("yes" if abs(d) > combined else "no") + f" (u {fmt_num(combined)})"
    return ("same" if va == vb else "changed"), ""


def changes(prev, cur, short=False):
    """What differs from prev to cur: config keys, inputs (by file name if short), engine,
    checkout; a list of texts."""
    if prev is None:
        return ["first experiment"]
    out = []
    ca, cb = flatten(prev["config"] or {}), flatten(cur["config"] or {})
    for k in sorted(set(ca) | set(cb)):
        if ca.get(k) != cb.get(k):
            out.append(f"{k} {json.dumps(ca.get(k))}->{json.dumps(cb.get(k))}")
    ia, ib = prev["inputs"], cur["inputs"]
    for p in sorted(set(ia) | set(ib)):
        if ia.get(p) != ib.get(p):
            out.append(f"input {os.path.basename(p) if short else p}")
    if (prev["engine"] or {}).get("sha256") != (cur["engine"] or {}).get("sha256"):
        out.append("engine")
    if (prev["git_commit"], prev["git_dirty"]) != (cur["git_commit"], cur["git_dirty"]):
        out.append("checkout")
    return out


def chosen_text(o):
    cal = (o or {}).get("calibration")
    if not cal or cal.get("x1") is None:
        return "-"
    return f"({cal['x1']:.4f}, {cal['x2']:.4f})"


def verification_text(o):
    vs = (o or {}).get("verification") or []
    return " ".join(f"{v['container']} {fmt_num(v.get('error'), 3)}"
                    f"±{fmt_num(v.get('error_uncertainty'), 2)}" for v in vs) or "-"


def loop_text(o):
    loop = (o or {}).get("loop")
    return (loop.get("outcome") or "-") if loop else "-"


def list_lines(exps):
    lines = []
    prev = None
    for e in exps:
        ch = changes(prev, e, short=True)
        changed = "; ".join(ch) if ch else "nothing"
        if len(changed) > 80:
            changed = changed[:77] + "..."
        o = e["outcomes"]
        lines.append(" | ".join([e["id"], e["start_utc"][:19].replace("T", " "),
                                 e["variety"] or "-", e["status"], changed, chosen_text(o),
                                 verification_text(o), loop_text(o), e["snapshot"] or "-"]))
        prev = e
    return lines


def show_lines(e):
    made = e["simulations_made"]
    out = [f"experiment  {e['id']}", f"variety     {e['variety']}  (results {e['results']})",
           f"status      {e['status']}" + (f": {e['message']}" if e.get("message") else ""),
           f"start       {e['start_utc']}", f"end         {e['end_utc'] or '-'}",
           f"host        {e['host']}", f"command     {shlex.join(e['command'] or [])}",
           f"git         {e['git_commit'] or 'not a git checkout'}"
           + ({1: " (tracked files changed)", 0: " (clean)"}.get(e["git_dirty"], "")),
           f"config      sha256 {e['config_sha256']}", f"data        sha256 {e['data_sha256']}"]
    eng = e["engine"] or {}
    out.append("engine      " + " ".join(f"{k}={v}" for k, v in sorted(eng.items())))
    out.append(f"simulations made {fmt_num(made)}, reused {fmt_num(e['simulations_reused'])}, "
               f"engine CPU time {fmt_num(e['engine_cpu_time_s'])} s")
    for r in e["runs"]:
        out.append(f"  made {r['run']}  end {r['end_utc']}  cpu {fmt_num(r['cpu_time_s'])} s")
    out.append("config:")
    out += [f"  {k} = {json.dumps(v)}" for k, v in sorted(flatten(e["config"] or {}).items())]
    out.append("inputs:")
    out += [f"  {h or 'absent':64}  {p}" for p, h in e["inputs"].items()]
    out.append("outcomes:")
    for name, (v, u) in outcome_values(e["outcomes"]).items():
        out.append(f"  {name} = {fmt_num(v, 6)}" + (f" ± {fmt_num(u, 3)}" if u is not None else ""))
    for r in (e["outcomes"] or {}).get("roots") or []:
        out.append(f"  root group {r['group']}: ({fmt_num(r.get('x1'), 6)}, "
                   f"{fmt_num(r.get('x2'), 6)}) {r.get('kind')}, admissible "
                   f"{r.get('admissible')}, inside the design box {r.get('inside_design_box')}")
    cal = (e["outcomes"] or {}).get("calibration")
    if cal:
        out.append(f"  chosen: root group {cal.get('root_group')}, {cal.get('source')}, "
                   f"{cal.get('rounds')} refinement rounds, outcome {cal.get('outcome')}")
    if ((e["outcomes"] or {}).get("loop") or {}).get("verdict"):
        out.append(f"  loop verdict: {e['outcomes']['loop']['verdict']}")
    if e["snapshot"]:
        bad = [p for p, h in e["snapshot_files"].items()
               if not os.path.isfile(os.path.join(e["snapshot"], p))
               or sha256_file(os.path.join(e["snapshot"], p)) != h]
        out.append(f"snapshot    {e['snapshot']}: {len(e['snapshot_files'])} files, "
                   + (f"{len(bad)} changed or absent: {', '.join(bad[:5])}" if bad
                      else "all as recorded"))
    else:
        out.append("snapshot    none")
    roots = e.get("chain_roots") or {}
    if roots:
        # Against the live tree, where a later experiment may have remade them.
        now = {p: (sha256_file(os.path.join(e["results"], p))
                   if os.path.isfile(os.path.join(e["results"], p)) else None) for p in roots}
        bad = [p for p, h in roots.items() if now[p] != h]
        report = next((p for p in roots if p.startswith("report" + os.sep)), None)
        out.append(f"chain       {len(roots)} root manifests"
                   + (f" ({report} {roots[report][:12]})" if report else "") + ": "
                   + (f"{len(bad)} differ now or are absent in {e['results']}: "
                      f"{', '.join(bad[:5])}" if bad else f"all as recorded in {e['results']}"))
    else:
        out.append("chain       no roots recorded (an experiment before the hash chain)")
    return out


def diff_lines(a, b):
    out = [f"diff {a['id']} -> {b['id']}"]
    ca, cb = flatten(a["config"] or {}), flatten(b["config"] or {})
    keys = [k for k in sorted(set(ca) | set(cb)) if ca.get(k) != cb.get(k)]
    out.append("config keys that differ:" + ("" if keys else " none"))
    out += [f"  {k}: {json.dumps(ca.get(k))} -> {json.dumps(cb.get(k))}" for k in keys]
    ia, ib = a["inputs"], b["inputs"]
    ins = [p for p in sorted(set(ia) | set(ib)) if ia.get(p) != ib.get(p)]
    out.append("inputs whose hash differs:" + ("" if ins else " none"))
    out += [f"  {p}: {(ia.get(p) or 'absent')[:12]} -> {(ib.get(p) or 'absent')[:12]}"
            for p in ins]
    ea, eb = a["engine"] or {}, b["engine"] or {}
    ek = [k for k in sorted(set(ea) | set(eb)) if ea.get(k) != eb.get(k)]
    out.append("engine:" + (" same" if not ek else ""))
    out += [f"  {k}: {ea.get(k)} -> {eb.get(k)}" for k in ek]
    if (a["git_commit"], a["git_dirty"]) != (b["git_commit"], b["git_dirty"]):
        out.append(f"checkout: {a['git_commit']} dirty={a['git_dirty']} -> "
                   f"{b['git_commit']} dirty={b['git_dirty']}")
    va, vb = outcome_values(a["outcomes"]), outcome_values(b["outcomes"])
    names = list(dict.fromkeys([*va, *vb]))
    out.append("outcomes (A | B | B - A | exceeds combined u):")
    w = max([len(n) for n in names] + [4])
    for n in names:
        x, y = va.get(n, (None, None)), vb.get(n, (None, None))
        d, exceeds = compare_value(x, y)
        show = [fmt_num(x[0], 6) + (f"±{fmt_num(x[1], 2)}" if x[1] is not None else ""),
                fmt_num(y[0], 6) + (f"±{fmt_num(y[1], 2)}" if y[1] is not None else "")]
        out.append(f"  {n:{w}}  {show[0]} | {show[1]} | {d} | {exceeds}".rstrip(" |"))
    return out


def summary_lines(e):
    """The block printed at the end of a successful invocation."""
    o = e["outcomes"] or {}
    out = [f"repose experiment {e['id']} ({e['variety']}): {e['status']}; simulations made "
           f"{e['simulations_made']}, reused {e['simulations_reused']}"]
    cal = o.get("calibration")
    if cal and cal.get("x1") is not None:
        se = cal.get("standard_errors") or [None, None]

        def pm(x, s):
            return f"{x:.4f} ± {s:.4f}" if s is not None else f"{x:.4f} (no standard error: at a bound)"

        out.append(f"  calibrated mu_s = {pm(cal['x1'], se[0])}, mu_r = {pm(cal['x2'], se[1])}"
                   f"  [{cal.get('source')}; {cal.get('outcome')}]")
    else:
        out.append("  calibration: not made in this invocation (no calibration.json)")
    for v in o.get("verification") or []:
        out.append(f"  verification {v['container']}: error {fmt_num(v.get('error'), 3)}, "
                   f"u {fmt_num(v.get('error_uncertainty'), 3)}"
                   + (f" (z {v['z']:.2f})" if isinstance(v.get("z"), (int, float)) else ""))
    loop = o.get("loop")
    out.append(f"  loop verdict: {loop.get('outcome')}: {loop.get('verdict')}" if loop
               else "  loop verdict: - (no loop/summary.json)")
    out.append(f"  report: {o.get('report') or '- (not made)'}")
    if e.get("snapshot"):
        out.append(f"  snapshot: {e['snapshot']}")
    out.append(f"  list: /usr/bin/python3 scripts/experiments.py list --results {e['results']}")
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(prog="experiments.py",
                                 description="The experiment registry of a variety's results "
                                 "folder (docs/workflow.md, \"Experiments\").")
    sub = ap.add_subparsers(dest="command", required=True)
    for name, nargs in (("list", 0), ("show", 1), ("diff", 2)):
        p = sub.add_parser(name)
        if nargs:
            p.add_argument("ids", nargs=nargs, metavar="ID")
        p.add_argument("--results", required=True, help="results/<variety>")
    a = ap.parse_args(argv)
    path = db_path(a.results)
    try:
        con = connect(path)
        try:
            if a.command == "list":
                lines = list_lines(all_experiments(con, path))
            elif a.command == "show":
                lines = show_lines(get(con, path, a.ids[0]))
            else:
                lines = diff_lines(get(con, path, a.ids[0]), get(con, path, a.ids[1]))
        finally:
            con.close()
    except RegistryError as e:
        print(f"experiments: {e}", file=sys.stderr)
        return 2
    print("\n".join(lines))
    return 0
