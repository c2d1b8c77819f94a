# Stage 5b: sequential refinement of the calibration (docs/analysis.md, "Refinement"). When the
# paper's root lies outside the design box, when no admissible root exists, or when its
# verification misses a measured mean, rounds of local grids about the best admissible point
# follow: each fits quadratics to the runs inside its window, solves the bounded two-angle
# calibration there and verifies the new point by direct simulation, until the point verifies,
# a bound of the admissible region blocks it, or refine.rounds are spent. The runs themselves are
# rules prepare/simulate/measure (stage "refine"); their points come from the round's files.
REFINE = f"{R}/refine"


# Round k's plan: needed or not, and if so its window and grid. refine.rounds enters only as
# whether this round is past it, so raising it re-plans only the round that ended on it.
checkpoint refine_plan:
    input:
        unpack(refine_plan_inputs),
    output:
        plan=f"{REFINE}/round{{round}}/plan.json",
        plan_m=m(f"{REFINE}/round{{round}}/plan.json"),
        design=f"{REFINE}/round{{round}}/design.csv",
        design_m=m(f"{REFINE}/round{{round}}/design.csv"),
    params:
        variety=config["variety"],
        containers=CONTAINERS,
        settings={k: v for k, v in config["refine"].items() if k != "rounds"},
        past_last_round=lambda wc: int(wc.round) > config["refine"]["rounds"],
        design_box=DESIGN_BOUNDS,
        admissible_x1_max=config["analysis"]["admissible_static_friction_max"],
        alpha=config["loop"]["alpha"],
    log:
        f"{R}/logs/refine/round{{round}}/plan.log",
    benchmark:
        f"{R}/benchmarks/refine/round{{round}}/plan.tsv"
    resources:
        **res("refine_plan"),
    script:
        "../scripts/write_refine_plan.py"


rule refine_table:
    input:
        unpack(refine_table_inputs),
    output:
        table=f"{REFINE}/round{{round}}/runs.csv",
        table_m=m(f"{REFINE}/round{{round}}/runs.csv"),
    log:
        f"{R}/logs/refine/round{{round}}/table.log",
    benchmark:
        f"{R}/benchmarks/refine/round{{round}}/table.tsv"
    resources:
        **res("refine_table"),
    script:
        "../scripts/collect_refine_table.py"


rule refine_fit:
    input:
        table=f"{REFINE}/round{{round}}/runs.csv",
        engine=ancient(ENGINE),
    output:
        fit=f"{REFINE}/round{{round}}/fit/{{container_name}}.json",
        fit_m=m(f"{REFINE}/round{{round}}/fit/{{container_name}}.json"),
    params:
        engine_sha256=engine_sha256,
        response=config["analysis"]["response"],
    log:
        f"{R}/logs/refine/round{{round}}/fit/{{container_name}}.log",
    benchmark:
        f"{R}/benchmarks/refine/round{{round}}/fit/{{container_name}}.tsv"
    resources:
        **res("fit"),
    script:
        "../scripts/fit_surface.py"


# The bounded calibration on the round's local surfaces, inside its window.
rule refine_solve:
    input:
        plan=f"{REFINE}/round{{round}}/plan.json",
        fits=expand(f"{REFINE}/round{{{{round}}}}/fit/{{container_name}}.json",
                    container_name=CONTAINERS),
        measured=MEASURED,
        engine=ancient(ENGINE),
    output:
        solution=f"{REFINE}/round{{round}}/solution.json",
        solution_m=m(f"{REFINE}/round{{round}}/solution.json"),
    params:
        engine_sha256=engine_sha256,
        containers=CONTAINERS,
        observable=config["analysis"]["response"],
        admissible_x1_max=config["analysis"]["admissible_static_friction_max"],
        alpha=config["loop"]["alpha"],
        draws=config["analysis"]["calibration_draws"],
    log:
        f"{R}/logs/refine/round{{round}}/solve.log",
    benchmark:
        f"{R}/benchmarks/refine/round{{round}}/solve.tsv"
    resources:
        **res("solve"),
    script:
        "../scripts/solve_refined.py"


rule refine_verification:
    input:
        solution=f"{REFINE}/round{{round}}/solution.json",
        measured=MEASURED,
        measurements=lambda wc: run_files("refine", "measurement.json",
                                          refine_verification(int(wc.round))),
    output:
        runs=f"{REFINE}/round{{round}}/verification_runs.csv",
        runs_m=m(f"{REFINE}/round{{round}}/verification_runs.csv"),
        summary=f"{REFINE}/round{{round}}/verification.csv",
        summary_m=m(f"{REFINE}/round{{round}}/verification.csv"),
    params:
        response=config["analysis"]["response"],
        containers=CONTAINERS,
    log:
        f"{R}/logs/refine/round{{round}}/verification.log",
    benchmark:
        f"{R}/benchmarks/refine/round{{round}}/verification.tsv"
    resources:
        **res("collect_verification"),
    script:
        "../scripts/collect_refine_verification.py"


# The calibration the model ends with: the point, its uncertainty, its verification, every
# round's path, and the verdict (verified, blocked by the admissible region, or rounds spent).
rule calibration:
    input:
        unpack(calibration_inputs),
    output:
        calibration=f"{R}/calibration.json",
        calibration_m=m(f"{R}/calibration.json"),
        verification=f"{R}/calibration_verification.csv",
        verification_m=m(f"{R}/calibration_verification.csv"),
    params:
        tolerance=config["refine"]["tolerance_u"],
        alpha=config["loop"]["alpha"],
    log:
        f"{R}/logs/calibration.log",
    benchmark:
        f"{R}/benchmarks/calibration.tsv"
    resources:
        **res("calibration"),
    script:
        "../scripts/write_calibration.py"
