/*
** pilot.c: attitude-hold pilot (see pilot.h).
*/
#include "pilot.h"
#include "rigidbody.h"

#include <math.h>
#include <string.h>

#define DEG (M_PI / 180)

void pilot_default(pilot_params *p, const double trim[4])
{
    memcpy(p->trim, trim, sizeof p->trim);
    p->k_theta = 150; p->k_q = 60; p->i_theta = 60;
    p->k_phi = 60; p->k_p = 20; p->i_phi = 30;
    p->k_psi = 40; p->k_r = 40; p->i_psi = 10;
    p->limit = 100;
}

static double clamp(double v, double lim)
{
    return v > lim ? lim : v < -lim ? -lim : v;
}

void pilot_controls(const pilot_params *p, const double *y, const double *integ,
                    const double sched[4], double out[4], double *dinteg)
{
    double e[3] = { y[RB_THETA] - sched[1] * DEG, y[RB_PHI] - sched[2] * DEG,
                    remainder(y[RB_PSI] - sched[3] * DEG, 2 * M_PI) };
    out[0] = sched[0];
    out[1] = clamp(p->trim[1] + p->k_theta * e[0] + p->i_theta * integ[0] + p->k_q * y[RB_Q], p->limit);
    out[2] = clamp(p->trim[2] - p->k_phi * e[1] - p->i_phi * integ[1] - p->k_p * y[RB_P], p->limit);
    out[3] = clamp(p->trim[3] - p->k_psi * e[2] - p->i_psi * integ[2] - p->k_r * y[RB_R], p->limit);
    if (dinteg) for (int i = 0; i < 3; i++) dinteg[i] = e[i];
}
