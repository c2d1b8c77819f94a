#!/bin/bash
# Alternating native runs: 71c1389 vs main, kernel fill (2000 steps) and the bed (2000 steps), CPU time.
export OMP_WAIT_POLICY=passive
for r in 1 2 3 4 5 6 7; do
  for p in old new; do
    bin=/work/baseline/repose-71c1389; [ $p = new ] && bin=/work/baseline/repose-main
    for c in prof bed; do
      f=prof_$p.json; [ $c = bed ] && f=${p}_constant_torque.json
      /usr/bin/time -f "%U %S" -o t.txt $bin bench $f --threads 1 > o.txt
      echo "$c $p $r $(cat t.txt) $(grep sphere_steps_per_s o.txt)"
    done
  done
done
