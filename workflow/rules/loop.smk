# Stage 6: close the loop (docs/discrepancy.md). At the root whose verification is
# closest to the measured data: common-seed sensitivity runs (checkpoint loop_design), the
# residual, its split and the candidate scores (repose discrepancy), the chosen effect added and
# the model recalibrated (checkpoint recalibrate), runs of the repaired model, and the error of
# every measured observable before and after. The runs themselves are rules prepare/simulate/
# measure (stages "loop" and "after").
LOOP = f"{R}/loop"


checkpoint loop_design:
    input:
        calibration=f"{R}/calibration.json",
        roots=f"{R}/roots.json",
        measured=MEASURED,
    output:
        root=f"{LOOP}/root.json",
        root_m=m(f"{LOOP}/root.json"),
        design=f"{LOOP}/design.csv",
        design_m=m(f"{LOOP}/design.csv"),
    params:
        variety=config["variety"],
        containers=CONTAINERS,
        replicates=config["verify"]["replicates"],
        design_box=DESIGN_BOUNDS,
        pairs=config["loop"]["pairs"],
        steps=config["loop"]["steps"],
        calibration_sensitivity=config["loop"]["calibration_sensitivity"],
        candidates={c["effect"]: c["step"] for c in config["loop"]["candidates"]},
    log:
        f"{R}/logs/loop/design.log",
    benchmark:
        f"{R}/benchmarks/loop/design.tsv"
    resources:
        **res("loop_design"),
    script:
        "../scripts/write_loop_design.py"


rule loop_tables:
    input:
        root=f"{LOOP}/root.json",
        loop_design=f"{LOOP}/design.csv",
        verify_measurements=lambda wc: [f"{R}/{q['stage']}/{q['run_id']}/measurement.json"
                                        for q in loop_root_verify()],
        loop_measurements=lambda wc: run_files("loop", "measurement.json", loop_design()),
    output:
        verify=f"{LOOP}/verify.csv",
        verify_m=m(f"{LOOP}/verify.csv"),
        sensitivity=f"{LOOP}/sensitivity.csv",
        sensitivity_m=m(f"{LOOP}/sensitivity.csv"),
    params:
        pairs=config["loop"]["pairs"],
    log:
        f"{R}/logs/loop/tables.log",
    benchmark:
        f"{R}/benchmarks/loop/tables.tsv"
    resources:
        **res("loop_tables"),
    script:
        "../scripts/write_loop_tables.py"


# A quadratic surface for one measured observable over the runs where the loop's point was
# found (the design's, or the last refinement round's window): its gradient at the point is the
# sensitivity to mu_s, mu_r (loop.calibration_sensitivity: surfaces).
rule loop_fit:
    input:
        table=loop_surfaces_table,
        engine=ancient(ENGINE),
    output:
        fit=f"{LOOP}/fit/{{container_name}}/{{observable}}.json",
        fit_m=m(f"{LOOP}/fit/{{container_name}}/{{observable}}.json"),
    params:
        engine_sha256=engine_sha256,
        response=lambda wc: wc.observable,
    log:
        f"{R}/logs/loop/fit/{{container_name}}/{{observable}}.log",
    benchmark:
        f"{R}/benchmarks/loop/fit/{{container_name}}/{{observable}}.tsv"
    resources:
        **res("fit"),
    script:
        "../scripts/fit_surface.py"


rule discrepancy:
    input:
        root=f"{LOOP}/root.json",
        measured=MEASURED,
        verify=f"{LOOP}/verify.csv",
        sensitivity=f"{LOOP}/sensitivity.csv",
        fits=loop_fits,
        engine=ancient(ENGINE),
    output:
        discrepancy=f"{LOOP}/discrepancy.json",
        discrepancy_m=m(f"{LOOP}/discrepancy.json"),
    params:
        engine_sha256=engine_sha256,
        alpha=config["loop"]["alpha"],
        steps=config["loop"]["steps"],
        base_refit=config["loop"]["base_refit"],
        step_box=config["loop"]["step_box"],
        choice=config["loop"]["choice"],
        box=DESIGN_BOX,
        limits=STRENGTH_LIMITS,
    log:
        f"{R}/logs/loop/discrepancy.log",
    benchmark:
        f"{R}/benchmarks/loop/discrepancy.tsv"
    resources:
        **res("discrepancy"),
    script:
        "../scripts/run_discrepancy.py"


# Round k: the chosen effect added (round 1), or its strength and mu_s, mu_r moved by one more
# Gauss-Newton step from round k - 1's runs, or, when those fitted worse than their anchor's,
# half of that step from the anchor; the runs that check it follow (stage "after"). loop.rounds
# is not a param: round k does not depend on how many rounds may follow, and as a param it would
# remake every round, and their runs, of a results folder whose rounds are raised. A checkpoint
# for one thing only: whether the round moved the model, and so has runs (common.smk,
# after_rounds). Its runs' ids are the config's, <container>-after<k>-<replicate>; their point
# is in its design.csv, which their prepare reads as an input (common.smk, after_point).
checkpoint recalibrate:
    input:
        unpack(recalibrate_inputs),
        engine=ancient(ENGINE),
    output:
        recalibration=f"{LOOP}/round{{round}}/recalibration.json",
        recalibration_m=m(f"{LOOP}/round{{round}}/recalibration.json"),
        design=f"{LOOP}/round{{round}}/design.csv",
        design_m=m(f"{LOOP}/round{{round}}/design.csv"),
    params:
        variety=config["variety"],
        containers=CONTAINERS,
        replicates=config["loop"]["after_replicates"],
        limits=STRENGTH_LIMITS,
        engine_sha256=engine_sha256,
    log:
        f"{R}/logs/loop/round{{round}}/recalibrate.log",
    benchmark:
        f"{R}/benchmarks/loop/round{{round}}/recalibrate.tsv"
    resources:
        **res("recalibrate"),
    script:
        "../scripts/write_recalibration.py"


# The runs of round k as `repose discrepancy` reads a verification, and what of them could not
# be measured (a heap the recalibrated model left with a flat flank).
rule round_runs:
    input:
        design=f"{LOOP}/round{{round}}/design.csv",
        measurements=lambda wc: after_files("measurement.json", [wc.round]),
    output:
        table=f"{LOOP}/round{{round}}/runs.csv",
        table_m=m(f"{LOOP}/round{{round}}/runs.csv"),
        unmeasured=f"{LOOP}/round{{round}}/unmeasured.json",
        unmeasured_m=m(f"{LOOP}/round{{round}}/unmeasured.json"),
    log:
        f"{R}/logs/loop/round{{round}}/runs.log",
    benchmark:
        f"{R}/benchmarks/loop/round{{round}}/runs.tsv"
    resources:
        **res("loop_tables"),
    script:
        "../scripts/write_round_runs.py"


# Round k >= 2: the residual of round k - 1's runs, with the chosen effect as the only
# candidate, gives the next step. Runs that left a measured observable unmeasured are not
# judged (run_discrepancy.py): their chi^2 would be over fewer observables than their anchor's.
rule round_discrepancy:
    input:
        root=f"{LOOP}/root.json",
        previous=lambda wc: f"{previous_round(wc)}/recalibration.json",
        measured=MEASURED,
        verify=lambda wc: f"{previous_round(wc)}/runs.csv",
        unmeasured=lambda wc: f"{previous_round(wc)}/unmeasured.json",
        sensitivity=f"{LOOP}/sensitivity.csv",
        fits=loop_fits,
        engine=ancient(ENGINE),
    output:
        discrepancy=f"{LOOP}/round{{round}}/discrepancy.json",
        discrepancy_m=m(f"{LOOP}/round{{round}}/discrepancy.json"),
        sensitivity=f"{LOOP}/round{{round}}/sensitivity.csv",
        sensitivity_m=m(f"{LOOP}/round{{round}}/sensitivity.csv"),
    params:
        engine_sha256=engine_sha256,
        alpha=config["loop"]["alpha"],
        steps=config["loop"]["steps"],
        step_box=config["loop"]["step_box"],
        box=DESIGN_BOX,
        limits=STRENGTH_LIMITS,
    log:
        f"{R}/logs/loop/round{{round}}/discrepancy.log",
    benchmark:
        f"{R}/benchmarks/loop/round{{round}}/discrepancy.tsv"
    resources:
        **res("discrepancy"),
    script:
        "../scripts/run_discrepancy.py"


# loop.rounds as a file that loop_errors reads: see write_loop_rounds.py for why not a param.
rule loop_rounds:
    output:
        rounds=f"{LOOP}/rounds.json",
        rounds_m=m(f"{LOOP}/rounds.json"),
    params:
        rounds=config["loop"]["rounds"],
    log:
        f"{R}/logs/loop/rounds.log",
    benchmark:
        f"{R}/benchmarks/loop/rounds.tsv"
    resources:
        **res("loop_rounds"),
    script:
        "../scripts/write_loop_rounds.py"


rule loop_errors:
    input:
        unpack(final_round_inputs),
        rounds_allowed=f"{LOOP}/rounds.json",
        measured=MEASURED,
        verify=f"{LOOP}/verify.csv",
    output:
        table=f"{LOOP}/before_after.csv",
        table_m=m(f"{LOOP}/before_after.csv"),
        summary=f"{LOOP}/summary.json",
        summary_m=m(f"{LOOP}/summary.json"),
    params:
        containers=CONTAINERS,
        response=config["analysis"]["response"],
    log:
        f"{R}/logs/loop/errors.log",
    benchmark:
        f"{R}/benchmarks/loop/errors.tsv"
    resources:
        **res("loop_errors"),
    script:
        "../scripts/collect_loop_errors.py"


rule figure_loop:
    input:
        table=f"{LOOP}/before_after.csv",
        summary=f"{LOOP}/summary.json",
    output:
        figure=f"{R}/figures/loop_residuals.png",
        figure_m=m(f"{R}/figures/loop_residuals.png"),
    log:
        f"{R}/logs/figures/loop_residuals.log",
    benchmark:
        f"{R}/benchmarks/figures/loop_residuals.tsv"
    resources:
        **res("figures"),
    script:
        "../scripts/plot_loop_residuals.py"
