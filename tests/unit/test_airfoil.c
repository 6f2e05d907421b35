/*
** test_airfoil.c: the 360-degree NACA 0012 table (Sheldahl and Klimas 1981)
** as loaded: exact at the source rows, odd lift and even drag, periodic
** through +-180 deg, and clear errors for bad files.
*/
#include "airfoil.h"
#include "check.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define DEG (M_PI / 180)

int main(void)
{
    static airfoil_table t;
    char err[512];
    if (airfoil_load(&t, "lut/naca0012_360.csv", err, sizeof err) != 0) {
        CHECK(0, "load: %s", err);
        return CHECK_DONE();
    }
    double cl, cd;
    airfoil_coeffs(&t, 8 * DEG, &cl, &cd);
    CHECK_NEAR(cl, 0.88, 1e-12, "cl(8 deg) = 0.88 as in the source");
    CHECK_NEAR(cd, 0.0105, 1e-12, "cd(8 deg) = 0.0105");
    airfoil_coeffs(&t, 28.5 * DEG, &cl, &cd);
    CHECK_NEAR(cl, 1.0355 + 0.5 * (0.915 - 1.0355), 1e-9, "linear between the 27 and 30 deg rows");
    airfoil_coeffs(&t, -170 * DEG, &cl, &cd);
    CHECK_NEAR(cl, 0.85, 1e-12, "reverse flow, -170 deg: cl 0.85");
    airfoil_coeffs(&t, (-170 + 360) * DEG, &cl, &cd);
    CHECK_NEAR(cl, 0.85, 1e-12, "190 deg wraps to -170 deg");
    airfoil_coeffs(&t, 170 * DEG, &cl, &cd);
    CHECK_NEAR(cl, -0.85, 1e-12, "170 deg: cl -0.85 (a plate at -10 deg to flow from behind)");
    double worst = 0;
    for (double a = -179.5; a < 180; a += 0.7) {
        double c1, d1, c2, d2;
        airfoil_coeffs(&t, a * DEG, &c1, &d1);
        airfoil_coeffs(&t, -a * DEG, &c2, &d2);
        worst = fmax(worst, fmax(fabs(c1 + c2), fabs(d1 - d2)));
    }
    CHECK(worst < 1e-12, "lift odd and drag even in alpha (%.2g)", worst);
    CHECK_NEAR(t.lift_slope, 0.11 * 180 / M_PI, 1e-9, "lift slope 0.11 per degree near zero");

    FILE *f = fopen("build/bad_airfoil.csv", "w");
    if (f) {
        fputs("alpha_deg,cl,cd\n-180,0,0.02\n0,0,0.01\n0,1\n", f);
        fclose(f);
        CHECK(airfoil_load(&t, "build/bad_airfoil.csv", err, sizeof err) != 0 && strstr(err, ":4:"),
              "a short row is an error naming line 4 (%s)", err);
    }
    CHECK(airfoil_load(&t, "build/no_such.csv", err, sizeof err) != 0 && strstr(err, "no_such"),
          "a missing file is an error naming it");
    return CHECK_DONE();
}
