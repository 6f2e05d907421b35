/*
** test_rigidbody.c: the torque-free rigid body (full inertia tensor with
** Ixz) conserves its angular momentum in earth axes and its kinetic energy;
** a free fall follows g t^2 / 2; the direction cosines are orthonormal.
*/
#include "check.h"
#include "rigidbody.h"

#include <math.h>
#include <stdio.h>

static void derivs(const rigid_body *rb, const double *x, double *dx, double g)
{
    double m[3][3], f[3] = { 0, 0, 0 }, mo[3] = { 0, 0, 0 };
    euler_dcm(x[RB_PHI], x[RB_THETA], x[RB_PSI], m);
    rigid_body_derivs(rb, x, m, f, mo, g, dx);
}

static void rk4(const rigid_body *rb, double *x, double dt, double g)
{
    double k[4][RB_N], xt[RB_N];
    derivs(rb, x, k[0], g);
    for (int s = 0; s < 3; s++) {
        double f = s < 2 ? 0.5 : 1.0;
        for (int i = 0; i < RB_N; i++) xt[i] = x[i] + f * dt * k[s][i];
        derivs(rb, xt, k[s + 1], g);
    }
    for (int i = 0; i < RB_N; i++) x[i] += dt / 6 * (k[0][i] + 2 * k[1][i] + 2 * k[2][i] + k[3][i]);
}

/* Angular momentum in earth axes. */
static void h_earth(const rigid_body *rb, const double *x, double he[3], double *e)
{
    double hb[3], m[3][3];
    rigid_body_momentum(rb, x, hb, e);
    euler_dcm(x[RB_PHI], x[RB_THETA], x[RB_PSI], m);
    for (int i = 0; i < 3; i++) he[i] = m[0][i] * hb[0] + m[1][i] * hb[1] + m[2][i] * hb[2];
}

int main(void)
{
    rigid_body rb;
    CHECK(rigid_body_init(&rb, 2200, 1433, 4973, 4099, 660) == 0, "Bo105 inertia is positive definite");
    CHECK(rigid_body_init(&rb, 2200, 1433, 4973, 4099, 3000) != 0, "Ixz beyond sqrt(Ixx Izz) is refused");
    rigid_body_init(&rb, 2200, 1433, 4973, 4099, 660);
    /* The inverse really is one. */
    double worst = 0;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            double s = 0;
            for (int k = 0; k < 3; k++) s += rb.inertia[i][k] * rb.inv_inertia[k][j];
            worst = fmax(worst, fabs(s - (i == j)));
        }
    CHECK(worst < 1e-12, "inverse inertia times inertia is the identity (%.2g)", worst);

    double m[3][3];
    euler_dcm(0.3, -0.2, 1.1, m);
    worst = 0;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            double s = 0;
            for (int k = 0; k < 3; k++) s += m[i][k] * m[j][k];
            worst = fmax(worst, fabs(s - (i == j)));
        }
    CHECK(worst < 1e-14, "direction cosines are orthonormal");

    /* Tumbling without torque (and without gravity). */
    double x[RB_N] = { 0 }, h0[3], e0, h1[3], e1;
    x[RB_U] = 3; x[RB_V] = -1; x[RB_W] = 0.5;
    x[RB_PHI] = 0.2; x[RB_THETA] = 0.1; x[RB_PSI] = -0.4;
    x[RB_P] = 0.8; x[RB_Q] = 0.3; x[RB_R] = -0.5;
    h_earth(&rb, x, h0, &e0);
    double max_dh = 0, max_de = 0;
    for (int n = 0; n < 20000; n++) {   /* 10 s */
        rk4(&rb, x, 5e-4, 0);
        h_earth(&rb, x, h1, &e1);
        double dh = sqrt(pow(h1[0] - h0[0], 2) + pow(h1[1] - h0[1], 2) + pow(h1[2] - h0[2], 2));
        max_dh = fmax(max_dh, dh / sqrt(h0[0] * h0[0] + h0[1] * h0[1] + h0[2] * h0[2]));
        max_de = fmax(max_de, fabs(e1 / e0 - 1));
    }
    printf("# 10 s torque-free: |dH|/|H| %.3g, dE/E %.3g, final rates %.4f %.4f %.4f\n", max_dh, max_de,
           x[RB_P], x[RB_Q], x[RB_R]);
    CHECK(max_dh < 1e-7, "angular momentum conserved in earth axes (%.2g)", max_dh);
    CHECK(max_de < 1e-8, "kinetic energy conserved (%.2g)", max_de);
    CHECK(fabs(x[RB_P] - 0.8) > 1e-3, "the rates do change (the body tumbles: a real test)");

    /* Free fall from rest, level: z = g t^2 / 2 after 2 s. */
    double y[RB_N] = { 0 };
    for (int n = 0; n < 2000; n++) rk4(&rb, y, 1e-3, 9.80665);
    CHECK_NEAR(y[RB_Z], 0.5 * 9.80665 * 4, 1e-9, "free fall: z = g t^2 / 2");
    CHECK_NEAR(y[RB_W], 9.80665 * 2, 1e-9, "free fall: w = g t");
    return CHECK_DONE();
}
