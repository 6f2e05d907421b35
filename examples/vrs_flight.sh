#!/usr/bin/env bash
# examples/vrs_flight.sh [BUILD_DIR]: the paper's simulated flight into the
# vortex ring state (Figs. 5-7), flown three times and recovered, written as
# recorder data (8 Hz CSV) to build/vrs_flight.csv. The Bo105 starts in a
# hover 900 m above ground at 150 m elevation; a speed- and attitude-hold
# pilot flies the speeds, banks and headings of examples/vrs_flight.sched
# while the collective is scheduled open loop (so each VRS entry develops).
# Columns vrs_x, vrs_z place each sample against Johnson's VRS region.
set -eu
cd "$(dirname "$0")/.."
B=${1:-build}
"$B/hfdm-sim" --pilot --schedule examples/vrs_flight.sched --height 900 --elevation 150 \
    --ref 33.7756,-84.3963 --duration 215 --rate 8 --out "$B/vrs_flight.csv"
echo "wrote $B/vrs_flight.csv ($(($(wc -l < "$B/vrs_flight.csv") - 1)) samples)"
