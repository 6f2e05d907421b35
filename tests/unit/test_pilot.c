/*
** test_pilot.c: the attitude-hold pilot's signs: each loop moves its
** control against the error, and holds the trim at the trim.
*/
#include "check.h"
#include "pilot.h"
#include "rigidbody.h"

#include <math.h>

#define DEG (M_PI / 180)

int main(void)
{
    pilot_params p;
    const double trim[4] = { 40, -30, 13, -15 };
    pilot_default(&p, trim, 3 * DEG);
    double y[RB_N] = { 0 }, integ[4] = { 0 }, cmd[4] = { 40, 0, 0, 0 }, out[4], d[4];
    y[RB_THETA] = 3 * DEG;
    pilot_controls(&p, y, integ, cmd, out, d);
    CHECK(out[1] == trim[1] && out[2] == trim[2] && out[3] == trim[3], "at the trim: the trim controls");
    CHECK(out[0] == 40, "collective passes through");
    y[RB_THETA] = 8 * DEG;
    pilot_controls(&p, y, integ, cmd, out, d);
    CHECK(out[1] > trim[1] && d[0] > 0, "nose high: forward stick");
    y[RB_THETA] = 3 * DEG;
    y[RB_PHI] = 5 * DEG;
    pilot_controls(&p, y, integ, cmd, out, d);
    CHECK(out[2] < trim[2], "rolled right: left stick");
    y[RB_PHI] = 0;
    y[RB_PSI] = 10 * DEG;
    pilot_controls(&p, y, integ, cmd, out, d);
    CHECK(out[3] < trim[3], "nose right of the heading: left pedal");
    y[RB_PSI] = 350 * DEG;
    cmd[3] = 10;
    pilot_controls(&p, y, integ, cmd, out, d);
    CHECK(out[3] > trim[3] && fabs(d[2] + 20 * DEG) < 1e-9, "heading error wraps (350 to 10 deg is 20 deg right)");
    y[RB_PSI] = 0; cmd[3] = 0;
    y[RB_U] = 10;
    pilot_controls(&p, y, integ, cmd, out, d);
    CHECK(out[1] < trim[1] && d[3] > 0, "faster than commanded: the pitch command rises, aft stick");
    return CHECK_DONE();
}
