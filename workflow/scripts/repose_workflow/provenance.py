"""Manifests and atomic writes shared by every workflow script.

Every artefact ``X`` a rule writes gets ``X.manifest.json`` beside it: the artefact's SHA-256,
the rule, wildcards, parameters, every input with its SHA-256, the engine's identity, the seed,
start, end and wall time. ``repose audit`` re-hashes the tree against these (docs/workflow.md).
Paths are recorded as Snakemake sees them: relative to the working directory (the repository
root) unless absolute.

The manifests form a hash chain (docs/workflow.md, "The hash chain"): each records its own
``digest`` (``manifest_digest``) and, for each input that has a manifest, that manifest's
SHA-256 (``manifest_sha256``) beside the input's; an HDF5 artefact's manifest adds
``data_sha256`` (``h5_data_sha256``), a digest of its numbers without the run's clock.
"""
import contextlib
import datetime
import hashlib
import json
import os
import re
import subprocess
import sys
import tempfile
import time

MANIFEST_SUFFIX = ".manifest.json"
# /2: the hash chain (``digest``, inputs' ``manifest_sha256``, ``data_sha256``). /1 manifests,
# without them, are still read by the audit, which says that they predate the chain.
SCHEMA = "repose.manifest/2"
# /meta attributes that are the run's clock, not its numbers: left out of ``data_sha256``.
H5_CLOCK = {("/meta", "start_utc"), ("/meta", "end_utc"), ("/meta", "wall_time_s")}


def sha256_file(path, _cache={}):
    st = os.stat(path)
    key = (os.path.abspath(path), st.st_mtime_ns, st.st_size)
    if key not in _cache:
        h = hashlib.sha256()
        with open(path, "rb") as f:
            for block in iter(lambda: f.read(1 << 20), b""):
                h.update(block)
        _cache[key] = h.hexdigest()
    return _cache[key]


@contextlib.contextmanager
def atomic_output(path, mode="w"):
    """Open a temporary file next to ``path``; rename it onto ``path`` only if the block succeeds,
    so a failed or killed job never leaves a half-written artefact."""
    d = os.path.dirname(path) or "."
    os.makedirs(d, exist_ok=True)
    # ".NAME.PID.XXXXXXXX.tmp": the PID tells a killed job's temporary from a live one
    # (remove_stale_temporaries).
    fd, tmp = tempfile.mkstemp(prefix=f".{os.path.basename(path)}.{os.getpid()}.", suffix=".tmp",
                               dir=d)
    umask = os.umask(0)
    os.umask(umask)
    os.fchmod(fd, 0o666 & ~umask)  # mkstemp's 0600 would make artefacts private
    try:
        with os.fdopen(fd, mode) as f:
            yield f
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)
        raise


def atomic_tmp_path(path):
    """A temporary name next to ``path`` for writers that take a file name (matplotlib)."""
    d = os.path.dirname(path) or "."
    os.makedirs(d, exist_ok=True)
    base, ext = os.path.splitext(os.path.basename(path))
    return os.path.join(d, f".{base}.{os.getpid()}.tmp{ext}")


def pid_alive(pid):
    """Whether process ``pid`` runs on this machine (a process of another user counts)."""
    if pid <= 0:
        return False
    if pid == os.getpid():
        return True
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def temporaries_of(path):
    """The temporary files beside ``path`` that a writer of ``path`` leaves if it is killed, as
    (file name, PID or None): atomic_output's ``.NAME.PID.XXXXXXXX.tmp`` (``.NAME.XXXXXXXX.tmp``
    before the PID was in the name), atomic_tmp_path's ``.STEM.PID.tmp.EXT`` and the engine's
    ``.NAME.tmp.PID`` (engine/common/src/io/atomic_file.cpp)."""
    d = os.path.dirname(path) or "."
    base = os.path.basename(path)
    stem, ext = os.path.splitext(base)
    patterns = [re.compile(rf"\.{re.escape(base)}\.(\d+)\.[A-Za-z0-9_]+\.tmp"),
                re.compile(rf"\.{re.escape(base)}\.[a-z0-9_]{{8}}\.tmp()"),
                re.compile(rf"\.{re.escape(stem)}\.(\d+)\.tmp{re.escape(ext)}"),
                re.compile(rf"\.{re.escape(base)}\.tmp\.(\d+)")]
    try:
        names = os.listdir(d)
    except FileNotFoundError:
        return []
    found = []
    for name in sorted(names):
        for pat in patterns:
            match = pat.fullmatch(name)
            if match:
                found.append((name, int(match.group(1)) if match.group(1) else None))
                break
    return found


def remove_stale_temporaries(paths, log=None):
    """Remove the temporaries of ``paths`` whose writer is no longer running: a job killed while
    it wrote (kill -9, a node lost) leaves them, and nothing else would ever remove them
    (``repose audit`` reports them as TEMPORARY). Called by the job that remakes ``paths``, which Snakemake gives it alone; a
    temporary without a PID (the old name) is stale for the same reason. Returns the removed
    paths."""
    removed = []
    for path in paths:
        d = os.path.dirname(path) or "."
        for name, pid in temporaries_of(path):
            if pid is not None and pid_alive(pid):
                continue
            with contextlib.suppress(FileNotFoundError):
                os.unlink(os.path.join(d, name))
                removed.append(os.path.join(d, name))
                if log:
                    log(f"removed {name}, left by " +
                        (f"process {pid}, which is no longer running" if pid is not None
                         else "an earlier job that did not finish"))
    return removed


def canonical_json(obj):
    """The canonical serialisation the chain's digests are taken over: keys sorted by code
    point, no whitespace, UTF-8 without escaping non-ASCII, floats as Python's repr (shortest
    round trip; exponent form below 1e-4 and from 1e16). engine/audit/src/audit/canonical.cpp writes
    the same bytes for the parsed JSON."""
    return json.dumps(obj, sort_keys=True, separators=(",", ":"), ensure_ascii=False).encode()


def manifest_digest(m):
    """A manifest's ``digest``: ``sha256`` over ``canonical_json`` of every key but ``digest``,
    and ``fields``, the first 16 hex digits of the SHA-256 of each key's value, by which the
    audit names the field that was edited."""
    body = {k: v for k, v in m.items() if k != "digest"}
    return {"sha256": hashlib.sha256(canonical_json(body)).hexdigest(),
            "fields": {k: hashlib.sha256(canonical_json(v)).hexdigest()[:16] for k, v in body.items()}}


def _h5_type(dtype):
    """A value's type as the data digest names it: ``str`` for text, else numpy's little-endian
    type string (the field list for a compound)."""
    if dtype.kind in "OSU":
        return "str"
    le = dtype.newbyteorder("<") if dtype.names is None else dtype
    return str(le.descr) if dtype.names else le.str


def _h5_value_bytes(value):
    """A dataset slab's or an attribute's values as bytes in C order: numbers little-endian,
    text as each element's UTF-8 length (8 bytes, little-endian) and bytes, so that slabs
    concatenate to the whole."""
    import numpy as np
    a = np.asarray(value)
    if a.dtype.kind in "OSU":
        out = bytearray()
        for x in a.ravel():
            u = (x if isinstance(x, bytes) else str(x).encode("utf-8", "surrogateescape"))
            out += len(u).to_bytes(8, "little") + u
        return bytes(out)
    if a.dtype.names is None and a.dtype.byteorder == ">":
        a = a.astype(a.dtype.newbyteorder("<"))
    return np.ascontiguousarray(a).tobytes()


def h5_data_sha256(path, slab_bytes=1 << 26):
    """SHA-256 over an HDF5 file's numbers (``data_sha256``; docs/workflow.md, "The hash chain"): the
    root and every group and dataset in name order; each dataset's type, shape and values; each
    object's attributes in name order, with their type, shape and values, but the run's clock
    (``H5_CLOCK``). Each record is a line ``D|G|A NAME TYPE SHAPE`` then the values, which
    type and shape delimit. Not HDF5's own bytes: object times, free space and layout differ
    between two runs that made the same numbers, and so do the clock attributes. A dataset is
    read in slabs along its first axis (at most ``slab_bytes`` each), hashed as one stream."""
    import h5py
    import numpy as np
    h = hashlib.sha256()
    with h5py.File(path, "r") as f:
        names = []
        f.visit(names.append)
        for name in [""] + sorted(names):
            obj = f[name] if name else f
            oname = "/" + name
            if isinstance(obj, h5py.Dataset):
                shape = obj.shape
                h.update(f"D {oname} {_h5_type(obj.dtype)} "
                         f"{'null' if shape is None else list(shape)}\n".encode())
                if shape == ():
                    h.update(_h5_value_bytes(obj[()]))
                elif shape:
                    row = obj.dtype.itemsize
                    for n in shape[1:]:
                        row *= n
                    step = max(1, slab_bytes // max(1, row))
                    for i in range(0, shape[0], step):
                        h.update(_h5_value_bytes(obj[i:i + step]))
            else:
                h.update(f"G {oname}\n".encode())
            for key in sorted(obj.attrs):
                if (oname, key) in H5_CLOCK:
                    continue
                a = np.asarray(obj.attrs[key])
                h.update(f"A {oname}@{key} {_h5_type(a.dtype)} {list(a.shape)}\n".encode())
                h.update(_h5_value_bytes(a))
    return h.hexdigest()


def write_json(path, obj):
    with atomic_output(path) as f:
        json.dump(obj, f, indent=1, sort_keys=True)
        f.write("\n")


def utc_now():
    return datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="milliseconds")


def engine_version_fields(engine):
    """`repose version`'s fields: version, git commit, source, measurement and simulation
    hashes."""
    out = subprocess.run([engine, "version"], check=True, capture_output=True, text=True).stdout
    # "repose 0.1.0 (git <commit>) (source <sha256>) (measurement <sha256>) (simulation <sha256>)"
    words = out.replace("(", " ").replace(")", " ").split()

    def after(key):
        return words[words.index(key) + 1] if key in words[:-1] else "unknown"

    return {"version": words[1] if len(words) > 1 else out.strip(), "git_commit": after("git"),
            "source_sha256": after("source"), "measurement_sha256": after("measurement"),
            "simulation_sha256": after("simulation")}


def engine_identity(engine):
    """Path, content hash, version, commit and embedded source hashes of the engine binary."""
    return {"path": engine, "sha256": sha256_file(engine), **engine_version_fields(engine)}


class Log:
    """The rule's log file: every script writes what it does there, the engine's stderr too."""

    def __init__(self, path):
        self.path = path
        os.makedirs(os.path.dirname(path) or ".", exist_ok=True)
        self.f = open(path, "w", buffering=1)

    def __call__(self, msg):
        self.f.write(f"[{datetime.datetime.now().strftime('%H:%M:%S')}] {msg}\n")

    def run(self, cmd):
        """Run a command with stdout and stderr appended to the log; raise with the log's tail."""
        self(" ".join(cmd))
        self.f.flush()
        rc = subprocess.run(cmd, stdout=self.f, stderr=subprocess.STDOUT).returncode
        if rc != 0:
            self.f.flush()
            with open(self.path) as f:
                tail = "".join(f.readlines()[-15:])
            sys.stderr.write(tail)
            raise SystemExit(f"{cmd[0]} {cmd[1]} exited {rc}; log: {self.path}")


def _plain(obj):
    """Snakemake's Namedlist and friends as plain JSON values."""
    if isinstance(obj, dict):
        return {str(k): _plain(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_plain(v) for v in obj]
    if isinstance(obj, (str, int, float, bool)) or obj is None:
        return obj
    return str(obj)


# Inputs of these names only order a job after another and are not read (prepare's checkpoint,
# rules/common.smk): they are not recorded as inputs, so remaking them, which re-runs nothing,
# does not make the audit call the job's artefacts stale either. A convention rather than an
# argument: a rule's script is a rerun trigger by its mtime, and prepare_run.py edited would
# re-run every simulation.
ORDER_ONLY_INPUTS = ("checkpoint",)


class Job:
    """One rule's run: call ``finish()`` after every artefact is written to write their manifests.

    ``smk`` is the ``snakemake`` object of a ``script:`` rule. Every output ``X`` whose
    ``X.manifest.json`` is also an output is an artefact; an artefact output without a declared
    manifest is a workflow bug and stops the job.
    """

    def __init__(self, smk):
        self.smk = smk
        self.order_only = set()
        for name in ORDER_ONLY_INPUTS:
            files = getattr(smk.input, name, [])
            self.order_only.update([files] if isinstance(files, str) else [str(f) for f in files])
        self.start = utc_now()
        self.t0 = time.monotonic()
        self.log = Log(smk.log[0])
        self.extra_inputs = []
        self.log(f"rule {smk.rule} {dict(smk.wildcards.items())}")
        # What a killed earlier run of this job left half-written beside its outputs.
        remove_stale_temporaries([str(p) for p in smk.output], self.log)

    def add_input(self, path):
        """An input known only at run time (e.g. benchmark files read by the report)."""
        self.extra_inputs.append(path)

    def finish(self, seed=None, extra=None, side_files=()):
        """``side_files``: files a tool writes beside its declared output (the engine's
        snapshots.xdmf); they get manifests too, so the audit knows them."""
        smk = self.smk
        end = utc_now()
        wall = time.monotonic() - self.t0
        outputs = [str(p) for p in smk.output]
        manifests = {p for p in outputs if p.endswith(MANIFEST_SUFFIX)}
        artefacts = [p for p in outputs if not p.endswith(MANIFEST_SUFFIX)]
        for a in artefacts:
            if a + MANIFEST_SUFFIX not in manifests:
                raise SystemExit(f"workflow bug: rule {smk.rule} output {a} has no declared manifest")
        artefacts += [p for p in side_files if os.path.exists(p)]
        params = _plain(dict(smk.params.items()))
        engine = smk.input.get("engine") if hasattr(smk.input, "get") else None
        ident = engine_identity(engine) if engine else None
        # A job that tracks the engine's simulation or measurement hash is kept across rebuilds
        # that change only other code: its binary is recorded under "engine" (sha256 and the
        # hashes), not as an input the audit would then call stale.
        tracks_hash = "engine_simulation_sha256" in params or "engine_measurement_sha256" in params
        seen = ({engine} if engine and tracks_hash else set()) | self.order_only
        inputs = []
        for p in [str(p) for p in smk.input] + self.extra_inputs:
            if p in seen or p.endswith(MANIFEST_SUFFIX):
                continue
            seen.add(p)
            entry = {"path": p, "sha256": sha256_file(p)}
            # The input's manifest pins what made it: a leaf rewritten together with its
            # manifest still differs from what its consumers recorded.
            if os.path.isfile(p + MANIFEST_SUFFIX):
                entry["manifest_sha256"] = sha256_file(p + MANIFEST_SUFFIX)
            inputs.append(entry)
        for a in artefacts:
            m = {
                "schema": SCHEMA,
                "artefact": os.path.basename(a),
                "path": a,
                "sha256": sha256_file(a),
                "bytes": os.path.getsize(a),
                "rule": smk.rule,
                "wildcards": _plain(dict(smk.wildcards.items())),
                "params": params,
                "inputs": inputs,
                "engine": ident,
                "seed": seed,
                "log": str(smk.log[0]),
                "start_utc": self.start,
                "end_utc": end,
                "wall_time_s": round(wall, 3),
            }
            if a.endswith(".h5"):
                m["data_sha256"] = h5_data_sha256(a)
            if extra:
                m.update(extra)
            m["digest"] = manifest_digest(m)
            write_json(a + MANIFEST_SUFFIX, m)
        self.log(f"done in {wall:.1f} s: {', '.join(artefacts)}")
