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


# The fill-height (volume) calibration's check: the variety's fill_calibration poured at its
# volume scales, its fill height against the target, and the scales that would reach it
# (docs/varieties.md, step 6). Its inputs are the variety's run files, so it is done again
# whenever the shapes, the kernel dimensions or the scales change.
rule fill_height:
    input:
        check=f"{R}/checks/variety.txt",
        variety=VARIETY_RUN_FILES,
        materials=config["materials"],
        container_config=lambda wc: container_file(fill_container()),
        engine_defaults=ENGINE_DEFAULTS,
        engine=ancient(ENGINE),
    output:
        fill=f"{R}/checks/fill_height.json",
        fill_m=m(f"{R}/checks/fill_height.json"),
    params:
        engine_simulation_sha256=engine_simulation_sha256,
        engine_measurement_sha256=engine_measurement_sha256,
        variety_dir=lambda wc, input: os.path.dirname(input.variety[0]),
        set=fill_sets,
        tolerance=0.02,
    log:
        f"{R}/logs/fill_height.log",
    benchmark:
        f"{R}/benchmarks/fill_height.tsv"
    resources:
        **res("fill_height"),
    script:
        "../scripts/fill_height.py"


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
