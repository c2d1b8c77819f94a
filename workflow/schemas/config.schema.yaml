$schema: "http://json-schema.org/draft-07/schema#"
description: >
  Configuration of the repose workflow (config/paper.yaml is the default; config/smoke.yaml
  overrides it for the smoke test). Unknown keys are errors: a misspelt key would otherwise
  silently keep its default. Numbers must be finite: workflow/rules/common.smk
  validates with a "number" type that excludes NaN and inf (YAML .nan, .inf), which plain
  JSON Schema cannot express. Names are matched whole: "$" in a pattern would admit a trailing
  newline, so each name pattern also refuses any newline.
type: object
additionalProperties: false
required: [variety, varieties_dir, materials, containers_dir, results, engine, design, prepare,
           simulation, analysis, verify, refine, loop, figures, resources]
properties:
  variety: {type: string, pattern: "^(?![\\s\\S]*[\\n\\r])[A-Za-z0-9_][A-Za-z0-9_.-]*$",
            description: "folder name under varieties_dir: letters, digits, _ . -, not starting with a dot (so not '.' or '..'), no slash, no newline"}
  varieties_dir: {type: string}
  materials: {type: string}
  containers_dir: {type: string, description: "holds <container>.json, each with a measure block"}
  results: {type: string, description: "results land in <results>/<variety>/"}
  engine: {type: string, description: "the repose binary; tracked by content hash"}
  synthetic_proof: {type: string, description: "proof.json of rule synthetic_proof (made by scripts/prove-loop.sh) that the report shows with proof.png beside it; empty: none"}
  design:
    type: object
    additionalProperties: false
    required: [static_friction, rolling_friction, replicates, containers]
    properties:
      static_friction: {type: array, minItems: 3, uniqueItems: true,
                        items: {type: number, exclusiveMinimum: 0, maximum: 2}}
      rolling_friction: {type: array, minItems: 3, uniqueItems: true,
                         items: {type: number, minimum: 0, maximum: 1}}
      replicates: {type: integer, minimum: 1, maximum: 100}
      containers: {type: array, minItems: 2, maxItems: 2, uniqueItems: true,
                   items: {type: string, pattern: "^(?![\\s\\S]*[\\n\\r])[A-Za-z0-9_]+$"},
                   description: "exactly two: the calibration solves two equations"}
  prepare:
    type: object
    additionalProperties: false
    required: [set]
    properties:
      set:
        type: object
        description: "per container (or 'all'): list of path=value overrides for repose prepare --set"
        additionalProperties: {type: array, items: {type: string, pattern: "^[^=\\s]+=.+$"}}
  simulation:
    type: object
    additionalProperties: false
    required: [threads]
    properties:
      threads: {type: integer, minimum: 1, maximum: 256}
  analysis:
    type: object
    additionalProperties: false
    required: [response, admissible_static_friction_max, calibration_draws]
    properties:
      response: {type: string, enum: [angle, averaged_angle, cone_angle]}
      admissible_static_friction_max: {type: number, exclusiveMinimum: 0}
      calibration_draws: {type: integer, minimum: 0, maximum: 1000000}
  refine:
    type: object
    additionalProperties: false
    required: [rounds, half_width, levels, replicates, static_friction_min, tolerance_u]
    properties:
      rounds: {type: integer, minimum: 0, maximum: 10}
      half_width:
        type: object
        additionalProperties: false
        required: [static_friction, rolling_friction]
        properties:
          static_friction: {type: number, exclusiveMinimum: 0, maximum: 0.5}
          rolling_friction: {type: number, exclusiveMinimum: 0, maximum: 1}
      levels: {type: integer, minimum: 3, maximum: 7}
      replicates: {type: integer, minimum: 1, maximum: 20}
      static_friction_min: {type: number, exclusiveMinimum: 0, maximum: 0.5}
      tolerance_u: {type: number, exclusiveMinimum: 0}
  verify:
    type: object
    additionalProperties: false
    required: [replicates]
    properties:
      replicates: {type: integer, minimum: 1, maximum: 100}
  loop:
    type: object
    additionalProperties: false
    required: [alpha, pairs, after_replicates, rounds, calibration_sensitivity, base_refit, step_box, choice, steps, candidates]
    properties:
      alpha: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
      base_refit:
        enum: [linear, surfaces]
        description: "the gate's refit of mu_s, mu_r at the root: one linear step, or nonlinear on the fitted surfaces inside the design's range (needs calibration_sensitivity surfaces)"
      step_box:
        enum: [design, none]
        description: "where a recalibration step may take mu_s, mu_r: inside the design's range, where the surfaces that give its Jacobian were fitted, or anywhere (none)"
      choice:
        enum: [in_box, unbounded]
        description: "which eligible candidate is chosen: the one whose fit held in the design box is closest (needs step_box design), or the lowest AIC of the unbounded fits"
      calibration_sensitivity:
        enum: [surfaces, runs]
        description: "sensitivities to mu_s, mu_r: gradients of surfaces fitted over the design runs, or finite-difference runs at the root"
      pairs: {type: integer, minimum: 2, maximum: 100,
              description: "common-seed pairs per container; at most verify.replicates"}
      after_replicates: {type: integer, minimum: 2, maximum: 100}
      rounds: {type: integer, minimum: 1, maximum: 10,
               description: "recalibration rounds at most: round 1 adds the effect, each later one is a Gauss-Newton step from the runs of the one before, or half of the last step from the last kept point when those runs fitted worse"}
      steps:
        type: object
        additionalProperties: false
        required: [static_friction, rolling_friction]
        properties:
          static_friction: {type: number, exclusiveMinimum: 0}
          rolling_friction: {type: number, exclusiveMinimum: 0}
      candidates:
        type: array
        description: "candidate effects (repose prepare --effect NAME) with a plausible step of their parameter"
        items:
          type: object
          additionalProperties: false
          required: [effect, step]
          properties:
            # A name `repose effects` lists (checked against the engine before any job runs): the
            # engine's contact-model switches follow its registry, so they are not listed here.
            effect: {type: string, pattern: "^[a-z][a-z0-9_]*$"}
            step: {type: number, exclusiveMinimum: 0}
            limit: {type: number, exclusiveMinimum: 0,
                    description: "largest |theta| a recalibration moves to (clamped there, and the clamp recorded); without it only the engine's bounds hold"}
  synthetic:
    type: object
    description: "synthetic measured data with an undeclared effect (rules/synthetic.smk); optional"
    additionalProperties: false
    required: [cases, observables, noise]
    properties:
      cases:
        type: array
        items:
          type: object
          additionalProperties: false
          required: [name, effect, static_friction, rolling_friction, replicates]
          properties:
            name: {type: string, pattern: "^(?![\\s\\S]*[\\n\\r])[A-Za-z0-9_][A-Za-z0-9_.-]*$"}
            effect: {type: string, pattern: "^[a-z][a-z0-9_]*$",
                     description: "none, or a name `repose effects` lists"}
            theta: {type: number}
            static_friction: {type: number, minimum: 0}
            rolling_friction: {type: number, minimum: 0}
            replicates: {type: integer, minimum: 2, maximum: 100}
      observables:
        type: object
        description: "per container: the observables written to measured.csv"
        additionalProperties: {type: array, minItems: 1, items: {type: string}}
      noise:
        type: object
        description: "per observable: sd of the Gaussian measurement noise added, in its unit"
        additionalProperties: {type: number, minimum: 0}
      proof:
        type: object
        additionalProperties: false
        description: "rule synthetic_proof: what a case must reach"
        properties:
          held_out_ratio_max: {type: number, exclusiveMinimum: 0, maximum: 1,
                               description: "a hidden effect's case passes when held-out RMS error / sd after <= this x before (default 0.5, docs/discrepancy.md)"}
  figures:
    type: object
    additionalProperties: false
    required: [bottom_wall, fixed_static_friction, fixed_rolling_friction, profile_run]
    properties:
      bottom_wall: {type: string, description: "wall whose contacts Figures 16-17 plot"}
      fixed_static_friction: {type: number, description: "mu_s held while mu_r varies (Figs 14, 17)"}
      fixed_rolling_friction: {type: number, description: "mu_r held while mu_s varies (Figs 13, 16)"}
      profile_run: {type: string, description: "run id whose profile and flank fits are drawn; '' = the first cylinder run"}
  resources:
    type: object
    description: "per rule: mem_mb and runtime (minutes), used by --slurm"
    additionalProperties:
      type: object
      additionalProperties: false
      properties:
        mem_mb: {type: integer, minimum: 1}
        runtime: {type: integer, minimum: 1}
