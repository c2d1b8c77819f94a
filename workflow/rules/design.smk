# Stage 1: the variety is valid, and the design with its run ids and seeds.


# `repose variety check` validates shapes, mix and measured data; every prepare job waits for it,
# so a broken variety stops the workflow before any simulation. Its inputs are the files the runs
# are made from: an edited measured.csv is checked again by the engine where the analysis reads
# it (solve, verification, loop), which refuses a bad row naming the file and the field, and
# does not make the simulations again.
rule check_variety:
    input:
        files=VARIETY_RUN_FILES,
        materials=config["materials"],
        engine=ancient(ENGINE),
    output:
        report=f"{R}/checks/variety.txt",
        report_m=m(f"{R}/checks/variety.txt"),
    params:
        engine_simulation_sha256=engine_simulation_sha256,
        variety_dir=lambda wc, input: os.path.dirname(input.files[0]),
    log:
        f"{R}/logs/check_variety.log",
    benchmark:
        f"{R}/benchmarks/check_variety.tsv"
    resources:
        **res("check_variety"),
    script:
        "../scripts/check_variety.py"


# The design table is the record of what is run; the jobs themselves take their point from the
# same function at parse time (params), so adding a replicate does not re-run existing runs.
rule design:
    output:
        table=f"{R}/design.csv",
        table_m=m(f"{R}/design.csv"),
    params:
        variety=config["variety"],
        design=config["design"],
    log:
        f"{R}/logs/design.log",
    benchmark:
        f"{R}/benchmarks/design.tsv"
    resources:
        **res("design"),
    script:
        "../scripts/write_design.py"
