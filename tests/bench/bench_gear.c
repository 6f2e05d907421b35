/*
** bench_gear.c: the cost of gear_loads for the 4 Bo105 skid points.
**
** Prints nanoseconds per call in three states (all four points sliding, all
** held at rest, airborne) and the ratio to a baseline measured in the same
** run: placing the 4 contact points in earth axes (one DCM product each),
** the least any gear model does per call.
*/
#define _POSIX_C_SOURCE 200809L
#include "gear.h"

#include <math.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static void setup(gear_point g[4], gear_body *b)
{
    const double x[4] = { 1.59, 1.59, -0.69, -0.69 }, y[4] = { -1.3, 1.3, -1.3, 1.3 };
    const char *names[4] = { "fl", "fr", "rl", "rr" };
    for (int i = 0; i < 4; i++) {
        gear_point_init(&g[i], names[i]);
        gear_set_param(&g[i], "x", x[i]);
        gear_set_param(&g[i], "y", y[i]);
        gear_set_param(&g[i], "z", 1.29);
    }
    memset(b, 0, sizeof *b);
    double phi = 0.02, th = 0.015, cf = cos(phi), sf = sin(phi), ct = cos(th), st = sin(th);
    double m[3][3] = { { ct, 0, -st }, { sf * st, cf, sf * ct }, { cf * st, -sf, cf * ct } };
    memcpy(b->dcm_be, m, sizeof m);
    b->pos_e[2] = -1.24;
}

static volatile double sink;

/* ns per call of gear_loads over n calls, nudging the state so nothing is hoisted. */
static double time_loads(const gear_point *g, gear_body *b, const double *br, long n)
{
    double f[3], m[3], dz[8], acc = 0, t0 = now();
    for (long k = 0; k < n; k++) {
        b->pos_e[2] += (k & 1) ? 1e-9 : -1e-9;
        gear_loads(g, 4, b, br, f, m, dz, NULL);
        acc += f[2] + m[0] + dz[1];
    }
    sink = acc;
    return (now() - t0) / n * 1e9;
}

static double time_baseline(const gear_point *g, gear_body *b, long n)
{
    double acc = 0, t0 = now();
    for (long k = 0; k < n; k++) {
        b->pos_e[2] += (k & 1) ? 1e-9 : -1e-9;
        for (int i = 0; i < 4; i++) {
            const double *r = g[i].pos_b;
            for (int j = 0; j < 3; j++)
                acc += b->pos_e[j] + b->dcm_be[0][j] * r[0] + b->dcm_be[1][j] * r[1]
                       + b->dcm_be[2][j] * r[2];
        }
    }
    sink = acc;
    return (now() - t0) / n * 1e9;
}

int main(void)
{
    gear_point g[4];
    gear_body b;
    double br[8] = { 1e-3, -5e-4, 1e-3, -5e-4, 1e-3, -5e-4, 1e-3, -5e-4 }, zero[8] = { 0 };
    const long n = 2000000;
    setup(g, &b);
    double base = time_baseline(g, &b, n);
    b.vel_b[0] = 0.8; b.vel_b[1] = 0.3; b.omega_b[2] = 0.1;
    double sliding = time_loads(g, &b, br, n);
    memset(b.vel_b, 0, sizeof b.vel_b);
    memset(b.omega_b, 0, sizeof b.omega_b);
    double held = time_loads(g, &b, zero, n);
    b.pos_e[2] = -3.0;
    double air = time_loads(g, &b, br, n);
    printf("baseline (place 4 points)   %7.1f ns\n", base);
    printf("gear_loads, 4 sliding       %7.1f ns  ratio %5.1f\n", sliding, sliding / base);
    printf("gear_loads, 4 held at rest  %7.1f ns  ratio %5.1f\n", held, held / base);
    printf("gear_loads, airborne        %7.1f ns  ratio %5.1f\n", air, air / base);
    return 0;
}
