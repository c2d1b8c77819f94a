# The loop stopped after its first recalibration round (the session ran out of time for more).
loop:
  rounds: 1
