#!/usr/bin/python3
"""gen_vrs_descent.py: writes examples/vrs_descent.csv, the demo's flight.

    /usr/bin/python3 examples/gen_vrs_descent.py > examples/vrs_descent.csv

A recorder export (1 Hz, 201 s) of a Bo105 (2200 kg, rotor radius 4.91 m) on
a hot day (ISA + 10 degC) that flies into vortex ring state and out:

    t =   0- 40 s  approach at 80 kt, 500 ft/min down
    t =  40- 90 s  slowing down to 12 kt, descent 700 ft/min
    t =  90-138 s  steep low-speed descent at 4-8 kt; the sink rate builds
                   to about 2400 ft/min (VRS: vh is about 2200 ft/min here,
                   so the band at low speed spans roughly 1000-3300 ft/min)
    t = 138-180 s  recovery: the nose goes down, the helicopter flies
                   forward out of it (past about 21 kt the band has closed)
    t = 180-200 s  climb out at 65 kt

Columns, in the recorder's units and names: time_s, ias_kt, vs_fpm
(positive up), pressure_alt_ft, oat_c, gross_weight_lb.

Simplifications (this is a scripted kinematic profile, not a simulation; the
flights of the dynamic model come later): speed and vertical speed follow
key frames, linearly interpolated and smoothed by a 9 s moving average, plus
Gaussian recorder noise; the sink-rate build-up in VRS is scripted, not
computed; altitude is the integral of the vertical speed; OAT follows the
ISA lapse rate + 10 degC; fuel burns at 0.15 lb/s; the indicated airspeed is
taken as valid down to 0 kt (real pitot-static systems are not, below about
20 kt) and there is no wind. Deterministic: the noise has a fixed seed.
"""
import random
import sys

# (time s, indicated airspeed kt, vertical speed ft/min)
KEY_FRAMES = [
    (0, 80, -500), (40, 80, -500),
    (90, 12, -700), (100, 8, -900),
    (115, 5, -1600), (130, 4, -2300),
    (138, 8, -2400), (150, 25, -1800),
    (165, 45, -800), (180, 60, -200),
    (200, 65, 300),
]
DURATION_S = 200
START_ALT_FT = 4500.0
ISA_DEVIATION_C = 10.0
START_WEIGHT_LB = 4850.0  # 2200 kg
FUEL_FLOW_LB_S = 0.15
SMOOTH_S = 9


def interpolate(t, column):
    if t <= KEY_FRAMES[0][0]:
        return KEY_FRAMES[0][1 + column]
    for (t0, *a), (t1, *b) in zip(KEY_FRAMES, KEY_FRAMES[1:]):
        if t0 <= t <= t1:
            return a[column] + (b[column] - a[column]) * (t - t0) / (t1 - t0)
    return KEY_FRAMES[-1][1 + column]


def smoothed(column):
    half = SMOOTH_S // 2
    raw = [interpolate(t, column) for t in range(-half, DURATION_S + half + 1)]
    return [sum(raw[i:i + SMOOTH_S]) / SMOOTH_S for i in range(DURATION_S + 1)]


def main(out):
    rng = random.Random(105)
    ias, vs = smoothed(0), smoothed(1)
    alt = START_ALT_FT
    out.write("time_s,ias_kt,vs_fpm,pressure_alt_ft,oat_c,gross_weight_lb\n")
    for t in range(DURATION_S + 1):
        if t > 0:
            alt += (vs[t - 1] + vs[t]) / 2 / 60
        ias_kt = max(0.0, ias[t] + rng.gauss(0, 0.7))
        vs_fpm = vs[t] + rng.gauss(0, 40)
        oat_c = 15 - 1.98 * alt / 1000 + ISA_DEVIATION_C + rng.gauss(0, 0.1)
        weight = START_WEIGHT_LB - FUEL_FLOW_LB_S * t
        out.write("%d,%.1f,%.0f,%.0f,%.1f,%.0f\n"
                  % (t, ias_kt, vs_fpm, alt + rng.gauss(0, 3), oat_c, weight))


if __name__ == "__main__":
    main(sys.stdout)
