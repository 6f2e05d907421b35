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
# The encounters: runs of samples inside Johnson's region (column in_vrs),
# gaps under 5 s merged (a descent can pass below the band's exit and back).
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
    function report() { n++; printf "VRS encounter %d: %.1f s to %.1f s, descent up to %.0f ft/min\n", n, start, last, -worst }
    $col["in_vrs"] == 1 {
        if (!open) { open = 1; start = $1; worst = 0 }
        last = $1
        if ($col["vs_fpm"] < worst) worst = $col["vs_fpm"]
    }
    open && $col["in_vrs"] != 1 && $1 - last >= 5 { report(); open = 0 }
    open && $col["vs_fpm"] < worst { worst = $col["vs_fpm"] }
    END { if (open) report() }' "$B/vrs_flight.csv"
