# Stage 6: close the loop (DESIGN.md §7, docs/discrepancy.md). At the root whose verification is
# closest to the measured data: common-seed sensitivity runs (checkpoint loop_design), the
# residual, its split and the candidate scores (repose discrepancy), the chosen effect added and
# the model recalibrated (checkpoint recalibrate), runs of the repaired model, and the error of
# every measured observable before and after. The runs themselves are rules prepare/simulate/
# measure (stages "loop" and "after").
LOOP = f"{R}/loop"


checkpoint loop_design:
    input:
        roots=f"{R}/roots.json",
        verification=f"{R}/verification.csv",
        measured=MEASURED,
    output:
        root=f"{LOOP}/root.json",
        root_m=m(f"{LOOP}/root.json"),
        design=f"{LOOP}/design.csv",
        design_m=m(f"{LOOP}/design.csv"),
    params:
        variety=config["variety"],
        containers=CONTAINERS,
        pairs=config["loop"]["pairs"],
        steps=config["loop"]["steps"],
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
        verify_design=f"{R}/verify_design.csv",
        loop_design=f"{LOOP}/design.csv",
        verify_measurements=lambda wc: run_files("verify", "measurement.json", loop_root_verify()),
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


rule discrepancy:
    input:
        root=f"{LOOP}/root.json",
        measured=MEASURED,
        verify=f"{LOOP}/verify.csv",
        sensitivity=f"{LOOP}/sensitivity.csv",
        fits=expand(f"{R}/fit/{{container_name}}.json", container_name=CONTAINERS),
        engine=ancient(ENGINE),
    output:
        discrepancy=f"{LOOP}/discrepancy.json",
        discrepancy_m=m(f"{LOOP}/discrepancy.json"),
    params:
        engine=ENGINE,
        engine_sha256=ENGINE_SHA256,
        alpha=config["loop"]["alpha"],
        containers=CONTAINERS,
    log:
        f"{R}/logs/loop/discrepancy.log",
    benchmark:
        f"{R}/benchmarks/loop/discrepancy.tsv"
    resources:
        **res("discrepancy"),
    script:
        "../scripts/run_discrepancy.py"


checkpoint recalibrate:
    input:
        root=f"{LOOP}/root.json",
        discrepancy=f"{LOOP}/discrepancy.json",
    output:
        recalibration=f"{LOOP}/recalibration.json",
        recalibration_m=m(f"{LOOP}/recalibration.json"),
        design=f"{LOOP}/after_design.csv",
        design_m=m(f"{LOOP}/after_design.csv"),
    params:
        variety=config["variety"],
        containers=CONTAINERS,
        replicates=config["loop"]["after_replicates"],
    log:
        f"{R}/logs/loop/recalibrate.log",
    benchmark:
        f"{R}/benchmarks/loop/recalibrate.tsv"
    resources:
        **res("recalibrate"),
    script:
        "../scripts/write_recalibration.py"


rule loop_errors:
    input:
        measured=MEASURED,
        verify=f"{LOOP}/verify.csv",
        recalibration=f"{LOOP}/recalibration.json",
        after_design=f"{LOOP}/after_design.csv",
        after_measurements=lambda wc: run_files("after", "measurement.json", after_design()),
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
