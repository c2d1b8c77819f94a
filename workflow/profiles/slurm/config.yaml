# SLURM profile (Snakemake 7's built-in executor): every job an sbatch job, sized by the rule's
# resources (mem_mb, runtime in minutes; config "resources") and threads (cpus-per-task).
#   snakemake --profile workflow/profiles/slurm \
#     --default-resources slurm_account=<account> slurm_partition=<partition>
# Run it from a login node, in a checkout on a file system the compute nodes share, after
# building the engine there (bash scripts/reproduce.sh --build-only). Run end to end on a
# one-node SLURM cluster (studies/slurm-smoke), not yet on a multi-node one.
slurm: true
jobs: 100                 # at most this many jobs queued or running at once
latency-wait: 60          # shared file systems show outputs late
rerun-incomplete: true
keep-going: true          # one failed simulation does not stop the others
show-failed-logs: true
max-jobs-per-second: 5
max-status-checks-per-second: 1
default-resources:
  - mem_mb=1000
  - runtime=20
