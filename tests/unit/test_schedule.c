/*
** test_schedule.c: control schedules: ramps, steps, trim-relative values,
** breakpoints, and errors naming the line.
*/
#include "check.h"
#include "schedule.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

int main(void)
{
    FILE *f = fopen("build/test.sched", "w");
    if (!f) { CHECK(0, "cannot write build/test.sched"); return CHECK_DONE(); }
    fputs("# comment\n0 40 0 0 0\n10 50 10 -10 0   # ramp\n12 step 50 trim trim+5 trim-2.5\n", f);
    fclose(f);
    static control_schedule s;
    char err[256];
    const double trim[4] = { 41, -30, 13, -15 };
    int rc = schedule_parse(&s, "build/test.sched", trim, err, sizeof err);
    if (!CHECK(rc == 0, "parse: %s", rc ? err : "ok")) return CHECK_DONE();
    CHECK(s.n == 4, "a step adds two points (%d)", s.n);
    double c[4];
    schedule_eval(&s, 5, c);
    CHECK_NEAR(c[0], 45, 1e-12, "ramp halfway: 45 %%");
    CHECK_NEAR(c[2], -5, 1e-12, "ramp halfway: lateral -5 %%");
    schedule_eval(&s, 11.999, c);
    CHECK_NEAR(c[1], 10, 1e-12, "held before the step");
    schedule_eval(&s, 12, c);
    CHECK_NEAR(c[1], -30, 1e-12, "'trim' after the step");
    CHECK_NEAR(c[2], 18, 1e-12, "'trim+5'");
    CHECK_NEAR(c[3], -17.5, 1e-12, "'trim-2.5'");
    schedule_eval(&s, -1, c);
    CHECK_NEAR(c[0], 40, 0, "before the first point: the first");
    CHECK_NEAR(schedule_next_break(&s, 10), 12, 0, "next breakpoint after 10 s is 12 s");
    CHECK(isinf(schedule_next_break(&s, 12)), "none after the last");
    CHECK(schedule_parse(&s, "build/test.sched", NULL, err, sizeof err) == -1 && strstr(err, ":4:"),
          "'trim' without a trim is an error naming line 4 (%s)", err);
    f = fopen("build/test.sched", "w");
    fputs("5 40 0 0 0\n2 40 0 0 0\n", f);
    fclose(f);
    CHECK(schedule_parse(&s, "build/test.sched", trim, err, sizeof err) == -1 && strstr(err, ":2:"),
          "time going back is an error (%s)", err);
    remove("build/test.sched");
    return CHECK_DONE();
}
