# Shared by every rules file: the validated config, the engine's identity, the design, paths.
import csv
import json
import math
import os
import sys
import types

import yaml
from jsonschema import Draft7Validator, validators
from jsonschema.exceptions import best_match
from snakemake.exceptions import WorkflowError
from snakemake.utils import validate

sys.path.insert(0, os.path.join(workflow.basedir, "scripts"))
from repose_workflow.design_points import design_points, verify_points  # noqa: E402
from repose_workflow.loop_points import after_run_ids, after_runs, read_points  # noqa: E402
from repose_workflow import refine_points  # noqa: E402
from repose_workflow import provenance  # noqa: E402
from repose_workflow.effect_strengths import engine_effects  # noqa: E402

SCHEMA = os.path.join(workflow.basedir, "schemas", "config.schema.yaml")
MANIFEST = ".manifest.json"


def config_files():
    """The files the config came from, lowest precedence first (for error messages)."""
    files = [os.path.join(workflow.basedir, "..", "config", "paper.yaml")]
    files += [str(f) for f in getattr(workflow, "overwrite_configfiles", None) or []]
    short = [os.path.relpath(f) for f in files]
    return [s if not s.startswith("..") else os.path.abspath(f) for s, f in zip(short, files)]


def _same_value(a, b):
    """Equality in which NaN equals NaN, so that a file holding .nan is named as its source."""
    if isinstance(a, float) and isinstance(b, float) and math.isnan(a) and math.isnan(b):
        return True
    if isinstance(a, list) and isinstance(b, list):
        return len(a) == len(b) and all(_same_value(x, y) for x, y in zip(a, b))
    return a == b


def config_error(field, message):
    """Stop at parse time, before any job, naming the file that set the field: the last one that
    has it, unless it holds another value there (then --config overrode it)."""
    source = "the command line (--config)"
    value = config
    try:
        for key in field:
            value = value[key]
    except (KeyError, IndexError, TypeError):
        value = None
    for f in reversed(config_files()):
        try:
            node = yaml.safe_load(open(f)) or {}
            for key in field:
                node = node[key]
        except (KeyError, IndexError, TypeError, OSError):
            continue
        # Mappings merge over the files, so a file's part of one counts; so does the top level.
        if _same_value(node, value) or isinstance(node, dict) or not field:
            source = f
        break
    path = ".".join(str(k) for k in field) or "<top level>"
    raise WorkflowError(f"config error in {source}: field '{path}': {message}")


def _finite_number(checker, instance):
    return (Draft7Validator.TYPE_CHECKER.is_type(instance, "number")
            and not (isinstance(instance, float) and not math.isfinite(instance)))


# Draft 7 with a "number" that is finite: NaN and inf (YAML .nan, .inf) pass every minimum and
# maximum of plain JSON Schema (comparisons with NaN are false) and would reach the engine.
FiniteValidator = validators.extend(
    Draft7Validator,
    type_checker=Draft7Validator.TYPE_CHECKER.redefine("number", _finite_number))


def _schema_message(err):
    if isinstance(err.instance, float) and not math.isfinite(err.instance):
        return f"{err.instance} is not a finite number"
    return err.message


def validate_config():
    try:
        validate(config, SCHEMA)
    except WorkflowError:
        schema = yaml.safe_load(open(SCHEMA))
        err = best_match(Draft7Validator(schema).iter_errors(config))
        config_error(list(err.absolute_path), _schema_message(err))
    schema = yaml.safe_load(open(SCHEMA))
    err = best_match(FiniteValidator(schema).iter_errors(config))
    if err is not None:
        config_error(list(err.absolute_path), _schema_message(err))


def load_json(path, what):
    try:
        with open(path) as f:
            return json.load(f)
    except FileNotFoundError:
        raise WorkflowError(f"{what} {path}: file not found")
    except json.JSONDecodeError as e:
        raise WorkflowError(f"{what} {path}: not valid JSON ({e})")


def check_inputs():
    """What can be checked without the engine; `repose variety check` (rule check_variety) does
    the rest before any simulation."""
    vdir = variety_dir()
    if not os.path.isdir(vdir):
        config_error(["variety"], f"no variety folder {vdir}")
    measured = variety_references(vdir)["measured"]
    for c in config["design"]["containers"]:
        cfile = container_file(c)
        if not os.path.exists(cfile):
            config_error(["design", "containers"], f"no container file {cfile}")
        if "measure" not in load_json(cfile, "container"):
            raise WorkflowError(f"container {cfile}: field 'measure': missing (repose measure needs it)")
    have = {(r["container"], r["observable"]) for r in csv.DictReader(open(measured))}
    for c in config["design"]["containers"]:
        if (c, config["analysis"]["response"]) not in have:
            raise WorkflowError(f"measured data {measured}: no rows with container '{c}' and "
                                f"observable '{config['analysis']['response']}'")
    effects = [c["effect"] for c in config["loop"]["candidates"]]
    if len(set(effects)) != len(effects):
        config_error(["loop", "candidates"], f"an effect is listed twice: {effects}")
    loop = config["loop"]
    if loop["base_refit"] == "surfaces" and loop["calibration_sensitivity"] != "surfaces":
        config_error(["loop", "base_refit"], "'surfaces' refits on the surfaces, so it needs "
                     "loop.calibration_sensitivity: surfaces")
    if loop["choice"] == "in_box" and loop["step_box"] != "design":
        config_error(["loop", "choice"], "'in_box' ranks the fits held in the design box, so it "
                     "needs loop.step_box: design")
    if config["loop"]["pairs"] > config["verify"]["replicates"]:
        config_error(["loop", "pairs"], f"{config['loop']['pairs']} pairs need as many verification "
                     f"replicates (verify.replicates is {config['verify']['replicates']}): the "
                     "pairs' base runs are the verification runs")
    for key, level_key in (("fixed_static_friction", "static_friction"),
                           ("fixed_rolling_friction", "rolling_friction")):
        if config["figures"][key] not in config["design"][level_key]:
            config_error(["figures", key], f"must be one of design.{level_key} {config['design'][level_key]}")
    proof = config.get("synthetic_proof") or ""
    if proof and not config.get("synthetic", {}).get("cases"):
        for f in (proof, os.path.join(os.path.dirname(proof), "proof.png")):
            if not os.path.exists(f):
                config_error(["synthetic_proof"], f"no file {f}: rule synthetic_proof makes "
                             "proof.json and proof.png (bash scripts/prove-loop.sh)")
        try:
            schema = load_json(proof, "synthetic proof").get("schema")
        except AttributeError:
            schema = None
        if schema != "repose.synthetic_proof/2":
            config_error(["synthetic_proof"], f"{proof} is not a proof of rule synthetic_proof "
                         f"(schema {schema!r}, expected 'repose.synthetic_proof/2')")


def variety_dir():
    return os.path.join(config["varieties_dir"], config["variety"])


# The fields of variety.json that name a file of the variety folder (engine/setup/src/variety).
VARIETY_FILE_FIELDS = ("shapes", "measured")


def variety_references(vdir):
    """The files variety.json names, by field, as paths: each must be a plain file inside the
    variety folder (no absolute path, no '..', no symbolic link out of it), so that the folder
    alone is the variety and Snakemake tracks exactly the files the engine reads."""
    vfile = os.path.join(vdir, "variety.json")
    v = load_json(vfile, "variety")
    if not isinstance(v, dict):
        raise WorkflowError(f"variety {vfile}: expected a JSON object")
    root = os.path.realpath(vdir)
    refs = {}
    for field in VARIETY_FILE_FIELDS:
        name = v.get(field)
        if not isinstance(name, str) or not name:
            raise WorkflowError(f"variety {vfile}: field '{field}': missing or not a file name")
        path = os.path.join(vdir, name)
        real = os.path.realpath(path)
        if os.path.isabs(name) or os.path.commonpath([root, real]) != root or real == root:
            raise WorkflowError(f"variety {vfile}: field '{field}': '{name}' is not a file inside "
                                f"the variety folder {vdir}")
        if not os.path.isfile(path):
            raise WorkflowError(f"variety {vfile}: field '{field}': no file {path}")
        refs[field] = path
    return refs


def container_file(name):
    return os.path.join(config["containers_dir"], f"{name}.json")


# repose prepare's default: CONTAINERS_DIR/../engine_defaults.json (data/engine_defaults.json)
ENGINE_DEFAULTS = os.path.join(os.path.dirname(os.path.normpath(config["containers_dir"])),
                               "engine_defaults.json")


def m(path):
    """The manifest written beside an artefact (declared as an output so Snakemake removes it
    with the artefact when a job fails)."""
    return path + MANIFEST


def res(rule_name):
    """Resources of a rule (mem_mb, runtime in minutes) for --slurm; 'default' otherwise."""
    r = config["resources"]
    return {**r.get("default", {}), **r.get(rule_name, {})}


validate_config()
check_inputs()

R = os.path.join(config["results"], config["variety"])  # every artefact lives below this
VARIETY_DIR = variety_dir()
VARIETY_REFS = variety_references(VARIETY_DIR)
# Every file of the variety folder a run or an analysis reads: variety.json and the files it names.
VARIETY_FILES = [os.path.join(VARIETY_DIR, "variety.json"), *VARIETY_REFS.values()]
MEASURED = VARIETY_REFS["measured"]
# What a simulation is made from: the variety less its measured data, which only the analysis
# reads, so that a corrected measurement re-runs the solve and not the simulations.
VARIETY_RUN_FILES = [f for f in VARIETY_FILES if f != MEASURED]
CONTAINERS = config["design"]["containers"]
# The engine binary is an ancient() input, tracked by content in params: an identical rebuild
# (newer mtime, same bytes) re-runs nothing; a changed engine re-runs the jobs that call it,
# through Snakemake's params rerun trigger. The analysis jobs track the binary's SHA-256. The jobs
# that make runs (check_variety, prepare, simulate) track the simulation hash the binary carries
# (engine/CMakeLists.txt): the files of the engine's parts that prepare and simulate run, and the
# toolchain; measure tracks the measurement hash (the same for the measurement's part).
# So a change to the fit, the loop's statistics or the slice method re-runs no simulation.
ENGINE = config["engine"]
_ENGINE_IDENTITY = {}
if not os.path.exists(ENGINE):
    # Not an error here: a lint or a look at the plan needs no engine; the jobs that run it
    # stop on it as a missing input.
    print(f"repose: the engine {ENGINE} does not exist: build it first "
          "(cmake -S . -B build && cmake --build build)", file=sys.stderr)


def engine_identity():
    """The engine binary's SHA-256 and `repose version`'s fields, read once, when the first job's
    params are evaluated: nothing runs at parse time, so `snakemake --lint` reads a checkout whose
    engine is not built yet."""
    if not _ENGINE_IDENTITY:
        if not os.path.exists(ENGINE):
            config_error(["engine"], f"{ENGINE} does not exist: build it first "
                                     "(cmake -S . -B build && cmake --build build)")
        ident = provenance.engine_identity(ENGINE)  # path, sha256, `repose version`'s fields
        if "unknown" in (ident["simulation_sha256"], ident["measurement_sha256"]):
            config_error(["engine"], f"{ENGINE}: `repose version` names no simulation or "
                         "measurement hash; rebuild the engine from this checkout")
        check_effect_names(set(engine_effects(ENGINE)))
        _ENGINE_IDENTITY.update(ident)
    return _ENGINE_IDENTITY


def check_effect_names(known):
    """The config's effects must be ones the engine has: which exist follows the engine's
    contact-model registry, so the schema cannot list them. Checked with the engine's identity,
    before any job runs."""
    listed = ", ".join(sorted(known))
    for i, c in enumerate(config["loop"]["candidates"]):
        if c["effect"] not in known:
            config_error(["loop", "candidates", i, "effect"],
                         f"unknown effect '{c['effect']}' (the engine has: {listed})")
    for i, c in enumerate(config.get("synthetic", {}).get("cases", [])):
        if c["effect"] != "none" and c["effect"] not in known:
            config_error(["synthetic", "cases", i, "effect"],
                         f"unknown effect '{c['effect']}' (none, or one of: {listed})")


# The params rules track the engine by (functions of the wildcards, as Snakemake calls them).
def engine_sha256(wildcards):
    return engine_identity()["sha256"]


def engine_simulation_sha256(wildcards):
    return engine_identity()["simulation_sha256"]


def engine_measurement_sha256(wildcards):
    return engine_identity()["measurement_sha256"]

DESIGN = design_points(config["variety"], config["design"])
# The design's range [a1, b1, a2, b2] for (mu_s, mu_r), where the surfaces were fitted; and the
# same as the command line's "a1,b1,a2,b2".
DESIGN_BOUNDS = [bound(config["design"][factor])
                 for factor in ("static_friction", "rolling_friction") for bound in (min, max)]
DESIGN_BOX = ",".join(repr(float(b)) for b in DESIGN_BOUNDS)
# The largest |theta| a recalibration may move a candidate to (loop.candidates' optional limit).
STRENGTH_LIMITS = {c["effect"]: c["limit"] for c in config["loop"]["candidates"] if "limit" in c}
DESIGN_BY_ID = {p["run_id"]: p for p in DESIGN}


def roots_file():
    return checkpoints.solve.get().output.roots


def verify_design():
    """Verification points; known only once the solve checkpoint has run."""
    with open(roots_file()) as f:
        roots = json.load(f)
    return verify_points(config["variety"], roots, CONTAINERS, config["verify"]["replicates"])


def loop_design():
    """Sensitivity runs of the loop; known once the loop_design checkpoint has run."""
    return read_points(checkpoints.loop_design.get().output.design)


def loop_root_verify():
    """The verification runs at the point the loop works at (the paper's or a refinement
    round's): run_id, stage, container, replicate, seed."""
    with open(checkpoints.loop_design.get().output.root) as f:
        return json.load(f)["verification_runs"]


def loop_fits(wildcards):
    """The surfaces `repose discrepancy` reads: with calibration sensitivities from surfaces and
    a testable root, one per measured (container, observable); otherwise the calibrated
    response's, for the error split."""
    with open(checkpoints.loop_design.get().output.root) as f:
        root = json.load(f)
    if root["testable"] and config["loop"]["calibration_sensitivity"] == "surfaces":
        return [f"{R}/loop/fit/{c}/{o}.json" for c, o in root["measured_pairs"]]
    return [f"{R}/fit/{c}.json" for c in CONTAINERS]


# Every after-run the config allows, by id: <container>-after<k>-<replicate> for rounds 1 to
# loop.rounds. Which of those rounds moved the model, and so have runs, is read from the
# recalibrate checkpoint; the point of a run is read from its round's design.csv, an input of its
# prepare job, when the job runs (after_point).
AFTER_RUNS = after_runs(config["variety"], CONTAINERS, config["loop"]["after_replicates"],
                        config["loop"]["rounds"])


def recalibration_file(k):
    return checkpoints.recalibrate.get(round=str(k)).output.recalibration


def after_rounds():
    """The rounds of recalibration that moved the model, 1, 2, ... up to loop.rounds: each
    starts from the runs of the one before, and the first that adds nothing ends them."""
    rounds = []
    for k in range(1, config["loop"]["rounds"] + 1):
        with open(recalibration_file(k)) as f:
            if json.load(f)["added"] is None:
                break
        rounds.append(k)
    return rounds


def after_ids(k):
    """Round k's run ids: fixed by the config, whatever point the round reaches."""
    return after_run_ids(CONTAINERS, config["loop"]["after_replicates"], int(k))


def after_files(name, rounds):
    return [f"{R}/after/{run_id}/{name}" for k in rounds for run_id in after_ids(k)]


def after_run(run_id):
    """(container, round, replicate, seed) of an after-run id the config allows."""
    if run_id not in AFTER_RUNS:
        raise WorkflowError(f"after run {run_id}: not one of the after-runs that loop.rounds "
                            f"{config['loop']['rounds']} and loop.after_replicates "
                            f"{config['loop']['after_replicates']} allow "
                            "(<container>-after<k>-<replicate>)")
    return AFTER_RUNS[run_id]


def after_point(run_id):
    """An after-run's container and seed, from its id alone. Its point is not read while the
    DAG is built: prepare reads it from the round's design.csv (point_source), a plain input, so
    that a remade round re-prepares its runs by Snakemake's own test (an input remade by a job
    that runs). Read here, from the checkpoint, it would be read from the round's old table
    whenever Snakemake plans the run before it knows the round is to be remade, and Snakemake
    7.21 keeps a job's params as first evaluated for its needrun test and its metadata, so a run
    could stay at its old point under its id."""
    cname, k, rep, seed = after_run(run_id)
    return {"run_id": run_id, "container": cname, "static_friction": None,
            "rolling_friction": None, "replicate": rep, "effects": "", "seed": seed,
            "point_source": f"{R}/loop/round{k}/design.csv"}


def synthetic_proof_inputs():
    """The report's inputs for its section on the synthetic proof: proof.json and the figure
    beside it, when the config names one (made by scripts/prove-loop.sh)."""
    path = config.get("synthetic_proof") or ""
    if not path:
        return {}
    return {"proof": path, "proof_figure": os.path.join(os.path.dirname(path), "proof.png")}


def synthetic_points(case=None):
    """Runs that make synthetic measured data (rules/synthetic.smk): every case, or one."""
    from repose_workflow.loop_points import synthetic_points as points
    cases = config.get("synthetic", {}).get("cases", [])
    return [p for c in cases if case in (None, c["name"])
            for p in points(config["variety"], c, CONTAINERS)]


# Round k's refine_plan checkpoint. A plan read before Snakemake remakes it plans at most runs
# that are then not wanted: a refinement run's point is read from the plan when the run is
# prepared, and a remade plan is newer than the run files made from the old one.
def refine_plan_output(k):
    return checkpoints.refine_plan.get(round=str(k)).output


def refine_grid(k):
    """Round k's grid runs; known once its plan has run (none when the round is not needed)."""
    return read_points(refine_plan_output(k).design)


def refine_verification(k):
    """Round k's verification runs: fixed ids, the point read from the round's solution."""
    return refine_points.verification_points(config["variety"], k, (None, None), CONTAINERS,
                                             config["verify"]["replicates"])


def refine_rounds():
    """The refinement rounds that ran, and the round whose plan ended them."""
    rounds = []
    for k in range(1, config["refine"]["rounds"] + 2):
        with open(refine_plan_output(k).plan) as f:
            if json.load(f)["status"] != "refine":
                return rounds, k
        rounds.append(k)
    raise WorkflowError("refinement: the plan after the last round did not end the rounds")


def refine_point(run_id):
    """A refine run's seed and, from the id alone, which file holds its point."""
    parsed = refine_points.parse_run_id(run_id)
    if parsed is None:
        raise WorkflowError(f"refine run {run_id}: not a refinement run id")
    k, kind, j, rep = parsed
    cname = run_container(types.SimpleNamespace(stage="refine", run_id=run_id))
    tag = f"g{j}" if kind == "g" else "v"
    return {"run_id": run_id, "container": cname, "static_friction": None,
            "rolling_friction": None, "replicate": rep, "effects": "",
            "seed": refine_points.seed_for(config["variety"], f"{cname}|refine{k}|{tag}", 0, 0,
                                           rep),
            "point_source": (f"{R}/refine/round{k}/plan.json" if kind == "g"
                             else f"{R}/refine/round{k}/solution.json")}


def point_source(wildcards):
    """The file a refine or after run's point is read from when it is prepared: its refinement
    round's plan or solution, or its recalibration round's design.csv."""
    if wildcards.stage == "refine":
        return refine_point(wildcards.run_id)["point_source"]
    if wildcards.stage == "after":
        return after_point(wildcards.run_id)["point_source"]
    return []


STAGE_POINTS = {"verify": verify_design, "loop": loop_design, "synthetic": synthetic_points}


def point(wildcards):
    """The point of a run directory: a design run's from the config; a refinement or after
    run's seed from its id, its point (None here) from its point_source when it is prepared; a
    verification or loop run's from its checkpoint's table."""
    if wildcards.stage == "runs":
        return DESIGN_BY_ID[wildcards.run_id]
    if wildcards.stage == "refine":
        return refine_point(wildcards.run_id)
    if wildcards.stage == "after":
        return after_point(wildcards.run_id)
    for p in STAGE_POINTS[wildcards.stage]():
        if p["run_id"] == wildcards.run_id:
            return p
    raise WorkflowError(f"no {wildcards.stage} run {wildcards.run_id} in the table that lays out "
                        f"its stage now; if that table was just remade, the run was planned from "
                        f"the old one: invoke the workflow again")


# A verification or loop run takes its point from the table of the checkpoint that lays it out
# (solve, loop_design), and its id carries the point (design_points.py). When a resume remakes
# the checkpoint, Snakemake 7.21 may already have planned runs from its old output, and a param
# that then reads it stops the whole workflow ("Rule parameter depends on checkpoint ...").
# So the rules of a run take its container from its id, and prepare waits for the checkpoint
# (ancient: remaking it re-runs no run whose point it leaves as it was); a run the remade
# checkpoint no longer has is then dropped before it is prepared. An after-run needs neither:
# its id is fixed by the config and names its container and round (AFTER_RUNS), and its point
# is an input file of prepare (point_source).
def run_container(wildcards):
    if wildcards.stage in ("runs", "synthetic"):
        return point(wildcards)["container"]
    if wildcards.stage == "after":
        return after_run(wildcards.run_id)[0]
    for c in sorted(CONTAINERS, key=len, reverse=True):
        if wildcards.run_id.startswith(f"{c}-"):
            return c
    raise WorkflowError(f"{wildcards.stage} run {wildcards.run_id}: its id names none of the "
                        f"containers {', '.join(CONTAINERS)}")


def run_checkpoint(wildcards):
    """The output of the checkpoint that lays out a run, as Snakemake names the checkpoint by it
    (its first output); none for a design, refinement, after or synthetic run."""
    if wildcards.stage == "verify":
        return ancient(f"{R}/roots.json")
    if wildcards.stage == "loop":
        return ancient(f"{R}/loop/root.json")
    return []


def run_files(stage, name, points):
    return [f"{R}/{stage}/{p['run_id']}/{name}" for p in points]


def verify_run_files(name):
    def inputs(wildcards):
        return run_files("verify", name, verify_design())
    return inputs


def pick_run(cname, mu_s, mu_r):
    """Replicate 1 of a design point: the run whose time series the figures draw."""
    for p in DESIGN:
        if (p["container"], p["static_friction"], p["rolling_friction"], p["replicate"]) == (
                cname, mu_s, mu_r, 1):
            return p
    raise WorkflowError(f"no design run for {cname} mu_s={mu_s} mu_r={mu_r}")


def figure_runs(factor):
    """Runs of Figures 13/14 and 16/17: one factor's levels with the other held fixed."""
    fig = config["figures"]
    out = []
    for c in CONTAINERS:
        if factor == "static_friction":
            out += [pick_run(c, s, fig["fixed_rolling_friction"]) for s in config["design"]["static_friction"]]
        else:
            out += [pick_run(c, fig["fixed_static_friction"], r) for r in config["design"]["rolling_friction"]]
    return out


def heap_runs():
    """The runs the heap figure draws: replicate 1 of the held design point, per container."""
    fig = config["figures"]
    return [pick_run(c, fig["fixed_static_friction"], fig["fixed_rolling_friction"])
            for c in CONTAINERS]


def profile_run():
    rid = config["figures"]["profile_run"]
    if rid:
        if rid not in DESIGN_BY_ID:
            config_error(["figures", "profile_run"], f"no design run '{rid}'")
        return DESIGN_BY_ID[rid]
    return next(p for p in DESIGN if p["container"] == CONTAINERS[-1])


wildcard_constraints:
    stage="runs|verify|refine|loop|after|synthetic",
    run_id="[A-Za-z0-9_.-]+",
    container_name="|".join(CONTAINERS),
    observable="[a-z_]+",
    round="[1-9][0-9]*",
