# Stages 3-4: the tidy table of every design run, a quadratic surface (with ANOVA) per
# container, and the root groups where both surfaces meet the measured means.


rule collect_runs:
    input:
        design=f"{R}/design.csv",
        measurements=run_files("runs", "measurement.json", DESIGN),
    output:
        table=f"{R}/runs.csv",
        table_m=m(f"{R}/runs.csv"),
    log:
        f"{R}/logs/collect_runs.log",
    benchmark:
        f"{R}/benchmarks/collect_runs.tsv"
    resources:
        **res("collect_runs"),
    script:
        "../scripts/collect_runs.py"


# repose fit: full quadratic on every replicate, SEs, R², lack of fit, two-way ANOVA (docs/analysis.md)
rule fit:
    input:
        table=f"{R}/runs.csv",
        engine=ancient(ENGINE),
    output:
        fit=f"{R}/fit/{{container_name}}.json",
        fit_m=m(f"{R}/fit/{{container_name}}.json"),
    params:
        engine_sha256=engine_sha256,
        response=config["analysis"]["response"],
    log:
        f"{R}/logs/fit/{{container_name}}.log",
    benchmark:
        f"{R}/benchmarks/fit/{{container_name}}.tsv"
    resources:
        **res("fit"),
    script:
        "../scripts/fit_surface.py"


# A checkpoint: how many verification runs follow depends on how many roots are admissible.
checkpoint solve:
    input:
        fits=expand(f"{R}/fit/{{container_name}}.json", container_name=CONTAINERS),
        measured=MEASURED,
        engine=ancient(ENGINE),
    output:
        roots=f"{R}/roots.json",
        roots_m=m(f"{R}/roots.json"),
    params:
        engine_sha256=engine_sha256,
        containers=CONTAINERS,
        observable=config["analysis"]["response"],
        admissible_x1_max=config["analysis"]["admissible_static_friction_max"],
        design_box=DESIGN_BOUNDS,
    log:
        f"{R}/logs/solve.log",
    benchmark:
        f"{R}/benchmarks/solve.tsv"
    resources:
        **res("solve"),
    script:
        "../scripts/solve_roots.py"
