"""The workflow's Python library: run ids and seeds (design_points, loop_points, refine_points),
the loop's decisions (recalibration, recalibration_chain, effect_strengths), manifests and atomic
writes (provenance), the experiment registry (experiments, experiment_history, run_history), the
synthetic proof's statistics (proof_statistics), and the report's and figures' parts
(html_tables, report_page, report_calibration, report_loop, report_synthetic, figure_style).

The rules' scripts (workflow/scripts/*.py) and rules/common.smk import it with workflow/scripts
on sys.path, as `from repose_workflow.provenance import Job`; its tests are tests/python."""
