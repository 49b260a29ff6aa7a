#!/bin/bash
cd /work/runs/s14
# wait for the learning runs to finish
while pgrep -f run3.sh > /dev/null; do sleep 5; done
for r in "A_1t swap1 binA" "B_1t swap1 binB" "A_2t swap2 binA" "B_2t swap2 binB" "B_1t_chunk1 swap1_chunk1 binB"; do
  set -- $r; ./benchAB.sh $1 /work/runs/s14/$2.yaml /work/runs/s14/$3 >> ab/results.txt 2>&1
done
echo ALLDONE >> ab/results.txt
