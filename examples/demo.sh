#!/usr/bin/env bash
# examples/demo.sh BUILD_DIR: the hfdm demo (`make demo`).
#
# Imports a recorder export of a helicopter descent into vortex ring state
# (examples/vrs_descent.csv, written by examples/gen_vrs_descent.py) into
# BUILD_DIR/demo/vrs.db with the sqlite3 shell, then prints, with one query,
# the samples inside Johnson's VRS region and their margin in ft/min. The
# query does what a flight data analyst would: converts the recorder's units,
# computes the air density from pressure altitude and OAT, the hover induced
# velocity vh from the gross weight, and scales the boundary by vh.
#
# HFDM_SQLITE3 may name another sqlite3 command (the tests use it to preload
# the sanitizer runtime).
set -euo pipefail
B=${1:-build}
cd "$(dirname "$0")/.."
sqlite3=${HFDM_SQLITE3:-sqlite3}
db=$B/demo/vrs.db

if [ ! -e "$B/hfdm.so" ]; then
    echo "demo.sh: no extension at $B/hfdm.so (run make first)" >&2
    exit 1
fi
mkdir -p "$B/demo"
rm -f "$db"

# The recorder's columns, typed, so that .import stores numbers.
$sqlite3 -batch "$db" <<'SQL'
CREATE TABLE flight(
    time_s          INTEGER PRIMARY KEY,
    ias_kt          REAL,     -- indicated airspeed
    vs_fpm          INTEGER,  -- vertical speed, positive up
    pressure_alt_ft INTEGER,
    oat_c           REAL,     -- outside air temperature
    gross_weight_lb INTEGER
);
.import --csv --skip 1 examples/vrs_descent.csv flight
SQL

echo "Samples of $(basename examples/vrs_descent.csv) inside vortex ring state"
echo "(vh: hover induced velocity; margin: distance to the VRS boundary, negative inside)"
$sqlite3 -batch -cmd ".load $B/hfdm" -cmd ".headers on" -cmd ".mode column" "$db" <<'SQL'
WITH air AS (
    SELECT *, isa_density(convert_unit(pressure_alt_ft, 'ft', 'm'), oat_c) AS rho
    FROM flight
), speeds AS (
    SELECT time_s, ias_kt, vs_fpm, pressure_alt_ft,
           -- horizontal air-relative speed: true airspeed, in the unit of vs
           convert_unit(ias_kt * sqrt(isa_density(0) / rho), 'kt', 'ft/min') AS vx_fpm,
           -- vh with thrust = weight; Bo105 rotor radius 4.91 m
           convert_unit(hover_induced_velocity(
                            convert_unit(gross_weight_lb, 'lb', 'kg') * 9.80665, rho, 4.91),
                        'm/s', 'ft/min') AS vh_fpm
    FROM air
)
SELECT time_s, ias_kt, vs_fpm, pressure_alt_ft AS alt_ft,
       CAST(round(vh_fpm) AS INTEGER) AS vh_fpm,
       CAST(round(vrs_margin(vx_fpm, vs_fpm, vh_fpm)) AS INTEGER) AS margin_fpm
FROM speeds
WHERE in_vrs(vx_fpm, vs_fpm, vh_fpm)
ORDER BY time_s;
SQL
