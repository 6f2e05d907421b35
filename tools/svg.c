/*
** svg.c: escaping, ticks, chart frames and page headers for the SVG and HTML
** the tools write (see svg.h).
*/
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "svg.h"

void svg_text(FILE *f, const char *s)
{
    for (; s && *s; s++) {
        switch (*s) {
        case '&': fputs("&amp;", f); break;
        case '<': fputs("&lt;", f); break;
        case '>': fputs("&gt;", f); break;
        case '"': fputs("&quot;", f); break;
        default: fputc(*s, f);
        }
    }
}

double svg_tick_step(double range)
{
    double raw = range / 6, p = pow(10, floor(log10(raw))), r = raw / p;
    return (r < 1.5 ? 1 : r < 3.5 ? 2 : r < 7.5 ? 5 : 10) * p;
}

void svg_nice_range(double *lo, double *hi)
{
    if (!(*hi > *lo)) {
        *lo -= 0.5;
        *hi += 0.5;
    }
    double step = svg_tick_step(*hi - *lo);
    *lo = floor(*lo / step + 1e-9) * step;
    *hi = ceil(*hi / step - 1e-9) * step;
}

void svg_number(char *out, size_t n, double v)
{
    snprintf(out, n, "%.6g", v == 0 ? 0.0 : v);
}

void svg_safe_name(char *out, size_t n, const char *s)
{
    size_t k = 0;
    for (; *s && k + 1 < n; s++, k++)
        out[k] = (*s >= 'a' && *s <= 'z') || (*s >= 'A' && *s <= 'Z') || (*s >= '0' && *s <= '9')
                 || *s == '.' || *s == '-' || *s == '_' ? *s : '_';
    out[k] = 0;
}

void svg_begin(FILE *f, double width, double height, int standalone)
{
    if (standalone) fputs("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n", f);
    fprintf(f, "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"%g\" "
            "height=\"%g\" viewBox=\"0 0 %g %g\" font-family=\"sans-serif\" font-size=\"12\">\n"
            "<rect width=\"100%%\" height=\"100%%\" fill=\"#fff\"/>\n",
            width, height, width, height);
}

void svg_end(FILE *f)
{
    fputs("</svg>\n", f);
}

double svg_chart_x(const svg_chart *c, double v)
{
    return c->x + c->w * (v - c->x_lo) / (c->x_hi - c->x_lo);
}

double svg_chart_y(const svg_chart *c, double v)
{
    return c->y + c->h - c->h * (v - c->y_lo) / (c->y_hi - c->y_lo);
}

static void ticks(FILE *f, const svg_chart *c, int vertical)
{
    double lo = vertical ? c->y_lo : c->x_lo, hi = vertical ? c->y_hi : c->x_hi;
    double step = svg_tick_step(hi - lo);
    for (double t = ceil(lo / step - 1e-9) * step; t <= hi + 1e-9 * step; t += step) {
        char label[32];
        svg_number(label, sizeof label, fabs(t) < 1e-9 * step ? 0 : t);
        if (!vertical) {
            double x = svg_chart_x(c, t);
            fprintf(f, "<line class=\"grid\" x1=\"%.2f\" y1=\"%g\" x2=\"%.2f\" y2=\"%g\" "
                    "stroke=\"#ddd\"/><line class=\"tick\" x1=\"%.2f\" y1=\"%g\" x2=\"%.2f\" "
                    "y2=\"%g\" stroke=\"#000\"/><text x=\"%.2f\" y=\"%g\" "
                    "text-anchor=\"middle\">%s</text>\n", x, c->y, x, c->y + c->h, x,
                    c->y + c->h, x, c->y + c->h + 6, x, c->y + c->h + 20, label);
        } else {
            double y = svg_chart_y(c, t);
            fprintf(f, "<line class=\"grid\" x1=\"%g\" y1=\"%.2f\" x2=\"%g\" y2=\"%.2f\" "
                    "stroke=\"#ddd\"/><line class=\"tick\" x1=\"%g\" y1=\"%.2f\" x2=\"%g\" "
                    "y2=\"%.2f\" stroke=\"#000\"/><text x=\"%g\" y=\"%.2f\" "
                    "text-anchor=\"end\">%s</text>\n", c->x, y, c->x + c->w, y, c->x - 6, y,
                    c->x, y, c->x - 9, y + 4, label);
        }
    }
}

void svg_chart_axes(FILE *f, const svg_chart *c, const char *title, const char *x_title,
                    const char *y_title)
{
    ticks(f, c, 0);
    ticks(f, c, 1);
    fprintf(f, "<rect class=\"axis\" x=\"%g\" y=\"%g\" width=\"%g\" height=\"%g\" fill=\"none\" "
            "stroke=\"#000\"/>\n", c->x, c->y, c->w, c->h);
    fprintf(f, "<text class=\"x-title\" x=\"%g\" y=\"%g\" text-anchor=\"middle\">",
            c->x + c->w / 2, c->y + c->h + 40);
    svg_text(f, x_title);
    fprintf(f, "</text>\n<text class=\"y-title\" transform=\"translate(%g %g) rotate(-90)\" "
            "text-anchor=\"middle\">", c->x - 58, c->y + c->h / 2);
    svg_text(f, y_title);
    fprintf(f, "</text>\n<text class=\"title\" x=\"%g\" y=\"%g\" text-anchor=\"middle\" "
            "font-size=\"14\">", c->x + c->w / 2, c->y - 14);
    svg_text(f, title);
    fputs("</text>\n", f);
}

void svg_chart_clip_begin(FILE *f, const svg_chart *c, const char *id)
{
    fprintf(f, "<clipPath id=\"%s\"><rect x=\"%g\" y=\"%g\" width=\"%g\" height=\"%g\"/>"
            "</clipPath>\n<g clip-path=\"url(#%s)\">\n", id, c->x, c->y, c->w, c->h, id);
}

void svg_chart_clip_end(FILE *f)
{
    fputs("</g>\n", f);
}

void svg_legend(FILE *f, const svg_chart *c, int k, const char *mark, const char *label)
{
    double x = c->x + c->w + 16, y = c->y + 8 + 20 * k;
    fprintf(f, "<g class=\"legend\"><g transform=\"translate(%g %g)\">%s</g>"
            "<text x=\"%g\" y=\"%g\">", x, y, mark, x + 28, y + 4);
    svg_text(f, label);
    fputs("</text></g>\n", f);
}

void html_begin(FILE *f, const char *title)
{
    fputs("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>", f);
    svg_text(f, title);
    fputs("</title>\n<style>\n"
          "body { font-family: sans-serif; margin: 1.5em; color: #222; max-width: 1150px; }\n"
          "h1 { font-size: 1.5em; } h2 { font-size: 1.2em; margin-top: 1.6em; }\n"
          "table { border-collapse: collapse; margin: 0.5em 0; }\n"
          "table.summary { display: inline-table; vertical-align: top; margin-right: 2em; }\n"
          "th, td { border: 1px solid #bbb; padding: 0.2em 0.5em; text-align: left; }\n"
          "td.n { text-align: right; font-variant-numeric: tabular-nums; }\n"
          "table.events td:nth-child(3), table.rates td:nth-child(3) { white-space: nowrap; }\n"
          "th { background: #eee; }\n"
          "tr.level3 td:first-child, tr.critical td:first-child { border-left: 6px solid #d7191c; }\n"
          "tr.level2 td:first-child, tr.warning td:first-child { border-left: 6px solid #f08a24; }\n"
          "tr.level1 td:first-child, tr.caution td:first-child { border-left: 6px solid #e6c000; }\n"
          "p.note { color: #555; font-size: 0.9em; max-width: 60em; }\n"
          "figure { margin: 1em 0; } figcaption { color: #555; font-size: 0.9em; max-width: 60em; }\n"
          "</style></head>\n<body>\n", f);
}

void html_end(FILE *f)
{
    fputs("</body></html>\n", f);
}
