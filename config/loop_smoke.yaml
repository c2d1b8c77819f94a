# The loop test (tests/workflow/test_loop.sh), merged over config/smoke.yaml: enough replicates
# that the residual's variances have a few degrees of freedom (with 2 a side, an sd has one and
# the chi-square test is badly anti-conservative).
verify:
  replicates: 3
loop:
  pairs: 2
  after_replicates: 3
