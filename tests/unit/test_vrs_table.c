/*
** test_vrs_table.c: the generated tables (vrs_fast.c) held to the direct
** model (vrs.c) everywhere they are used. The bounds here are the maximum
** errors the README states.
*/
#include <math.h>
#include <stdlib.h>

#include "check.h"
#include "vrs.h"

static double uniform(double a, double b) { return a + (b - a) * (rand() / (double)RAND_MAX); }

/* Largest |fast - direct| over n random points of a box. */
static double worst_inflow(double x0, double x1, double z0, double z1, double kappa, double f, int n)
{
    double worst = 0;
    for (int i = 0; i < n; i++) {
        double x = uniform(x0, x1), z = uniform(z0, z1);
        worst = fmax(worst, fabs(vrs_inflow(x, z, kappa, f) - vrs_inflow_direct(x, z, kappa, f)));
    }
    return worst;
}

static double worst_margin(double x0, double x1, double z0, double z1, int n)
{
    double worst = 0;
    for (int i = 0; i < n; i++) {
        double x = uniform(x0, x1), z = uniform(z0, z1);
        worst = fmax(worst, fabs(vrs_margin(x, z) - vrs_margin_direct(x, z)));
    }
    return worst;
}

int main(void)
{
    srand(2026);
    double e;
    e = worst_inflow(0, 1, -2.5, 0.5, 1, 1, 200000);
    CHECK(e < 1e-5, "inflow within 1e-5 of the direct model, VRS region (%.2g)", e);
    e = worst_inflow(0, 12, -8, 8, 1, 1, 100000);
    CHECK(e < 1e-5, "inflow within 1e-5 of the direct model, wide (%.2g)", e);
    e = worst_inflow(0, 1, -2.5, 0.5, 1.15, 0, 50000);
    CHECK(e < 1e-5, "inflow with kappa = 1.15, f = 0 (%.2g)", e);
    e = worst_inflow(12, 40, -30, 30, 1, 1, 20000);
    CHECK(e < 1e-9, "inflow beyond the tables is the direct model (%.2g)", e);

    e = worst_margin(0, 1.5, -2.25, 0.25, 200000);
    CHECK(e < 2.5e-3, "margin within 2.5e-3 on the fine grid (%.2g)", e);
    e = worst_margin(1.5, 4, -4, 2, 50000);
    CHECK(e < 2e-3, "margin within 2e-3 on the medium grid (%.2g)", e);
    e = worst_margin(4, 16, -12, 10, 50000);
    CHECK(e < 2e-3, "margin within 2e-3 on the coarse grid (%.2g)", e);
    e = worst_margin(16, 30, -20, 20, 2000);
    CHECK(e < 1e-9, "margin beyond the tables is the direct model (%.2g)", e);

    /* Where the table's sign differs from the exact region, the point is on
    ** the boundary to within the table's error there. */
    double off = 0;
    for (int i = 0; i < 1000000; i++) {
        double x = uniform(0, 1), z = uniform(-1.6, -0.4);
        if ((vrs_margin(x, z) < 0) != vrs_inside(x, z)) off = fmax(off, fabs(vrs_margin_direct(x, z)));
    }
    CHECK(off < 1e-3, "in_vrs differs from the exact region only within 1e-3 of its boundary (%.2g)", off);

    /* Continuous across the seams of the nested grids. */
    const double seams[][2] = {{1.5, -1.0}, {1.0, -2.25}, {1.0, 0.25}, {4.0, 0.0}, {2.0, -4.0}, {2.0, 2.0}};
    for (int i = 0; i < 6; i++) {
        double x = seams[i][0], z = seams[i][1], h = 1e-9;
        double jump = fmax(fabs(vrs_margin(x - h, z) - vrs_margin(x + h, z)), fabs(vrs_margin(x, z - h) - vrs_margin(x, z + h)));
        CHECK(jump < 1e-6, "margin continuous at the seam (%.2f, %.2f): %.1e", x, z, jump);
    }
    return CHECK_DONE();
}
