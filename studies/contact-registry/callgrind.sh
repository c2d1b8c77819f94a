#!/bin/bash
# Instruction counts (callgrind), one thread, 1960-sphere bed, 600 steps: 71c1389 (before the
# registry) against main, both built without -march=native (valgrind lacks AVX-512).
set -e
cd /work/main
cmake -S . -B build-cg -DCMAKE_BUILD_TYPE=Release -DREPOSE_NATIVE=OFF -DREPOSE_TESTS=OFF -DCMAKE_CXX_COMPILER_LAUNCHER=ccache > /dev/null
cmake --build build-cg -j2 --target repose > build-cg.log 2>&1
cp build-cg/repose /work/baseline/repose-main-generic
cd /work/bench
python3=/usr/bin/python3
$python3 - <<'PY'
import json
b=json.load(open('cg_new_cdt.json')); b['contact']={'rolling':'epsd2'}; json.dump(b,open('cg_new_epsd2.json','w'))
PY
for m in constant_torque cdt epsd epsd2; do
  for p in old new; do
    [ $m = epsd2 ] && [ $p = old ] && continue
    bin=/work/baseline/repose-71c1389-generic; [ $p = new ] && bin=/work/baseline/repose-main-generic
    valgrind --tool=callgrind --callgrind-out-file=cgf.$p.$m.out $bin bench cg_${p}_$m.json --threads 1 > cgf.$p.$m.txt 2> cgf.$p.$m.err
    total=$(grep -o 'Collected : [0-9]*' cgf.$p.$m.err | grep -o '[0-9]*')
    kernel=$(callgrind_annotate cgf.$p.$m.out | grep -E "compute_forces\(\) \[clone|contact_pass<|ContactLaw::evaluate" | awk '{gsub(",","",$1); s+=$1} END {print s}')
    build=$(callgrind_annotate cgf.$p.$m.out | grep -E "NeighborList::build" | awk '{gsub(",","",$1); s+=$1} END {print s}')
    echo "$m $p total $total contact_kernel $kernel neighbor_build $build $(grep position_sum cgf.$p.$m.txt)"
  done
done
# The multi-sphere kernel fill in the lifting cylinder (studies/engine-speed, 2000 steps).
for p in old new; do
  bin=/work/baseline/repose-71c1389-generic; [ $p = new ] && bin=/work/baseline/repose-main-generic
  valgrind --tool=callgrind --callgrind-out-file=cgf.$p.prof.out $bin bench prof_$p.json --threads 1 > cgf.$p.prof.txt 2> cgf.$p.prof.err
  total=$(grep -o 'Collected : [0-9]*' cgf.$p.prof.err | grep -o '[0-9]*')
  kernel=$(callgrind_annotate cgf.$p.prof.out | grep -E "compute_forces\(\) \[clone|contact_pass<|ContactLaw::evaluate" | awk '{gsub(",","",$1); s+=$1} END {print s}')
  echo "kernel-fill $p total $total contact_kernel $kernel $(grep position_sum cgf.$p.prof.txt)"
done
