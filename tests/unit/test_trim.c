/*
** test_trim.c: hover trim of the Bo105 at 2200 kg, ISA sea level, against
** the published-data sanity estimates of helicopter-data.md.
*/
#include "check.h"
#include "heli.h"
#include "trim.h"

#include <stdio.h>

int main(void)
{
    static struct vehicle v;
    char err[512];
    if (vehicle_load(&v, "lut/vehicles/bo105.txt", err, sizeof err) != 0) {
        CHECK(0, "load bo105: %s", err);
        return CHECK_DONE();
    }
    heli h;
    CHECK(heli_init(&h, &v, err, sizeof err) == 0, "heli_init");
    trim_setup s = { .kind = TRIM_HOVER, .height = 500 };
    trim_result r;
    int rc = heli_trim(&h, &s, &r, err, sizeof err);
    if (!CHECK(rc == 0, "hover trim converges: %s", rc ? err : "ok")) return CHECK_DONE();
    double w = v.mass * h.env.g;
    printf("# collective %.2f %% lon %.2f lat %.2f ped %.2f, theta75 %.3f deg, thrust %.1f N, power %.1f kW, "
           "tail thrust %.1f N, beta0 %.3f deg, theta %.3f phi %.3f deg, %ld iterations, %ld evals\n",
           r.controls[0], r.controls[1], r.controls[2], r.controls[3], r.theta75 * 57.2958,
           r.thrust, r.power / 1000, r.tail_thrust, r.beta0 * 57.2958, r.y[RB_THETA] * 57.2958,
           r.y[RB_PHI] * 57.2958, r.iterations, r.evaluations);
    CHECK_NEAR(r.thrust / w, 1.0, 0.01, "rotor thrust equals weight within 1 %% (%.1f N vs %.1f N)", r.thrust, w);
    CHECK_NEAR(r.theta75 * 57.29578, 8.5, 2.0, "collective at 0.75R within 2 deg of 8.5 deg (%.2f)", r.theta75 * 57.29578);
    CHECK_NEAR(r.power / 320e3, 1.0, 0.2, "main rotor power within 20 %% of 320 kW (%.1f kW)", r.power / 1e3);
    return CHECK_DONE();
}
