/*
** vrs_pieces.h: the parts of Johnson's model that depend on the edgewise
** speed x alone, shared by the direct model (vrs.c), the table generator and
** the fast evaluation (vrs_fast.c). Not part of the public interface.
*/
#ifndef HFDM_VRS_PIECES_H
#define HFDM_VRS_PIECES_H

typedef struct {
    double zA, zB;       /* baseline: climb branch above zA, windmill below zB */
    double cubic[3];     /* baseline b z + c z^2 + d z^3 between zB and zA */
    int has_band;        /* x < XM: the increment exists */
    double zN, zX, zE;   /* onset, exit, end of the increment */
    double dN, sN;       /* increment and its slope at zN */
    double dX, sX;       /* increment and its slope at zX */
    double tail[3];      /* increment b z + c z^2 + d z^3 between zE and zX */
} vrs_pieces;

/* Number of doubles in a vrs_pieces when tabulated (all but has_band). */
#define VRS_PIECES_N 15

/* A root of momentum theory (the largest, or the smallest), by Newton steps
** from guess when it is a positive number; dv/dz in *dvdz if not NULL. */
double vrs_momentum_root(double x, double z, int largest, double guess, double *dvdz);

/* Newton steps on momentum theory from a close guess v; NAN if they do not
** converge at once (the caller then brackets the root it wants). */
double vrs_momentum_polish(double x, double z, double v);

void vrs_pieces_at(double x, vrs_pieces *p);
double vrs_pieces_baseline(const vrs_pieces *p, double x, double z, double guess, double *slope);
double vrs_pieces_increment(const vrs_pieces *p, double z);

#endif
