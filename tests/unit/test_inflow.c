/*
** test_inflow.c: the dynamic mean inflow (paper Eq. 13) on Johnson's model:
** momentum theory in hover and climb, the time constant, reversed thrust,
** and the VRS increment switched by f.
*/
#include "check.h"
#include "inflow.h"
#include "vrs.h"

#include <math.h>

int main(void)
{
    inflow_params p;
    inflow_default(&p);
    inflow_out o;
    const double T = 21575, rho = 1.225, R = 4.91, om = 44.4;
    const double vh = sqrt(T / (2 * rho * M_PI * R * R));
    double still[3] = { 0, 0, 0 };
    inflow_eval(&p, T, rho, R, om, still, &o);
    CHECK_NEAR(o.vh, vh, 1e-9, "vh = sqrt(T / (2 rho A))");
    CHECK_NEAR(o.nu_ss, vh, 1e-6 * vh, "hover: nu = vh");
    double ct = T / (rho * M_PI * R * R * pow(om * R, 2));
    CHECK_NEAR(o.tau, 0.7 / sqrt(ct / 2) * 2 * M_PI / om, 1e-9, "tau = 0.7 / sqrt(CT/2) revolutions (Eq. 13)");
    p.tau_unit = 1;
    inflow_eval(&p, T, rho, R, om, still, &o);
    CHECK_NEAR(o.tau * om, 0.7 / sqrt(ct / 2), 1e-9, "tau_unit 1: in radians of azimuth");
    p.tau_unit = 2 * M_PI;
    /* Climb at vh along the thrust (hub moving along -z_h). */
    double climb[3] = { 0, 0, -vh };
    inflow_eval(&p, T, rho, R, om, climb, &o);
    CHECK_NEAR(o.nu_ss / vh, -0.5 + sqrt(0.25 + 1), 1e-6, "climb at vh: momentum theory");
    /* Reversed thrust mirrors: descent for the reversed rotor is climb. */
    double down[3] = { 0, 0, vh };
    inflow_eval(&p, -T, rho, R, om, down, &o);
    CHECK_NEAR(o.nu_ss / vh, -(-0.5 + sqrt(1.25)), 1e-6, "reversed thrust: mirrored inflow");
    /* Edgewise flight at x = 1: momentum theory 0.7862. */
    double edge[3] = { vh, 0, 0 };
    inflow_eval(&p, T, rho, R, om, edge, &o);
    CHECK_NEAR(o.nu_ss / vh, 0.7862, 1e-3, "edgewise x = 1: v = 0.7862");
    /* Descent at 1 vh: inside the band; f scales the increment. */
    double desc[3] = { 0, 0, vh };
    inflow_eval(&p, T, rho, R, om, desc, &o);
    double with = o.nu_ss;
    p.f = 0;
    inflow_eval(&p, T, rho, R, om, desc, &o);
    CHECK(with > o.nu_ss + 0.1 * vh, "descent at vh: the VRS increment raises the inflow (%.3f vs %.3f vh)", with / vh, o.nu_ss / vh);
    CHECK_NEAR(with / vh, vrs_inflow(0, -1, 1, 1), 1e-9, "the model's own value at z = -1");
    inflow_eval(&p, 0, rho, R, om, desc, &o);
    CHECK(o.nu_ss == 0 && isfinite(o.tau), "no thrust: no inflow, a finite time constant");
    return CHECK_DONE();
}
