#!/usr/bin/env bash
# examples/taxi_turn.sh [BUILD_DIR]: the paper's ground turn and dynamic
# rollover (Figs. 8-10) with the Bo105 on its skids at 30 % collective:
# a coordinated turn, an uncoordinated one that rolls over, and an abrupt
# uncoordinated one that rolls over within about 2 s, 12 s each,
# 8 Hz recorder CSV in BUILD_DIR/taxi_turn_{coordinated,rollover,abrupt}.csv, and
# the first hitting time of 30 deg roll after the control step (at 2 s).
# (The Bo105 cannot taxi on its skids without tipping onto the skid toes;
# the UH-60A file taxis on wheels: --vehicle lut/vehicles/uh60a.txt
# --taxi-speed 3 --coll 20.)
set -eu
cd "$(dirname "$0")/.."
B=${1:-build}
for case in coordinated rollover abrupt; do
    out=$B/taxi_turn_$case.csv
    "$B/hfdm-sim" --trim ground --coll 30 --schedule examples/taxi_turn_$case.sched \
        --duration 12 --rate 8 --out "$out"
    awk -F, -v name=$case 'NR > 1 { r = $10 < 0 ? -$10 : $10; if (r > max) max = r;
                                    if (r >= 30 && !hit) hit = $1 }
        END { printf "%-12s max roll %5.1f deg, heading change %5.1f deg, %s\n", name, max, $11,
              hit ? sprintf("30 deg roll %.2f s after the step", hit - 2) : "no rollover" }' "$out"
done
