/*
** sweep_plot.c: hfdm-sweep plot (SVG maps of a sweep).
*/
#include <stdio.h>

#include "sweep.h"

int sweep_plot(int argc, char **argv)
{
    (void)argc;
    (void)argv;
    fprintf(stderr, "hfdm-sweep: plot: not yet\n");
    return 1;
}
