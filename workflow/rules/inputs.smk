# Input functions of the rules: what a job reads, decided from the config, the design and the
# checkpoints' outputs. Snakemake calls them while it builds the DAG; the rule files hold rules
# only (snakemake --lint).

# ---- rules/simulate.smk

def prepare_sets(wildcards):
    sets = config["prepare"]["set"]
    return sets.get("all", []) + sets.get(run_container(wildcards), [])


# ---- rules/design.smk

def fill_calibration():
    """variety.json's fill_calibration (container, count, target_height_m), or None."""
    return load_json(os.path.join(variety_dir(), "variety.json"), "variety").get("fill_calibration")


def fill_container():
    return (fill_calibration() or {}).get("container", "acrylic_box")


def fill_sets(wildcards):
    """The config's edits of that container's runs, then the fill's own: its kernel count, and a
    stop soon after the fill is recorded (when the walls start to move, well before 1 s)."""
    sets = config["prepare"]["set"]
    own = ["stop.max_time=1.0"]
    if fill_calibration():
        own.append(f"insertions.0.count={int(fill_calibration()['count'])}")
    return sets.get("all", []) + sets.get(fill_container(), []) + own


# ---- rules/verify.smk

def all_runs(name):
    """An input function: the file `name` of every run of this variety (design, verification,
    refinement rounds, loop)."""
    def inputs(wildcards):
        rounds, _ = refine_rounds()
        refine = [q for k in rounds for q in refine_grid(k) + refine_verification(k)]
        return (run_files("runs", name, DESIGN) + run_files("verify", name, verify_design())
                + run_files("refine", name, refine)
                + run_files("loop", name, loop_design()) + after_files(name, after_rounds()))
    return inputs


# ---- rules/refine.smk

def refine_plan_inputs(wildcards):
    """Round 1 starts from the paper's root and its verification; round k from round k - 1's
    solution and verification."""
    k = int(wildcards.round)
    if k == 1:
        return {"roots": f"{R}/roots.json", "verification": f"{R}/verification.csv"}
    return {"previous": f"{REFINE}/round{k - 1}/plan.json",
            "solution": f"{REFINE}/round{k - 1}/solution.json",
            "verification": f"{REFINE}/round{k - 1}/verification.csv"}


def refine_table_inputs(wildcards):
    """Every run made up to round k's grid, for the runs inside its window: the design, the
    paper's verification, every round's grid up to k and every earlier round's verification."""
    k = int(wildcards.round)
    files = (run_files("runs", "measurement.json", DESIGN)
             + run_files("verify", "measurement.json", verify_design()))
    for j in range(1, k + 1):
        files += run_files("refine", "measurement.json", refine_grid(j))
    for j in range(1, k):
        files += run_files("refine", "measurement.json", refine_verification(j))
    return {"plan": refine_plan_output(k).plan, "measurements": files}


def calibration_inputs(wildcards):
    rounds, last = refine_rounds()
    return {"roots": f"{R}/roots.json", "verification": f"{R}/verification.csv",
            "final_plan": refine_plan_output(last).plan,
            "plans": [f"{REFINE}/round{k}/plan.json" for k in rounds],
            "solutions": [f"{REFINE}/round{k}/solution.json" for k in rounds],
            "verifications": [f"{REFINE}/round{k}/verification.csv" for k in rounds]}


# ---- rules/loop.smk

def loop_surfaces_table(wildcards):
    """The run table the loop's surfaces are fitted over: the design's, or the last refinement
    round's (loop_design's root.json names it)."""
    with open(checkpoints.loop_design.get().output.root) as f:
        return f"{R}/{json.load(f)['surfaces_table']}"


def round_discrepancy_file(k):
    """The discrepancy of the runs that round k starts from: round k - 1's, or for round 1 the
    verification at the root."""
    return f"{LOOP}/discrepancy.json" if k == 1 else f"{LOOP}/round{k}/discrepancy.json"


def recalibrate_inputs(wildcards):
    """Round 1 starts from the loop's discrepancy at the root; round k from the discrepancy of
    round k - 1's runs, judged against the runs of every round before (which one is its anchor:
    recalibration_chain.py)."""
    k = int(wildcards.round)
    return {"root": f"{LOOP}/root.json",
            "discrepancies": [round_discrepancy_file(j) for j in range(1, k + 1)],
            "recalibrations": [f"{LOOP}/round{j}/recalibration.json" for j in range(1, k)]}


def previous_round(wildcards):
    return f"{LOOP}/round{int(wildcards.round) - 1}"


def final_round_inputs(wildcards):
    """Every round's recalibration (up to the one that stopped), its runs, and the discrepancy of
    every set of runs (verification, then each round's): a round's step is kept only when its
    runs fit the measured data better than those it started from."""
    rounds = after_rounds()
    return {
        "recalibrations": [recalibration_file(k) for k in range(1, config["loop"]["rounds"] + 1)
                           if k <= (rounds[-1] + 1 if rounds else 1)],
        "round_runs": [f"{LOOP}/round{k}/runs.csv" for k in rounds],
        "discrepancies": [round_discrepancy_file(k) for k in range(1, len(rounds) + 2)],
    }


# ---- rules/report.smk

def calibration_round_fits(wildcards):
    """Every refinement round's local surfaces, round by round, containers in config order."""
    rounds, _ = refine_rounds()
    return [f"{REFINE}/round{k}/fit/{c}.json" for k in rounds for c in CONTAINERS]
