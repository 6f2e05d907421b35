/*
** inflow.c: dynamic mean inflow on Johnson's VRS model (see inflow.h).
*/
#include "inflow.h"
#include "vrs.h"

#include <math.h>

/* Below this vh [m/s] the rotor carries no thrust to speak of: nu_ss = 0. */
#define INFLOW_VH_MIN 1e-3
/* Normalised speeds beyond this are momentum theory far from the VRS region;
** capping keeps the model's look-up inside its table. */
#define INFLOW_XZ_MAX 20.0

void inflow_default(inflow_params *p)
{
    p->kappa = 1.0;
    p->f = 1.0;
    p->tau_factor = 0.7;
    p->tau_unit = 2 * M_PI;
    p->ct_min = 1e-3;
}

void inflow_eval(const inflow_params *p, double thrust, double rho, double radius,
                 double omega, const double vel_h[3], inflow_out *out)
{
    double area = M_PI * radius * radius, tip = omega * radius;
    double vh = sqrt(fabs(thrust) / (2 * rho * area));
    double sign = thrust >= 0 ? 1.0 : -1.0;
    double edge = hypot(vel_h[0], vel_h[1]), climb = -sign * vel_h[2];
    out->vh = vh;
    out->x = out->z = 0;
    out->nu_ss = 0;
    if (vh > INFLOW_VH_MIN) {
        double x = edge / vh, z = climb / vh, v;
        if (x > INFLOW_XZ_MAX || fabs(z) > INFLOW_XZ_MAX) {
            /* Far outside the model's range: its own momentum limits. */
            v = p->kappa * (z >= 0 || x > VRS_XC ? vrs_momentum_climb(x, z)
                                                 : vrs_momentum_windmill(x, z));
        } else {
            v = vrs_inflow(x, z, p->kappa, p->f);
        }
        out->x = x;
        out->z = z;
        out->nu_ss = sign * vh * v;
    }
    double ct = tip > 0 ? fabs(thrust) / (rho * area * tip * tip) : 0;
    if (ct < p->ct_min) ct = p->ct_min;
    double om = omega > 1e-3 ? omega : 1e-3;
    out->tau = p->tau_factor / sqrt(ct / 2) * p->tau_unit / om;
}
