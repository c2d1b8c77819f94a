# Stage 2: one run file, one simulation and one measurement per run id, for the design
# (stage "runs"), the verification at the roots (stage "verify"), the loop's sensitivity runs
# (stage "loop") and the runs of the recalibrated model (stage "after") alike.


rule prepare:
    input:
        # Not ancient(): the check re-runs only when the variety, materials or engine change, and
        # then every run file must be remade anyway. (An ancient() output of a job that re-runs
        # also hides the params changes of the jobs below it from Snakemake 7.21's DAG update.)
        check=f"{R}/checks/variety.txt",
        variety=VARIETY_RUN_FILES,
        materials=config["materials"],
        container_config=lambda wc: container_file(run_container(wc)),
        # Time step, stiffness scale, rolling model: a change there must re-run the simulations.
        engine_defaults=ENGINE_DEFAULTS,
        engine=ancient(ENGINE),
        checkpoint=run_checkpoint,
        # A refinement run's point is read from its round's plan or solution, an after-run's
        # from its recalibration round's design.csv, when it is prepared: a remade file
        # re-prepares the run.
        point_source=point_source,
    output:
        run=f"{R}/{{stage}}/{{run_id}}/run.json",
        run_m=m(f"{R}/{{stage}}/{{run_id}}/run.json"),
    params:
        engine_simulation_sha256=engine_simulation_sha256,
        variety_dir=lambda wc, input: os.path.dirname(input.variety[0]),
        static_friction=lambda wc: point(wc)["static_friction"],
        rolling_friction=lambda wc: point(wc)["rolling_friction"],
        seed=lambda wc: point(wc)["seed"],
        effects=lambda wc: [e for e in point(wc).get("effects", "").split(";") if e],
        set=prepare_sets,
    log:
        f"{R}/logs/prepare/{{stage}}/{{run_id}}.log",
    benchmark:
        f"{R}/benchmarks/prepare/{{stage}}/{{run_id}}.tsv"
    resources:
        **res("prepare"),
    script:
        "../scripts/prepare_run.py"


# The engine writes result.h5 atomically and logs its progress (simulated time, steps/s, time
# left) to the job's log every few seconds: `tail -f results/<variety>/logs/simulate/...`.
rule simulate:
    input:
        run=f"{R}/{{stage}}/{{run_id}}/run.json",
        engine=ancient(ENGINE),
    output:
        result=f"{R}/{{stage}}/{{run_id}}/result.h5",
        result_m=m(f"{R}/{{stage}}/{{run_id}}/result.h5"),
    params:
        engine_simulation_sha256=engine_simulation_sha256,
    threads: config["simulation"]["threads"]
    log:
        f"{R}/logs/simulate/{{stage}}/{{run_id}}.log",
    benchmark:
        f"{R}/benchmarks/simulate/{{stage}}/{{run_id}}.tsv"
    resources:
        **res("simulate"),
    script:
        "../scripts/simulate_run.py"


rule measure:
    input:
        result=f"{R}/{{stage}}/{{run_id}}/result.h5",
        container_config=lambda wc: container_file(run_container(wc)),
        engine=ancient(ENGINE),
    output:
        measurement=f"{R}/{{stage}}/{{run_id}}/measurement.json",
        measurement_m=m(f"{R}/{{stage}}/{{run_id}}/measurement.json"),
    params:
        engine_measurement_sha256=engine_measurement_sha256,
        # A loop probe or a recalibrated model is a model the calibration never saw: a flank it
        # leaves flat is left out (docs/measurement.md, --partial). repose discrepancy accounts
        # for a probe's blank cell; a round with one is not judged, and so not kept.
        partial=lambda wc: wc.stage in ("loop", "after"),
    log:
        f"{R}/logs/measure/{{stage}}/{{run_id}}.log",
    benchmark:
        f"{R}/benchmarks/measure/{{stage}}/{{run_id}}.tsv"
    resources:
        **res("measure"),
    script:
        "../scripts/measure_run.py"
