/*
** vrs_grid.c: bilinear interpolation on the uniform grids of vrs_table.h.
*/
#include "vrs_table.h"

double vrs_grid_eval(const vrs_grid *g, double x, double z)
{
    double fx = x * g->inv_h, fz = (z - g->z0) * g->inv_h;
    int i = (int)fx, j = (int)fz;
    if (i > g->nx - 2) i = g->nx - 2;   /* x == x1 after rounding */
    if (j > g->nz - 2) j = g->nz - 2;
    if (i < 0) i = 0;
    if (j < 0) j = 0;
    double t = fx - i, u = fz - j;
    const float *p = g->v + (long)i * g->nz + j;
    double a = p[0] + u * (p[1] - p[0]);
    double b = p[g->nz] + u * (p[g->nz + 1] - p[g->nz]);
    return a + t * (b - a);
}
