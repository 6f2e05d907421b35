/*
** svg.h: small helpers for the SVG and HTML the tools write (hfdm-report's
** pages, hfdm-sweep plot's maps): escaping, round axis ticks, a chart frame
** that maps data to the page with axes, ticks, units and a legend.
**
** Plain SVG 1.1 and HTML5, no scripts and no external resources, so that a
** page can be mailed or archived as one file.
*/
#ifndef HFDM_SVG_H
#define HFDM_SVG_H

#include <stddef.h>
#include <stdio.h>

/* Writes s with &, <, > and " escaped (text and attribute values). */
void svg_text(FILE *f, const char *s);

/* A round tick spacing (1, 2 or 5 times a power of ten) for about 6 ticks. */
double svg_tick_step(double range);

/* Widens [*lo, *hi] to multiples of its tick step (a zero range to one unit). */
void svg_nice_range(double *lo, double *hi);

/* A number for a label: %g with up to 6 digits, -0 written 0. */
void svg_number(char *out, size_t n, double v);

/* A file name made of s: letters, digits, '.', '-', '_'; anything else '_'. */
void svg_safe_name(char *out, size_t n, const char *s);

/* Opens an <svg> element of that size in px (inline in HTML when standalone
** is 0, else a file of its own with the XML declaration), white background. */
void svg_begin(FILE *f, double width, double height, int standalone);
void svg_end(FILE *f);

/* A chart: the plot area (px, top left origin) and the data ranges on it. */
typedef struct {
    double x, y, w, h;          /* plot area on the page */
    double x_lo, x_hi, y_lo, y_hi;
} svg_chart;

double svg_chart_x(const svg_chart *c, double v);
double svg_chart_y(const svg_chart *c, double v);

/* The frame, ticks with labels, grid lines, axis titles (with their units)
** and a title above the plot area. Each part carries a class (axis, tick,
** grid) so that a reader can find it. */
void svg_chart_axes(FILE *f, const svg_chart *c, const char *title, const char *x_title,
                    const char *y_title);

/* Opens a <g> clipped to the plot area (clip path id unique per page). */
void svg_chart_clip_begin(FILE *f, const svg_chart *c, const char *id);
void svg_chart_clip_end(FILE *f);

/* Legend entry k (0, 1, ...) at the top right inside the plot area: a sample
** of the mark (the SVG of one element drawn at 0,0, about 20 x 10 px) and a
** label. */
void svg_legend(FILE *f, const svg_chart *c, int k, const char *mark, const char *label);

/* An HTML page: doctype, title, the shared inline style sheet; then the body. */
void html_begin(FILE *f, const char *title);
void html_end(FILE *f);

#endif
