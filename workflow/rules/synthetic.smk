# Synthetic "measured" data with an undeclared effect, to prove the loop
# (docs/discrepancy.md): each case of config "synthetic" runs the engine with a hidden effect at a
# known strength and known mu_s, mu_r, measures the heaps, adds measurement noise, and writes a
# new variety folder <results>/synthetic/varieties/<case>/ (the base variety's files and the
# made measured.csv; nothing in it declares the effect). What made the data goes to a sealed
# answer file, <results>/synthetic/answers/<case>.json, that no calibration rule reads.
# Target: `snakemake synthetic_data`; then calibrate a case as any variety:
#   --config varieties_dir=<results>/synthetic/varieties variety=<case>
SYNTHETIC_CASES = {c["name"]: c for c in config.get("synthetic", {}).get("cases", [])}
SYN_DIR = os.path.join(config["results"], "synthetic")


rule synthetic_data:
    input:
        measured=[f"{SYN_DIR}/varieties/{c}/measured.csv" for c in SYNTHETIC_CASES],
        answers=[f"{SYN_DIR}/answers/{c}.json" for c in SYNTHETIC_CASES],


# Everything written into the variety folder is made without knowing the effect: its params (which
# the manifests beside those files record) hold the case's name, the noise and the run ids only.
rule synthetic_variety:
    input:
        variety=VARIETY_FILES,
        measurements=lambda wc: run_files("synthetic", "measurement.json",
                                          synthetic_points(wc.case)),
    output:
        measured=f"{SYN_DIR}/varieties/{{case}}/measured.csv",
        measured_m=m(f"{SYN_DIR}/varieties/{{case}}/measured.csv"),
    params:
        case=lambda wc: wc.case,
        runs=lambda wc: [{k: p[k] for k in ("run_id", "container", "replicate")}
                         for p in synthetic_points(wc.case)],
        base_variety_dir=lambda wc, input: os.path.dirname(input.variety[0]),
        observables=lambda wc: config["synthetic"]["observables"],
        noise=lambda wc: config["synthetic"]["noise"],
    log:
        f"{R}/logs/synthetic/{{case}}.log",
    benchmark:
        f"{R}/benchmarks/synthetic/{{case}}.tsv"
    resources:
        **res("synthetic"),
    script:
        "../scripts/make_synthetic_variety.py"


rule synthetic_answer:
    input:
        measured=f"{SYN_DIR}/varieties/{{case}}/measured.csv",
    output:
        answer=f"{SYN_DIR}/answers/{{case}}.json",
        answer_m=m(f"{SYN_DIR}/answers/{{case}}.json"),
    params:
        case=lambda wc: SYNTHETIC_CASES[wc.case],
        runs=lambda wc: [p["run_id"] for p in synthetic_points(wc.case)],
        base_variety_dir=VARIETY_DIR,
        noise=lambda wc: config["synthetic"]["noise"],
    log:
        f"{R}/logs/synthetic/{{case}}.answer.log",
    benchmark:
        f"{R}/benchmarks/synthetic/{{case}}.answer.tsv"
    resources:
        **res("synthetic"),
    script:
        "../scripts/write_synthetic_answer.py"


# The proof: every case's loop summary (calibrate each case first, as above) against its answer.
# The only rule that reads the answers; nothing reads what it writes but the report, when the
# config names it (synthetic_proof). Defined only with cases: without, a rule able to write
# proof.json would judge no case, and a report that shows an existing proof would have Snakemake
# remake it empty (its inputs changed); with none the proof is a plain file to Snakemake.
if SYNTHETIC_CASES:

    rule synthetic_proof:
        input:
            answers=[f"{SYN_DIR}/answers/{c}.json" for c in SYNTHETIC_CASES],
            summaries=[os.path.join(config["results"], c, "loop", "summary.json")
                       for c in SYNTHETIC_CASES],
        output:
            proof=f"{SYN_DIR}/proof.json",
            proof_m=m(f"{SYN_DIR}/proof.json"),
            page=f"{SYN_DIR}/proof.html",
            page_m=m(f"{SYN_DIR}/proof.html"),
            figure=f"{SYN_DIR}/proof.png",
            figure_m=m(f"{SYN_DIR}/proof.png"),
        params:
            ratio_max=lambda wc: config["synthetic"].get("proof", {}).get("held_out_ratio_max", 0.5),
            alpha=config["loop"]["alpha"],
        log:
            f"{SYN_DIR}/logs/proof.log",
        benchmark:
            f"{SYN_DIR}/benchmarks/proof.tsv"
        resources:
            **res("synthetic"),
        script:
            "../scripts/write_synthetic_proof.py"

else:

    rule synthetic_proof:
        log:
            f"{SYN_DIR}/logs/proof.log",
        run:
            raise WorkflowError("rule synthetic_proof judges the cases of config 'synthetic.cases', "
                                "and the config has none: merge a synthetic config, e.g. "
                                "--configfile config/synthetic_paper.yaml")
