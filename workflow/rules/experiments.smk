# The experiment registry (workflow/scripts/repose_workflow/experiments.py, docs/workflow.md "Experiments"): each
# invocation that runs (not a dry run) is recorded in {R}/experiments.sqlite; a successful one
# also gets a snapshot of its small artefacts in {R}/experiments/<id>/ and prints a summary.
from repose_workflow import experiments  # noqa: E402  (workflow/scripts is on sys.path: rules/common.smk)
from repose_workflow import experiment_history  # noqa: E402

EXPERIMENT = {}


def experiment_inputs():
    """Files outside the variety folder whose hashes the registry records (the variety folder's
    are all recorded): the materials, the design's containers, the engine defaults, the paper's
    tables and the report template."""
    return [config["materials"], *[container_file(c) for c in CONTAINERS], ENGINE_DEFAULTS,
            PAPER, "report/template.html"]


def experiment_failed(message):
    raise WorkflowError(f"experiment registry: {message}")


onstart:
    try:
        EXPERIMENT["id"] = experiments.on_start(
            R, config, sys.argv, VARIETY_DIR, experiment_inputs(),
            dict(engine_identity()),
            os.path.join(workflow.basedir, ".."))
    except (experiments.RegistryError, OSError) as e:
        experiment_failed(e)
    print(f"repose experiment {EXPERIMENT['id']} started (registry {experiments.db_path(R)})",
          file=sys.stderr)


onsuccess:
    if "id" in EXPERIMENT:
        try:
            e = experiments.on_end(R, EXPERIMENT["id"], "success")
            experiment_history.write(R, config["variety"])
        except (experiments.RegistryError, OSError) as err:
            experiment_failed(f"{err} (the workflow itself succeeded)")
        print("\n".join(experiments.summary_lines(e)), flush=True)


onerror:
    if "id" in EXPERIMENT:
        try:
            e = experiments.on_end(R, EXPERIMENT["id"], "error",
                                   message="a job failed; see the log above")
            experiment_history.write(R, config["variety"])
            print(f"repose experiment {e['id']}: error (recorded in {experiments.db_path(R)})",
                  file=sys.stderr)
        except (experiments.RegistryError, OSError) as err:
            print(f"experiment registry: {err}", file=sys.stderr)
