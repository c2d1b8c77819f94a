# The paper's design (Shi et al. 2021, Table 3): 3 x 3 levels, five replicates, two containers.
# The default configuration; `bash scripts/reproduce.sh` runs it.
variety: longdan5
varieties_dir: data/varieties
materials: data/materials.json
containers_dir: data/containers
results: results
engine: build/repose
synthetic_proof: ""    # proof.json of rule synthetic_proof (scripts/prove-loop.sh) for the report to show; "": none

design:
  static_friction: [0.1, 0.3, 0.5]
  rolling_friction: [0.01, 0.05, 0.09]
  replicates: 5
  containers: [acrylic_box, aluminium_cylinder]

prepare:
  # repose prepare --set overrides, per container or for "all"; the paper runs the containers as
  # defined in data/containers.
  set: {}

simulation:
  threads: 1            # per simulation; Snakemake runs --cores of them side by side

analysis:
  response: angle       # the paper's slice angle (Table 4); averaged_angle (box: across the width; cylinder: the cone angle) the averaged alternative
  admissible_static_friction_max: 0.5   # paper §3.1: "static friction of corn is generally < 0.5"
  calibration_draws: 2000  # parametric bootstrap draws of the bounded two-angle calibration's test

refine:
  # Sequential refinement (docs/analysis.md): when the root lies outside the design box, no
  # admissible root exists, or its verification misses a measured mean by more than tolerance_u
  # combined uncertainties, rounds of local levels x levels grids about the best admissible point
  # follow, each fitted alone and solved inside its window, until the point verifies or a bound
  # of the admissible region (mu_r >= 0, mu_s <= 0.5) blocks it.
  rounds: 3
  half_width: {static_friction: 0.1, rolling_friction: 0.02}   # round 1's window about its centre
  levels: 3             # per factor
  replicates: 2         # per grid point and container
  static_friction_min: 0.02   # the lowest mu_s a window reaches
  tolerance_u: 2        # verified: |simulated - measured| <= 2 combined uncertainties

verify:
  replicates: 5

loop:
  # Closing the loop (docs/discrepancy.md). Sensitivity runs are made only when the data can
  # reject the calibrated model: more measured observables than the two the calibration solves
  # for, or, with only the two angles (Longdan No. 5), a calibration that did not verify and that
  # a bound of the admissible region holds. Otherwise the outcome is "untestable".
  alpha: 0.05
  pairs: 3              # common-seed pairs per container (the first verification replicates)
  after_replicates: 5   # runs per container of the recalibrated model, each round
  rounds: 3             # recalibration rounds at most: round 1 adds the effect, each later one
                        # is one more step from the last round's runs, or half of it when those
                        # fitted worse than the last kept (ends early when within noise)
  # Where the sensitivities to mu_s and mu_r come from: "surfaces", the gradients at the root of
  # quadratic surfaces fitted over the design runs to every measured observable (no runs, and
  # far less noise than a few pairs); "runs", common-seed finite differences at the root.
  calibration_sensitivity: surfaces
  # The gate's refit of mu_s, mu_r at the root (docs/discrepancy.md): "linear", one linear step
  # about the root; "surfaces", nonlinear on the fitted surfaces inside the design's range (a
  # root far from the best point then no longer overstates chi^2). "surfaces" is not the default:
  # studies/surfaces-refit judged it on fresh draws.
  base_refit: linear
  # Where a recalibration round's step may take mu_s, mu_r: "design", inside the design's range,
  # the step refitted with the bounds it meets held (repose discrepancy --step-box); "none",
  # anywhere. The mu_s, mu_r sensitivities are gradients of surfaces fitted over the design
  # runs, so beyond them the step and the next round's gradients are extrapolations
  # (studies/power-step-box).
  step_box: design
  # Which eligible candidate is chosen (docs/discrepancy.md, decision rule): "in_box", the one
  # whose augmented fit held in the design box (step_box: design) is closest; "unbounded", the
  # lowest AIC of the unbounded fits. An unbounded fit can gain its AIC by taking mu_s, mu_r
  # where the surfaces are extrapolated (studies/power-choice-in-box).
  choice: in_box
  steps:                # steps of the calibration parameters: the unit the sensitivities are
    static_friction: 0.1  # reported in, and for "runs" the finite-difference steps, large enough
    rolling_friction: 0.02  # to stand out of the replicate noise (~2-3 deg a run at full scale)
  candidates:           # effect and plausible step of its theta (repose prepare --effect); a
                        # list, so that a config merged over this one replaces it whole. An
                        # optional limit: the largest |theta| a recalibration moves to.
    # size_std: beyond 0.3 the engine's 3-sd truncation reaches kernels a tenth of their size,
    # and the smallest kernel sets the time step (cost x10 and more).
    - {effect: size_std, step: 0.1, limit: 0.3}    # relative sd of the kernel size
    - {effect: wall_static_friction, step: 0.5}    # kernel-wall mu_s x 1.5
    - {effect: wall_rolling_friction, step: 1.0}   # kernel-wall mu_r x 2
    - {effect: cohesion, step: 20000.0}            # J/m^3 linear cohesion (~0.3 kernel weight)
    - {effect: rolling_model_epsd, step: 1}        # EPSD (type C) instead of constant torque
    - {effect: aspect_scale, step: 0.2}            # kernels 20 % more elongated
    - {effect: stiffness_scale, step: 1}           # G x 10: a numerical effect, not a cause

figures:
  bottom_wall: floor   # the bottom plate, as repose prepare names it (engine/setup/src/scenario)
  fixed_static_friction: 0.3     # the paper's Figs 14 and 17
  fixed_rolling_friction: 0.05   # the paper's Figs 13 and 16
  profile_run: ""

resources:
  simulate: {mem_mb: 2000, runtime: 240}
  default: {mem_mb: 1000, runtime: 20}
