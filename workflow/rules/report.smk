# Stage 7: the paper's figures from this run's data, and a self-contained HTML report.

PAPER = "data/paper"
# Paper figure numbers of each figure file (the report's captions use them).
FIGURES = {
    "verification_acrylic_box": "11",
    "verification_aluminium_cylinder": "12",
    "rotational_ke_vs_static_friction": "13",
    "rotational_ke_vs_rolling_friction": "14",
    "angle_vs_factors": "15",
    "bottom_contacts_vs_static_friction": "16",
    "bottom_contacts_vs_rolling_friction": "17",
    "response_surfaces": "18",
    "profile_fit": "",
    "loop_residuals": "",
    "calibration_path": "",
    "heaps": "",
}


rule figure_calibration:
    input:
        calibration=f"{R}/calibration.json",
        roots=f"{R}/roots.json",
        fits=expand(f"{R}/fit/{{container_name}}.json", container_name=CONTAINERS),
        round_fits=calibration_round_fits,
    output:
        figure=f"{R}/figures/calibration_path.png",
        figure_m=m(f"{R}/figures/calibration_path.png"),
    params:
        containers=CONTAINERS,
        design_box=DESIGN_BOUNDS,
        admissible_x1_max=config["analysis"]["admissible_static_friction_max"],
    log:
        f"{R}/logs/figures/calibration_path.log",
    benchmark:
        f"{R}/benchmarks/figures/calibration_path.tsv"
    resources:
        **res("figures"),
    script:
        "../scripts/plot_calibration_path.py"


rule figure_verification:
    input:
        summary=f"{R}/verification.csv",
        runs=f"{R}/verification_runs.csv",
        measured=MEASURED,
        paper=f"{PAPER}/verification.csv",
    output:
        figure=f"{R}/figures/verification_{{container_name}}.png",
        figure_m=m(f"{R}/figures/verification_{{container_name}}.png"),
    params:
        response=config["analysis"]["response"],
        design_box=DESIGN_BOUNDS,
    log:
        f"{R}/logs/figures/verification_{{container_name}}.log",
    benchmark:
        f"{R}/benchmarks/figures/verification_{{container_name}}.tsv"
    resources:
        **res("figures"),
    script:
        "../scripts/plot_verification.py"


rule figure_timeseries:
    input:
        results=lambda wc: run_files("runs", "result.h5", figure_runs(wc.factor)),
    output:
        figure=f"{R}/figures/{{quantity}}_vs_{{factor}}.png",
        figure_m=m(f"{R}/figures/{{quantity}}_vs_{{factor}}.png"),
    wildcard_constraints:
        quantity="rotational_ke|bottom_contacts",
        factor="static_friction|rolling_friction",
    params:
        runs=lambda wc: figure_runs(wc.factor),
        containers=CONTAINERS,
        bottom_wall=config["figures"]["bottom_wall"],
    log:
        f"{R}/logs/figures/{{quantity}}_vs_{{factor}}.log",
    benchmark:
        f"{R}/benchmarks/figures/{{quantity}}_vs_{{factor}}.tsv"
    resources:
        **res("figures"),
    script:
        "../scripts/plot_timeseries.py"


# The final heap of one run per container, at true scale (the design point Figs. 13-17 hold fixed).
rule figure_heaps:
    input:
        results=lambda wc: run_files("runs", "result.h5", heap_runs()),
    output:
        figure=f"{R}/figures/heaps.png",
        figure_m=m(f"{R}/figures/heaps.png"),
    params:
        runs=lambda wc: heap_runs(),
    log:
        f"{R}/logs/figures/heaps.log",
    benchmark:
        f"{R}/benchmarks/figures/heaps.tsv"
    resources:
        **res("figures"),
    script:
        "../scripts/plot_heaps.py"


rule figure_angle_factors:
    input:
        runs=f"{R}/runs.csv",
        paper_table4=f"{PAPER}/table4_simulated_angles.csv",
    output:
        figure=f"{R}/figures/angle_vs_factors.png",
        figure_m=m(f"{R}/figures/angle_vs_factors.png"),
    params:
        containers=CONTAINERS,
        response=config["analysis"]["response"],
    log:
        f"{R}/logs/figures/angle_vs_factors.log",
    benchmark:
        f"{R}/benchmarks/figures/angle_vs_factors.tsv"
    resources:
        **res("figures"),
    script:
        "../scripts/plot_angle_factors.py"


rule figure_response_surfaces:
    input:
        fits=expand(f"{R}/fit/{{container_name}}.json", container_name=CONTAINERS),
        roots=f"{R}/roots.json",
        paper_equations=f"{PAPER}/equations_6_7.csv",
    output:
        figure=f"{R}/figures/response_surfaces.png",
        figure_m=m(f"{R}/figures/response_surfaces.png"),
    params:
        containers=CONTAINERS,
        design_box=DESIGN_BOUNDS,
    log:
        f"{R}/logs/figures/response_surfaces.log",
    benchmark:
        f"{R}/benchmarks/figures/response_surfaces.tsv"
    resources:
        **res("figures"),
    script:
        "../scripts/plot_response_surfaces.py"


rule figure_profile:
    input:
        measurement=f"{R}/runs/{profile_run()['run_id']}/measurement.json",
    output:
        figure=f"{R}/figures/profile_fit.png",
        figure_m=m(f"{R}/figures/profile_fit.png"),
    params:
        run_id=profile_run()["run_id"],
    log:
        f"{R}/logs/figures/profile_fit.log",
    benchmark:
        f"{R}/benchmarks/figures/profile_fit.tsv"
    resources:
        **res("figures"),
    script:
        "../scripts/plot_profile_fit.py"


# Images are embedded as data: URIs, the style sheet inlined: the page fetches nothing.
rule report:
    input:
        figures=[f"{R}/figures/{name}.png" for name in FIGURES],
        template="report/template.html",
        style="report/style.css",
        runs=f"{R}/runs.csv",
        fits=expand(f"{R}/fit/{{container_name}}.json", container_name=CONTAINERS),
        roots=f"{R}/roots.json",
        verification=f"{R}/verification.csv",
        calibration=f"{R}/calibration.json",
        discrepancy=f"{R}/loop/discrepancy.json",
        loop_root=f"{R}/loop/root.json",
        loop_table=f"{R}/loop/before_after.csv",
        loop_summary=f"{R}/loop/summary.json",
        ledger=f"{R}/ledger.csv",
        fill=f"{R}/checks/fill_height.json",
        measured=MEASURED,
        paper_table2=f"{PAPER}/table2_measured_angles.csv",
        paper_table4=f"{PAPER}/table4_simulated_angles.csv",
        paper_table5=f"{PAPER}/table5_anova.csv",
        paper_equations=f"{PAPER}/equations_6_7.csv",
        paper_roots=f"{PAPER}/root_groups.csv",
        paper_verification=f"{PAPER}/verification.csv",
        engine=ancient(ENGINE),
        **synthetic_proof_inputs(),
    output:
        html=f"{R}/report/index.html",
        html_m=m(f"{R}/report/index.html"),
    params:
        engine_sha256=engine_sha256,
        figure_numbers=FIGURES,
        containers=CONTAINERS,
        response=config["analysis"]["response"],
        variety=config["variety"],
        benchmarks=f"{R}/benchmarks",
        config=config,
    log:
        f"{R}/logs/report.log",
    benchmark:
        f"{R}/benchmarks/report.tsv"
    resources:
        **res("report"),
    script:
        "../scripts/render_report.py"
