# The paper's design (Shi et al. 2021, Table 3): 3 x 3 levels, five replicates, two containers.
# The default configuration; `bash scripts/reproduce.sh` runs it.
variety: longdan5
varieties_dir: data/varieties
materials: data/materials.json
containers_dir: data/containers
results: results
engine: build/repose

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

verify:
  replicates: 5

figures:
  bottom_wall: floor   # the bottom plate, as repose prepare names it (engine/src/scenario)
  fixed_static_friction: 0.3     # the paper's Figs 14 and 17
  fixed_rolling_friction: 0.05   # the paper's Figs 13 and 16
  profile_run: ""

resources:
  simulate: {mem_mb: 2000, runtime: 240}
  default: {mem_mb: 1000, runtime: 20}
