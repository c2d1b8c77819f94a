# Stage 5: simulate every admissible root group in both containers, with replicates, and compare
# with the measured angles. The runs themselves are rules prepare/simulate/measure (stage "verify").


rule verify_design:
    input:
        roots=f"{R}/roots.json",
    output:
        table=f"{R}/verify_design.csv",
        table_m=m(f"{R}/verify_design.csv"),
    params:
        variety=config["variety"],
        containers=CONTAINERS,
        replicates=config["verify"]["replicates"],
    log:
        f"{R}/logs/verify_design.log",
    benchmark:
        f"{R}/benchmarks/verify_design.tsv"
    resources:
        **res("verify_design"),
    script:
        "../scripts/write_verify_design.py"


rule collect_verification:
    input:
        design=f"{R}/verify_design.csv",
        roots=f"{R}/roots.json",
        measured=MEASURED,
        measurements=verify_run_files("measurement.json"),
    output:
        runs=f"{R}/verification_runs.csv",
        runs_m=m(f"{R}/verification_runs.csv"),
        summary=f"{R}/verification.csv",
        summary_m=m(f"{R}/verification.csv"),
    params:
        response=config["analysis"]["response"],
        containers=CONTAINERS,
    log:
        f"{R}/logs/collect_verification.log",
    benchmark:
        f"{R}/benchmarks/collect_verification.tsv"
    resources:
        **res("collect_verification"),
    script:
        "../scripts/collect_verification.py"


# Every simulation of this variety (design, verification, loop): parameters, engine, cost, results.
rule ledger:
    input:
        design=f"{R}/design.csv",
        verify_design=f"{R}/verify_design.csv",
        refine_designs=lambda wc: [f"{REFINE}/round{k}/design.csv" for k in refine_rounds()[0]],
        refine_solutions=lambda wc: [f"{REFINE}/round{k}/solution.json"
                                     for k in refine_rounds()[0]],
        loop_design=f"{R}/loop/design.csv",
        after_designs=lambda wc: [f"{R}/loop/round{k}/design.csv" for k in after_rounds()],
        results=all_runs("result.h5"),
        measurements=all_runs("measurement.json"),
    output:
        ledger=f"{R}/ledger.csv",
        ledger_m=m(f"{R}/ledger.csv"),
    params:
        variety=config["variety"],
        containers=CONTAINERS,
        replicates=config["verify"]["replicates"],
    log:
        f"{R}/logs/ledger.log",
    benchmark:
        f"{R}/benchmarks/ledger.tsv"
    resources:
        **res("ledger"),
    script:
        "../scripts/write_ledger.py"
