#!/usr/bin/env python3
"""make_vrs_flight.py: writes vrs_flight.csv, a scripted recorder export.

A demonstration input for hfdm-import and the VRS views, shaped like the
paper's simulated flight (its Figs. 5-7): a Bo105 at about 2200 kg takes off,
climbs to about 3000 ft MSL and enters vortex ring state three times from a
near-hover at altitude, recovering twice by forward speed and once sideways
(Vuichard), then lands. It is a scripted kinematic profile, NOT a simulation:
the speeds, rates and attitudes are set by hand to plausible values, nothing
here is computed from the flight model. Export in customary units (kt, ft,
ft/min, deg, %, degC, lb) at 2 Hz, with the usual artifacts: IAS blank below
20 kt (pitot unreliable), radio altitude blank above 2500 ft.

    python3 examples/data/make_vrs_flight.py > examples/data/vrs_flight.csv
"""
import math
import sys

DT = 0.5
ELEV = 1000.0  # ft, flat ground

# (end time s, ground speed kt at the end, vertical speed ft/min, torque %, track change deg/s);
# a float vertical speed is instead a height AGL [ft] to reach at the end
SEGMENTS = [
    (30, 0, 0, 20, 0),      # on ground, rotor running up
    (40, 0, 100, 75, 0),    # lift-off to a 5 ft hover
    (50, 0, 0, 75, 0),      # hover
    (80, 60, 1000, 85, 0),  # accelerating climb
    (170, 60, 1000, 80, 0.3),
    (200, 3, 0, 70, 0),     # slowing down to a near-hover at altitude
    (212, 3, -1500, 50, 0), # descent building up
    (225, 3, -2600, 45, 0), # VRS 1: the descent rate runs away
    (245, 35, -300, 80, 0), # recovery: forward cyclic
    (300, 40, 1000, 85, 0.5),
    (320, 3, 0, 70, 0),
    (332, 3, -1500, 50, 0),
    (345, 3, -2500, 45, 0), # VRS 2
    (360, 15, -400, 75, 0), # Vuichard recovery: sideways
    (400, 40, 900, 85, -0.4),
    (420, 3, 0, 70, 0),
    (432, 3, -1600, 50, 0),
    (445, 3, -2700, 45, 0), # VRS 3
    (465, 35, -300, 80, 0),
    (485, 45, -900, 60, 0), # approach (vertical speeds solved to reach the heights)
    (510, 45, 300.0, 55, 0),
    (540, 0, 5.0, 70, 0),   # to a 5 ft hover
    (552, 0, -200, 50, 0),  # touch-down
    (566, 0, 0, 15, 0),
]

HEADER = ["Time (s)", "Latitude (deg)", "Longitude (deg)", "Pressure Alt (ft)", "Radio Alt (ft)",
          "Ground Elevation (ft)", "IAS (kt)", "Ground Speed (kt)", "Vertical Speed (fpm)",
          "Pitch (deg)", "Roll (deg)", "Heading (deg)", "Roll Rate (deg/s)", "Pitch Rate (deg/s)",
          "Yaw Rate (deg/s)", "Nz (g)", "Collective (%)", "Long Cyclic (%)", "Lat Cyclic (%)",
          "Pedal (%)", "Nr (%)", "Torque (%)", "OAT (C)", "Gross Weight (lb)", "Weight On Skids"]


def main(out):
    out.write(",".join('"%s"' % h if "," in h else h for h in HEADER) + "\n")
    t, alt, gs, lat, lon, hdg, vs = 0.0, ELEV, 0.0, 47.2600, 11.3500, 90.0, 0.0
    mass_lb = 4850.0
    prev_pitch = prev_roll = 0.0
    start_gs, start_t = 0.0, 0.0
    on_ground = True
    for end, gs_end, vs_set, torque, turn in SEGMENTS:
        start_gs, start_t = gs, t
        vs_seg = vs_set
        if isinstance(vs_set, float):  # a height to reach
            vs_seg = ((ELEV + vs_set) - alt) / ((end - t) / 60.0)
        vs_start = vs
        while t < end - 1e-9:
            frac = (t + DT - start_t) / (end - start_t)
            gs_new = start_gs + (gs_end - start_gs) * frac
            accel = (gs_new - gs) / DT  # kt/s
            gs = gs_new
            ramp = min(1.0, (t + DT - start_t) / 5.0)  # 5 s to the new vertical speed
            vs = vs_start + (vs_seg - vs_start) * ramp
            alt += vs / 60.0 * DT
            if alt <= ELEV:
                alt, on_ground = ELEV, True
            elif alt > ELEV + 0.5:
                on_ground = False
            if on_ground:
                vs = 0.0
            hdg = (hdg + turn * DT) % 360.0
            sideways = 332 <= t < 360 and end == 360
            track = hdg + (90.0 if sideways else 0.0)
            dist_nm = gs * DT / 3600.0
            lat += dist_nm / 60.0 * math.cos(math.radians(track))
            lon += dist_nm / 60.0 * math.sin(math.radians(track)) / math.cos(math.radians(lat))
            pitch = 0.0 if on_ground else 4.0 - 0.12 * gs - 2.0 * accel + 0.3 * math.sin(t / 3.0)
            roll = 0.0 if on_ground else (12.0 if sideways else 0.8 * math.sin(t / 5.0) + turn * 8.0)
            nr = min(100.0, 100.0 * t / 20.0) if t < 20 else 100.0
            height = alt - ELEV
            ias = gs if gs >= 20 else None
            radalt = height if height <= 2500 else None
            oat = 20.0 - 1.98 * alt / 1000.0
            collective = 20.0 + 0.55 * torque if not on_ground else 5.0
            mass_lb -= 0.09 * DT
            row = [t + DT, "%.6f" % lat, "%.6f" % lon, "%.1f" % alt,
                   "" if radalt is None else "%.1f" % radalt, "%.0f" % ELEV,
                   "" if ias is None else "%.1f" % ias, "%.1f" % gs, "%.0f" % vs,
                   "%.2f" % pitch, "%.2f" % roll, "%.1f" % hdg,
                   "%.2f" % ((roll - prev_roll) / DT), "%.2f" % ((pitch - prev_pitch) / DT),
                   "%.2f" % turn, "%.3f" % (1.0 + 0.02 * math.sin(t)), "%.1f" % collective,
                   "%.1f" % (50 - pitch * 2), "%.1f" % (50 + roll), "%.1f" % (50 + 0.1 * torque),
                   "%.1f" % nr, "%.1f" % torque, "%.1f" % oat, "%.1f" % mass_lb,
                   "1" if on_ground else "0"]
            out.write(",".join(str(x) for x in row) + "\n")
            prev_pitch, prev_roll = pitch, roll
            t += DT


if __name__ == "__main__":
    main(sys.stdout)
