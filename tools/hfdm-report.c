/*
** hfdm-report: per-flight HTML reports and a fleet page from an hfdm database.
**
**   hfdm-report --db flights.db --out report/ [--flight ID|NAME] [--ext build/hfdm]
**
** For each flight: the summary, the events, the paper's Fig. 5 (vertical
** against horizontal speed with the flight's VRS boundary and the samples
** inside VRS), Fig. 6 (altitude and ground elevation against time with the
** VRS segments), a plan view of the track with the events, and a KML file of
** the track (view flight_kml) for Google Earth (Fig. 7). index.html has event
** rates per 100 flight hours by definition and level and links to the flights.
** Pages are self-contained: inline SVG and CSS, no scripts, nothing external.
**
** The VRS functions come from the extension (vrs_onset, vrs_exit and the
** sample_derived view), loaded from the tool's own directory unless --ext
** names it. The database is opened read-only.
*/
#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <sqlite3.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "svg.h"
#include "units.h"

static const char usage_text[] =
    "usage: hfdm-report --db FILE --out DIR [--flight ID|NAME] [--ext PATH]\n"
    "\n"
    "Writes DIR/index.html (the fleet: event rates per 100 flight hours by definition\n"
    "and level, false alarms left out, and links to the flights) and, per flight,\n"
    "DIR/ID-NAME.html (summary, events, vertical against horizontal speed with the\n"
    "VRS boundary, altitude against time with the VRS segments, the track) and\n"
    "DIR/ID-NAME.kml (track and events for Google Earth). Events come from table\n"
    "event: detect them first.\n"
    "\n"
    "  --db FILE           the hfdm database (read only)\n"
    "  --out DIR           the output directory (made if missing)\n"
    "  --flight ID|NAME    only this flight (repeatable; default: every flight)\n"
    "  --ext PATH          the hfdm extension (default: hfdm next to this program)\n"
    "  -q, --quiet         no line per page written\n"
    "  -h, --help          this text\n"
    "\n"
    "Exit status: 0 done, 1 a page could not be written, 2 usage or database error.\n";

#define MS_TO_KT (3600.0 / 1852.0)
#define MS_TO_FPM (60.0 / 0.3048)
#define M_TO_FT (1 / 0.3048)
#define MAX_FLIGHTS_ARG 64

/* The samples of one flight, customary units (kt, ft/min, ft), NaN when NULL. */
typedef struct {
    long n;
    double *t, *vx, *vz, *vh, *alt, *gnd, *lat, *lon;
    signed char *in_vrs;    /* 1, 0, or -1 unknown */
} samples;

typedef struct {
    char *definition, *description, *level, *review, *quantity, *unit;
    int level_int;          /* the level when it is an integer, else 0 */
    double t_start, t_end, peak, t_peak, lat, lon;
    long samples;
} event;

typedef struct {
    sqlite3 *db;
    const char *out;
    const char **flights;   /* --flight values, NULL-terminated; NULL: all */
    int quiet;
} report;

/* ------------------------------------------------------------ small helpers */

static char *dup_col(sqlite3_stmt *st, int c)
{
    const unsigned char *s = sqlite3_column_text(st, c);
    if (!s) return NULL;
    size_t n = strlen((const char *)s) + 1;
    char *d = malloc(n);
    if (d) memcpy(d, s, n);
    return d;
}

static double num_col(sqlite3_stmt *st, int c)
{
    return sqlite3_column_type(st, c) == SQLITE_NULL ? NAN : sqlite3_column_double(st, c);
}

/* A table cell with a number (empty when NaN). */
static void td(FILE *f, const char *fmt, double v)
{
    fputs("<td class=\"n\">", f);
    if (!isnan(v)) fprintf(f, fmt, v);
    fputs("</td>", f);
}

static void td_text(FILE *f, const char *s)
{
    fputs("<td>", f);
    svg_text(f, s);
    fputs("</td>", f);
}

/* Levels 3, 2, 1 (schema version 2: critical, warning, caution). */
static const char *level_colour(const event *e)
{
    const char *l = e->level ? e->level : "";
    if (e->level_int == 3 || strcmp(l, "critical") == 0) return "#d7191c";
    if (e->level_int == 2 || strcmp(l, "warning") == 0) return "#f08a24";
    return "#e6c000";
}

/* Whether a table or view has a column (generated ones included). */
static int has_column(sqlite3 *db, const char *table, const char *column)
{
    sqlite3_stmt *st;
    int found = 0;
    if (sqlite3_prepare_v2(db, "SELECT 1 FROM pragma_table_xinfo(?1) WHERE name = ?2", -1, &st,
                           NULL) == SQLITE_OK) {
        sqlite3_bind_text(st, 1, table, -1, SQLITE_STATIC);
        sqlite3_bind_text(st, 2, column, -1, SQLITE_STATIC);
        found = sqlite3_step(st) == SQLITE_ROW;
    }
    sqlite3_finalize(st);
    return found;
}

/* The level as shown: "2", or "2 (warning)" where the schema names levels. */
static const char *level_expr(sqlite3 *db)
{
    return has_column(db, "event", "level_name")
               ? "CASE WHEN e.level_name IS NULL THEN e.level "
                 "ELSE e.level || ' (' || e.level_name || ')' END"
               : "e.level";
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* The median and extremes of the finite values of v. */
static int stats(const double *v, long n, double *median, double *lo, double *hi)
{
    double *w = malloc(sizeof *w * (size_t)(n ? n : 1));
    long k = 0;
    if (!w) return -1;
    for (long i = 0; i < n; i++)
        if (isfinite(v[i])) w[k++] = v[i];
    if (k == 0) {
        free(w);
        *median = *lo = *hi = NAN;
        return 0;
    }
    qsort(w, (size_t)k, sizeof *w, cmp_double);
    *median = k % 2 ? w[k / 2] : (w[k / 2 - 1] + w[k / 2]) / 2;
    *lo = w[0];
    *hi = w[k - 1];
    free(w);
    return 0;
}

/* Where the flight filter goes: ?1 is a JSON array of ids and names, or NULL. */
static void bind_filter(sqlite3_stmt *st, const report *r)
{
    if (!r->flights) return;
    sqlite3_str *s = sqlite3_str_new(NULL);
    sqlite3_str_appendall(s, "[");
    for (int i = 0; r->flights[i]; i++)
        sqlite3_str_appendf(s, "%s\"%w\"", i ? "," : "", r->flights[i]);
    sqlite3_str_appendall(s, "]");
    sqlite3_bind_text(st, 1, sqlite3_str_finish(s), -1, sqlite3_free);
}

#define FLIGHT_FILTER \
    "(?1 IS NULL OR CAST(f.id AS TEXT) IN (SELECT value FROM json_each(?1)) " \
    "OR f.name IN (SELECT value FROM json_each(?1)))"

/* ------------------------------------------------------------ reading */

static void samples_free(samples *s)
{
    double **cols[] = {&s->t, &s->vx, &s->vz, &s->vh, &s->alt, &s->gnd, &s->lat, &s->lon};
    for (size_t c = 0; c < sizeof cols / sizeof *cols; c++) free(*cols[c]);
    free(s->in_vrs);
    memset(s, 0, sizeof *s);
}

static int read_samples(sqlite3 *db, long flight, samples *s, char *err, size_t err_len)
{
    static const char sql[] =
        "SELECT t, abs(vx), vz, vh, in_vrs, coalesce(pressure_altitude, "
        "ground_elevation + height_agl), ground_elevation, lat, lon "
        "FROM sample_derived WHERE flight = ? ORDER BY t";
    sqlite3_stmt *st;
    memset(s, 0, sizeof *s);
    if (sqlite3_prepare_v2(db, sql, -1, &st, NULL) != SQLITE_OK) {
        snprintf(err, err_len, "cannot read the samples: %s", sqlite3_errmsg(db));
        return -1;
    }
    sqlite3_bind_int64(st, 1, flight);
    long cap = 0;
    int rc;
    while ((rc = sqlite3_step(st)) == SQLITE_ROW) {
        if (s->n == cap) {
            cap = cap ? 2 * cap : 4096;
            double **cols[] = {&s->t, &s->vx, &s->vz, &s->vh, &s->alt, &s->gnd, &s->lat, &s->lon};
            for (size_t c = 0; c < sizeof cols / sizeof *cols; c++) {
                double *p = realloc(*cols[c], sizeof *p * (size_t)cap);
                if (!p) goto oom;
                *cols[c] = p;
            }
            signed char *p = realloc(s->in_vrs, (size_t)cap);
            if (!p) goto oom;
            s->in_vrs = p;
        }
        long i = s->n++;
        s->t[i] = num_col(st, 0);
        s->vx[i] = num_col(st, 1) * MS_TO_KT;
        s->vz[i] = num_col(st, 2) * MS_TO_FPM;
        s->vh[i] = num_col(st, 3) * MS_TO_FPM;
        s->in_vrs[i] = sqlite3_column_type(st, 4) == SQLITE_NULL ? -1 : sqlite3_column_int(st, 4) != 0;
        s->alt[i] = num_col(st, 5) * M_TO_FT;
        s->gnd[i] = num_col(st, 6) * M_TO_FT;
        s->lat[i] = num_col(st, 7);
        s->lon[i] = num_col(st, 8);
    }
    if (rc != SQLITE_DONE) {
        snprintf(err, err_len, "cannot read the samples: %s", sqlite3_errmsg(db));
        sqlite3_finalize(st);
        samples_free(s);
        return -1;
    }
    sqlite3_finalize(st);
    return 0;
oom:
    sqlite3_finalize(st);
    samples_free(s);
    snprintf(err, err_len, "out of memory reading the samples");
    return -1;
}

static void events_free(event *e, int n)
{
    for (int i = 0; i < n; i++) {
        free(e[i].definition);
        free(e[i].description);
        free(e[i].level);
        free(e[i].review);
        free(e[i].quantity);
        free(e[i].unit);
    }
    free(e);
}

/* The flight's events with their definition's description and, where the
** schema has them, the quantity and its unit (event_definition.unit in
** schema version 2, event_quantity.unit in version 1). */
static int read_events(sqlite3 *db, long flight, event **out, int *n_out, char *err,
                       size_t err_len)
{
    int v2_unit = has_column(db, "event_definition", "unit");
    int v1_unit = !v2_unit && has_column(db, "event_quantity", "unit");
    char *sql = sqlite3_mprintf(
        "SELECT e.definition, d.description, e.level, e.t_start, e.t_end, e.samples, e.peak, "
        "e.t_peak, e.lat, e.lon, e.review, d.quantity, %s, %s FROM event e "
        "LEFT JOIN event_definition d ON d.name = e.definition %s "
        "WHERE e.flight = ? ORDER BY e.t_start, e.definition",
        v2_unit ? "d.unit" : v1_unit ? "q.unit" : "NULL", level_expr(db),
        v1_unit ? "LEFT JOIN event_quantity q ON q.name = d.quantity" : "");
    sqlite3_stmt *st = NULL;
    if (!sql || sqlite3_prepare_v2(db, sql, -1, &st, NULL) != SQLITE_OK) st = NULL;
    sqlite3_free(sql);
    if (!st) {
        snprintf(err, err_len, "cannot read the events: %s", sqlite3_errmsg(db));
        return -1;
    }
    sqlite3_bind_int64(st, 1, flight);
    event *e = NULL;
    int n = 0, cap = 0, rc;
    while ((rc = sqlite3_step(st)) == SQLITE_ROW) {
        if (n == cap) {
            cap = cap ? 2 * cap : 32;
            event *p = realloc(e, sizeof *p * (size_t)cap);
            if (!p) break;
            e = p;
        }
        event *v = &e[n++];
        v->definition = dup_col(st, 0);
        v->description = dup_col(st, 1);
        v->level = dup_col(st, 13);
        v->level_int = sqlite3_column_type(st, 2) == SQLITE_INTEGER ? sqlite3_column_int(st, 2) : 0;
        v->t_start = num_col(st, 3);
        v->t_end = num_col(st, 4);
        v->samples = sqlite3_column_int64(st, 5);
        v->peak = num_col(st, 6);
        v->t_peak = num_col(st, 7);
        v->lat = num_col(st, 8);
        v->lon = num_col(st, 9);
        v->review = dup_col(st, 10);
        v->quantity = dup_col(st, 11);
        v->unit = dup_col(st, 12);
    }
    if (rc != SQLITE_DONE) {
        snprintf(err, err_len, "cannot read the events: %s", sqlite3_errmsg(db));
        sqlite3_finalize(st);
        events_free(e, n);
        return -1;
    }
    sqlite3_finalize(st);
    *out = e;
    *n_out = n;
    return 0;
}

/* ------------------------------------------------------------ Fig. 5 */

/* One curve of the VRS boundary at vh [ft/min] as path data, onset out to the
** closing point and exit back (a closed band), from the extension. */
static int boundary_path(sqlite3 *db, const svg_chart *c, double vh_fpm, sqlite3_str *d)
{
    enum { N = 100 };
    double vh = vh_fpm / MS_TO_FPM, on[N], ex[N], x[N];
    sqlite3_stmt *st;
    if (sqlite3_prepare_v2(db, "SELECT vrs_onset(?1, ?2), vrs_exit(?1, ?2)", -1, &st, NULL)
        != SQLITE_OK)
        return -1;
    int k = 0;
    for (int i = 0; i < N; i++) {
        /* dense near the closing point at 0.95 vh, where the onset curve
        ** turns (it goes as (1 - (x/0.95)^2)^0.2 there) */
        double u = 1 - (double)i / N, xi = 0.95 * vh * (1 - u * u * u * u);
        sqlite3_bind_double(st, 1, xi);
        sqlite3_bind_double(st, 2, vh);
        if (sqlite3_step(st) == SQLITE_ROW && sqlite3_column_type(st, 0) != SQLITE_NULL
            && sqlite3_column_type(st, 1) != SQLITE_NULL) {
            x[k] = xi;
            on[k] = sqlite3_column_double(st, 0);
            ex[k] = sqlite3_column_double(st, 1);
            k++;
        }
        sqlite3_reset(st);
    }
    sqlite3_finalize(st);
    if (k < 2) return -1;
    for (int i = 0; i < k; i++)
        sqlite3_str_appendf(d, "%c%.2f %.2f", i ? 'L' : 'M', svg_chart_x(c, x[i] * MS_TO_KT),
                            svg_chart_y(c, on[i] * MS_TO_FPM));
    sqlite3_str_appendf(d, "L%.2f %.2f", svg_chart_x(c, 0.95 * vh * MS_TO_KT),
                        svg_chart_y(c, (on[k - 1] + ex[k - 1]) / 2 * MS_TO_FPM));
    for (int i = k - 1; i >= 0; i--)
        sqlite3_str_appendf(d, "L%.2f %.2f", svg_chart_x(c, x[i] * MS_TO_KT),
                            svg_chart_y(c, ex[i] * MS_TO_FPM));
    sqlite3_str_appendall(d, "Z");
    return 0;
}

static void write_boundary(FILE *f, sqlite3 *db, const svg_chart *c, double vh_fpm,
                           const char *cls, const char *style)
{
    sqlite3_str *d = sqlite3_str_new(NULL);
    if (boundary_path(db, c, vh_fpm, d) == 0)
        fprintf(f, "<path class=\"%s\" data-vh-fpm=\"%.1f\" %s d=\"%s\"/>\n", cls, vh_fpm, style,
                sqlite3_str_value(d));
    sqlite3_free(sqlite3_str_finish(d));
}

/* Vertical speed [ft/min] against horizontal speed [kt] (paper Fig. 5). */
static void fig_speeds(FILE *f, sqlite3 *db, const samples *s, double vh_med, double vh_lo,
                       double vh_hi)
{
    svg_chart c = {80, 40, 680, 420, 0, 40, 0, 0};
    for (long i = 0; i < s->n; i++) {
        if (isfinite(s->vx[i]) && s->vx[i] > c.x_hi) c.x_hi = s->vx[i];
        if (isfinite(s->vz[i]) && s->vz[i] < c.y_lo) c.y_lo = s->vz[i];
        if (isfinite(s->vz[i]) && s->vz[i] > c.y_hi) c.y_hi = s->vz[i];
    }
    if (isfinite(vh_hi)) {
        /* the whole band shows: it reaches 0.95 vh and -1.5 vh */
        if (0.95 * vh_hi / MS_TO_FPM * MS_TO_KT > c.x_hi) c.x_hi = 0.95 * vh_hi / MS_TO_FPM * MS_TO_KT;
        if (-1.55 * vh_hi < c.y_lo) c.y_lo = -1.55 * vh_hi;
    }
    if (c.y_lo > -500) c.y_lo = -500;
    if (c.y_hi < 500) c.y_hi = 500;
    svg_nice_range(&c.x_lo, &c.x_hi);
    svg_nice_range(&c.y_lo, &c.y_hi);
    svg_begin(f, 1100, 520, 0);
    fputs("<g class=\"fig5\">\n", f);
    svg_chart_axes(f, &c, "Vertical speed against horizontal speed",
                   "horizontal speed |vx| [kt]", "vertical speed [ft/min]");
    svg_chart_clip_begin(f, &c, "clip5");
    if (isfinite(vh_med)) {
        /* the rule of thumb: descent above 300 ft/min below 30 kt */
        fprintf(f, "<rect class=\"rule\" x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\" "
                "fill=\"none\" stroke=\"#f08a24\" stroke-width=\"1.5\" stroke-dasharray=\"6 4\"/>\n",
                svg_chart_x(&c, 0), svg_chart_y(&c, -300), svg_chart_x(&c, 30) - svg_chart_x(&c, 0),
                svg_chart_y(&c, c.y_lo) - svg_chart_y(&c, -300));
        if (vh_hi > vh_lo * 1.005) {
            write_boundary(f, db, &c, vh_lo, "vrs-boundary-range",
                           "fill=\"none\" stroke=\"#2b83ba\" stroke-dasharray=\"2 3\"");
            write_boundary(f, db, &c, vh_hi, "vrs-boundary-range",
                           "fill=\"none\" stroke=\"#2b83ba\" stroke-dasharray=\"2 3\"");
        }
        write_boundary(f, db, &c, vh_med, "vrs-boundary",
                       "fill=\"#2b83ba\" fill-opacity=\"0.15\" stroke=\"#2b83ba\" stroke-width=\"2\"");
    }
    /* at most about 6000 samples outside VRS (evenly thinned), every one inside */
    long outside = 0;
    for (long i = 0; i < s->n; i++) outside += s->in_vrs[i] != 1;
    long stride = outside > 6000 ? (outside + 5999) / 6000 : 1, k = 0;
    fputs("<g class=\"samples\" fill=\"#888\">\n", f);
    for (long i = 0; i < s->n; i++)
        if (s->in_vrs[i] != 1 && isfinite(s->vx[i]) && isfinite(s->vz[i]) && k++ % stride == 0)
            fprintf(f, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"1.6\"/>\n", svg_chart_x(&c, s->vx[i]),
                    svg_chart_y(&c, s->vz[i]));
    fputs("</g>\n<g class=\"in-vrs\" fill=\"#d7191c\">\n", f);
    for (long i = 0; i < s->n; i++)
        if (s->in_vrs[i] == 1 && isfinite(s->vx[i]) && isfinite(s->vz[i]))
            fprintf(f, "<circle class=\"in-vrs\" cx=\"%.1f\" cy=\"%.1f\" r=\"2.6\"><title>t %.1f s"
                    "</title></circle>\n", svg_chart_x(&c, s->vx[i]), svg_chart_y(&c, s->vz[i]),
                    s->t[i]);
    fputs("</g>\n", f);
    svg_chart_clip_end(f);
    char label[120];
    snprintf(label, sizeof label, "VRS boundary, median vh %.0f ft/min", vh_med);
    int k_leg = 0;
    svg_legend(f, &c, k_leg++, "<circle cx=\"10\" cy=\"0\" r=\"2\" fill=\"#888\"/>", "flight data");
    svg_legend(f, &c, k_leg++, "<circle cx=\"10\" cy=\"0\" r=\"3\" fill=\"#d7191c\"/>",
               "sample inside VRS (own vh)");
    if (isfinite(vh_med)) {
        svg_legend(f, &c, k_leg++, "<rect x=\"0\" y=\"-5\" width=\"20\" height=\"10\" fill=\"#2b83ba\" "
                   "fill-opacity=\"0.15\" stroke=\"#2b83ba\" stroke-width=\"2\"/>", label);
        if (vh_hi > vh_lo * 1.005) {
            snprintf(label, sizeof label, "at lowest / highest vh (%.0f, %.0f)", vh_lo, vh_hi);
            svg_legend(f, &c, k_leg++, "<line x1=\"0\" y1=\"0\" x2=\"20\" y2=\"0\" stroke=\"#2b83ba\" "
                       "stroke-dasharray=\"2 3\"/>", label);
        }
        svg_legend(f, &c, k_leg++, "<line x1=\"0\" y1=\"0\" x2=\"20\" y2=\"0\" stroke=\"#f08a24\" "
                   "stroke-width=\"1.5\" stroke-dasharray=\"6 4\"/>", "rule: > 300 ft/min below 30 kt");
    }
    fputs("</g>\n", f);
    svg_end(f);
}

/* ------------------------------------------------------------ Fig. 6 */

/* The polyline of y(t) as path data, thinned to about 3000 points, broken at
** missing values. */
static void line_path(FILE *f, const svg_chart *c, const double *t, const double *y, long n)
{
    long stride = n > 3000 ? (n + 2999) / 3000 : 1;
    int pen = 0;
    for (long i = 0; i < n; i += stride) {
        if (!isfinite(t[i]) || !isfinite(y[i])) {
            pen = 0;
            continue;
        }
        fprintf(f, "%c%.1f %.1f", pen ? 'L' : 'M', svg_chart_x(c, t[i]), svg_chart_y(c, y[i]));
        pen = 1;
    }
}

/* The area under y(t) down to the bottom of the chart, one closed piece per
** stretch of known values, thinned like line_path. */
static void area_path(FILE *f, const svg_chart *c, const double *t, const double *y, long n)
{
    long stride = n > 3000 ? (n + 2999) / 3000 : 1;
    double bottom = c->y + c->h, x_last = 0;
    int pen = 0;
    for (long i = 0; i < n; i += stride) {
        int known = isfinite(t[i]) && isfinite(y[i]);
        if (!known && pen) fprintf(f, "L%.1f %gZ", x_last, bottom);
        if (!known) {
            pen = 0;
            continue;
        }
        x_last = svg_chart_x(c, t[i]);
        if (!pen) fprintf(f, "M%.1f %g", x_last, bottom);
        fprintf(f, "L%.1f %.1f", x_last, svg_chart_y(c, y[i]));
        pen = 1;
    }
    if (pen) fprintf(f, "L%.1f %gZ", x_last, bottom);
}

/* Altitude and ground elevation [ft] against time [s] (paper Fig. 6). */
static void fig_profile(FILE *f, const samples *s)
{
    svg_chart c = {80, 40, 680, 380, INFINITY, -INFINITY, 0, -INFINITY};
    for (long i = 0; i < s->n; i++) {
        if (s->t[i] < c.x_lo) c.x_lo = s->t[i];
        if (s->t[i] > c.x_hi) c.x_hi = s->t[i];
        if (isfinite(s->alt[i]) && s->alt[i] > c.y_hi) c.y_hi = s->alt[i];
        if (isfinite(s->gnd[i]) && s->gnd[i] > c.y_hi) c.y_hi = s->gnd[i];
        if (isfinite(s->alt[i]) && s->alt[i] < c.y_lo) c.y_lo = s->alt[i];
        if (isfinite(s->gnd[i]) && s->gnd[i] < c.y_lo) c.y_lo = s->gnd[i];
    }
    if (!isfinite(c.x_lo)) c.x_lo = 0, c.x_hi = 1;
    if (!isfinite(c.y_hi)) c.y_hi = 1000;
    svg_nice_range(&c.x_lo, &c.x_hi);
    svg_nice_range(&c.y_lo, &c.y_hi);
    svg_begin(f, 1100, 480, 0);
    fputs("<g class=\"fig6\">\n", f);
    svg_chart_axes(f, &c, "Flight profile", "time [s]", "altitude [ft MSL]");
    svg_chart_clip_begin(f, &c, "clip6");
    /* VRS segments: runs of samples inside VRS, from the first to the last */
    for (long i = 0; i < s->n; i++) {
        if (s->in_vrs[i] != 1) continue;
        long j = i;
        while (j + 1 < s->n && s->in_vrs[j + 1] == 1) j++;
        double x0 = svg_chart_x(&c, s->t[i]), x1 = svg_chart_x(&c, s->t[j]);
        fprintf(f, "<rect class=\"vrs-segment\" data-t-start=\"%g\" data-t-end=\"%g\" x=\"%.2f\" "
                "y=\"%g\" width=\"%.2f\" height=\"%g\" fill=\"#d7191c\" fill-opacity=\"0.15\"/>\n",
                s->t[i], s->t[j], x0, c.y, x1 - x0 > 1 ? x1 - x0 : 1, c.h);
        i = j;
    }
    fputs("<path class=\"ground\" fill=\"#a6611a\" fill-opacity=\"0.25\" stroke=\"#a6611a\" d=\"", f);
    area_path(f, &c, s->t, s->gnd, s->n);
    fputs("\"/>\n<path class=\"altitude\" fill=\"none\" stroke=\"#2b83ba\" stroke-width=\"1.5\" d=\"", f);
    line_path(f, &c, s->t, s->alt, s->n);
    fputs("\"/>\n<path class=\"altitude-vrs\" fill=\"none\" stroke=\"#d7191c\" stroke-width=\"3\" d=\"", f);
    for (long i = 0; i < s->n; i++) {
        if (s->in_vrs[i] != 1 || !isfinite(s->alt[i])) continue;
        int first = i == 0 || s->in_vrs[i - 1] != 1 || !isfinite(s->alt[i - 1]);
        fprintf(f, "%c%.1f %.1f", first ? 'M' : 'L', svg_chart_x(&c, s->t[i]),
                svg_chart_y(&c, s->alt[i]));
    }
    fputs("\"/>\n", f);
    svg_chart_clip_end(f);
    svg_legend(f, &c, 0, "<line x1=\"0\" y1=\"0\" x2=\"20\" y2=\"0\" stroke=\"#2b83ba\" "
               "stroke-width=\"1.5\"/>", "flight data (altitude)");
    svg_legend(f, &c, 1, "<rect x=\"0\" y=\"-5\" width=\"20\" height=\"10\" fill=\"#d7191c\" "
               "fill-opacity=\"0.3\" stroke=\"#d7191c\" stroke-width=\"2\"/>", "VRS encounter");
    svg_legend(f, &c, 2, "<rect x=\"0\" y=\"-5\" width=\"20\" height=\"10\" fill=\"#a6611a\" "
               "fill-opacity=\"0.25\" stroke=\"#a6611a\"/>", "ground elevation");
    fputs("</g>\n", f);
    svg_end(f);
}

/* ------------------------------------------------------------ track */

/* The track in plan view (km east and north of the first point) with the
** events at their peaks: the page's stand-in for Fig. 7's Google Earth view. */
static void fig_track(FILE *f, const samples *s, const event *e, int n_e)
{
    double lat0 = NAN, lon0 = NAN;
    for (long i = 0; i < s->n && isnan(lat0); i++)
        if (isfinite(s->lat[i]) && isfinite(s->lon[i])) lat0 = s->lat[i], lon0 = s->lon[i];
    if (isnan(lat0)) {
        fputs("<p class=\"note\">No position recorded: no track.</p>\n", f);
        return;
    }
    const double km_per_deg = 6371.0088 * M_PI / 180;
    double kx = km_per_deg * cos(lat0 * M_PI / 180), ky = km_per_deg;
    double xl = 0, xh = 0, yl = 0, yh = 0;
    for (long i = 0; i < s->n; i++) {
        if (!isfinite(s->lat[i]) || !isfinite(s->lon[i])) continue;
        double x = (s->lon[i] - lon0) * kx, y = (s->lat[i] - lat0) * ky;
        xl = fmin(xl, x), xh = fmax(xh, x), yl = fmin(yl, y), yh = fmax(yh, y);
    }
    /* one scale on both axes */
    double span = fmax(fmax(xh - xl, yh - yl), 0.5) * 1.08;
    svg_chart c = {80, 40, 440, 440, (xl + xh - span) / 2, (xl + xh + span) / 2,
                   (yl + yh - span) / 2, (yl + yh + span) / 2};
    svg_begin(f, 820, 540, 0);
    fputs("<g class=\"track\">\n", f);
    svg_chart_axes(f, &c, "Track (plan view)", "east [km]", "north [km]");
    svg_chart_clip_begin(f, &c, "clip7");
    fputs("<path class=\"track-line\" fill=\"none\" stroke=\"#2b83ba\" stroke-width=\"1.5\" d=\"", f);
    int pen = 0;
    long stride = s->n > 3000 ? (s->n + 2999) / 3000 : 1;   /* about 3000 points */
    for (long i = 0; i < s->n; i += stride) {
        if (!isfinite(s->lat[i]) || !isfinite(s->lon[i])) { pen = 0; continue; }
        fprintf(f, "%c%.1f %.1f", pen ? 'L' : 'M', svg_chart_x(&c, (s->lon[i] - lon0) * kx),
                svg_chart_y(&c, (s->lat[i] - lat0) * ky));
        pen = 1;
    }
    fputs("\"/>\n", f);
    for (long i = 0; i < s->n; i++)
        if (s->in_vrs[i] == 1 && isfinite(s->lat[i]) && isfinite(s->lon[i]))
            fprintf(f, "<circle class=\"in-vrs\" cx=\"%.1f\" cy=\"%.1f\" r=\"2.5\" fill=\"#d7191c\"/>\n",
                    svg_chart_x(&c, (s->lon[i] - lon0) * kx), svg_chart_y(&c, (s->lat[i] - lat0) * ky));
    for (int i = 0; i < n_e; i++) {
        if (!isfinite(e[i].lat) || !isfinite(e[i].lon)) continue;
        double x = svg_chart_x(&c, (e[i].lon - lon0) * kx), y = svg_chart_y(&c, (e[i].lat - lat0) * ky);
        fprintf(f, "<path class=\"event-mark\" d=\"M%.1f %.1fl-6 -12h12z\" fill=\"%s\" "
                "stroke=\"#000\"><title>", x, y, level_colour(&e[i]));
        svg_text(f, e[i].definition);
        fprintf(f, " at %.1f s</title></path>\n", e[i].t_peak);
    }
    fprintf(f, "<circle class=\"start\" cx=\"%.1f\" cy=\"%.1f\" r=\"5\" fill=\"none\" "
            "stroke=\"#000\" stroke-width=\"2\"/>\n", svg_chart_x(&c, 0), svg_chart_y(&c, 0));
    svg_chart_clip_end(f);
    svg_legend(f, &c, 0, "<line x1=\"0\" y1=\"0\" x2=\"20\" y2=\"0\" stroke=\"#2b83ba\" "
               "stroke-width=\"1.5\"/>", "track");
    svg_legend(f, &c, 1, "<circle cx=\"10\" cy=\"0\" r=\"5\" fill=\"none\" stroke=\"#000\" "
               "stroke-width=\"2\"/>", "first position");
    svg_legend(f, &c, 2, "<circle cx=\"10\" cy=\"0\" r=\"3\" fill=\"#d7191c\"/>", "sample inside VRS");
    svg_legend(f, &c, 3, "<path d=\"M10 6l-6 -12h12z\" fill=\"#d7191c\" stroke=\"#000\"/>",
               "event peak (colour: level)");
    fputs("</g>\n", f);
    svg_end(f);
}

/* ------------------------------------------------------------ pages */

/* A peak in customary units where there is one (quantity and unit known). */
static void td_peak(FILE *f, const event *e)
{
    fputs("<td class=\"n\">", f);
    if (isfinite(e->peak)) {
        const char *to = NULL, *q = e->quantity ? e->quantity : "";
        const char *u = e->unit ? e->unit : "";
        if (strcmp(u, "m/s") == 0)
            to = strcmp(q, "vx") == 0 || strcmp(q, "ias") == 0 || strcmp(q, "tas") == 0
                 || strcmp(q, "ground_speed") == 0 ? "kt" : "ft/min";
        else if (strcmp(u, "m") == 0) to = "ft";
        else if (strcmp(u, "rad") == 0) to = "deg";
        else if (strcmp(u, "rad/s") == 0) to = "deg/s";
        else if (strcmp(u, "1") == 0 && (strcmp(q, "rotor_speed") == 0 || strcmp(q, "torque") == 0))
            to = "%";
        double v;
        if (to && unit_convert(e->peak, unit_find(u), unit_find(to), &v) == 0) {
            fprintf(f, "%.4g ", v);
            svg_text(f, to);
        } else {
            fprintf(f, "%.4g", e->peak);
            if (*u && strcmp(u, "1") != 0) {
                fputc(' ', f);
                svg_text(f, u);
            }
        }
    }
    fputs("</td>", f);
}

static void events_table(FILE *f, const event *e, int n)
{
    if (n == 0) {
        fputs("<p class=\"events-none\">No events (detect them first: SELECT hfdm_detect(), see README.md).</p>\n", f);
        return;
    }
    fputs("<table class=\"events\"><thead><tr><th>definition</th><th>description</th>"
          "<th>level</th><th>start [s]</th><th>end [s]</th><th>duration [s]</th>"
          "<th>samples</th><th>peak</th><th>peak at [s]</th><th>latitude [deg]</th>"
          "<th>longitude [deg]</th><th>review</th></tr></thead>\n<tbody>\n", f);
    for (int i = 0; i < n; i++) {
        char cls[40];
        if (e[i].level_int) snprintf(cls, sizeof cls, "level%d", e[i].level_int);
        else svg_safe_name(cls, sizeof cls, e[i].level ? e[i].level : "");
        fprintf(f, "<tr class=\"event %s\">", cls);
        td_text(f, e[i].definition);
        td_text(f, e[i].description);
        td_text(f, e[i].level);
        td(f, "%.1f", e[i].t_start);
        td(f, "%.1f", e[i].t_end);
        td(f, "%.1f", e[i].t_end - e[i].t_start);
        td(f, "%.0f", (double)e[i].samples);
        td_peak(f, &e[i]);
        td(f, "%.1f", e[i].t_peak);
        td(f, "%.6f", e[i].lat);
        td(f, "%.6f", e[i].lon);
        td_text(f, e[i].review);
        fputs("</tr>\n", f);
    }
    fputs("</tbody></table>\n", f);
}

typedef struct {
    long id;
    char *name, *base;  /* base: the file name without extension */
    char *vehicle, *date;
    double duration;
    int events, by_level[4];    /* by_level[0]: other levels */
    long in_vrs;
} flight_row;

static void summary_row(FILE *f, const char *what, const char *fmt, double v)
{
    fprintf(f, "<tr><th>%s</th>", what);
    td(f, fmt, v);
    fputs("</tr>\n", f);
}

static int flight_summary(FILE *f, sqlite3 *db, flight_row *fr, const samples *s, double vh_med,
                          double vh_lo, double vh_hi)
{
    sqlite3_stmt *st;
    if (sqlite3_prepare_v2(db,
            "SELECT name, vehicle, tail, date, origin, destination, samples, masked, t_first, "
            "t_last, duration, max_pressure_altitude, max_height_agl, max_ias, "
            "min_vertical_speed, max_abs_roll FROM flight_summary WHERE flight = ?", -1, &st,
            NULL) != SQLITE_OK)
        return -1;
    sqlite3_bind_int64(st, 1, fr->id);
    if (sqlite3_step(st) != SQLITE_ROW) {
        sqlite3_finalize(st);
        return -1;
    }
    static const char *const text_rows[] = {"name", "vehicle", "tail", "date (UTC)", "origin",
                                            "destination"};
    fputs("<table class=\"summary\">\n", f);
    for (int k = 0; k < 6; k++) {
        fprintf(f, "<tr><th>%s</th>", text_rows[k]);
        td_text(f, (const char *)sqlite3_column_text(st, k));
        fputs("</tr>\n", f);
    }
    summary_row(f, "events", "%.0f", (double)fr->events);
    summary_row(f, "samples inside VRS", "%.0f", (double)fr->in_vrs);
    summary_row(f, "samples", "%.0f", num_col(st, 6));
    summary_row(f, "masked values", "%.0f", num_col(st, 7));
    summary_row(f, "first sample [s]", "%.1f", num_col(st, 8));
    summary_row(f, "last sample [s]", "%.1f", num_col(st, 9));
    summary_row(f, "duration [min]", "%.1f", num_col(st, 10) / 60);
    fputs("</table>\n<table class=\"summary\">\n", f);
    summary_row(f, "max pressure altitude [ft]", "%.0f", num_col(st, 11) * M_TO_FT);
    summary_row(f, "max radio height [ft]", "%.0f", num_col(st, 12) * M_TO_FT);
    summary_row(f, "max IAS [kt]", "%.1f", num_col(st, 13) * MS_TO_KT);
    summary_row(f, "max descent rate [ft/min]", "%.0f", -num_col(st, 14) * MS_TO_FPM);
    summary_row(f, "max |roll| [deg]", "%.1f", num_col(st, 15) * 180 / M_PI);
    summary_row(f, "hover induced velocity vh, median [ft/min]", "%.0f", vh_med);
    summary_row(f, "vh, lowest [ft/min]", "%.0f", vh_lo);
    summary_row(f, "vh, highest [ft/min]", "%.0f", vh_hi);
    fputs("</table>\n", f);
    sqlite3_finalize(st);
    (void)s;
    return 0;
}

static int write_kml(sqlite3 *db, const char *path, long flight, char *err, size_t err_len)
{
    sqlite3_stmt *st;
    if (sqlite3_prepare_v2(db, "SELECT kml FROM flight_kml WHERE flight = ?", -1, &st, NULL)
        != SQLITE_OK) {
        snprintf(err, err_len, "no KML: %s", sqlite3_errmsg(db));
        return -1;
    }
    sqlite3_bind_int64(st, 1, flight);
    int rc = -1;
    if (sqlite3_step(st) == SQLITE_ROW) {
        FILE *f = fopen(path, "w");
        if (f) {
            fwrite(sqlite3_column_blob(st, 0), 1, (size_t)sqlite3_column_bytes(st, 0), f);
            rc = fclose(f) == 0 ? 0 : -1;
        }
        if (rc) snprintf(err, err_len, "cannot write %.1200s: %s", path, strerror(errno));
    } else {
        snprintf(err, err_len, "no KML: %s", sqlite3_errmsg(db));
    }
    sqlite3_finalize(st);
    return rc;
}

static int flight_page(const report *r, flight_row *fr)
{
    char err[1600], path[1200];
    samples s;
    event *e = NULL;
    int n_e = 0;
    if (read_samples(r->db, fr->id, &s, err, sizeof err)
        || read_events(r->db, fr->id, &e, &n_e, err, sizeof err)) {
        fprintf(stderr, "hfdm-report: flight %ld '%s': %s\n", fr->id, fr->name, err);
        samples_free(&s);
        return -1;
    }
    fr->events = n_e;
    for (int i = 0; i < n_e; i++)
        fr->by_level[e[i].level_int >= 1 && e[i].level_int <= 3 ? e[i].level_int : 0]++;
    for (long i = 0; i < s.n; i++) fr->in_vrs += s.in_vrs[i] == 1;
    double vh_med, vh_lo, vh_hi;
    if (stats(s.vh, s.n, &vh_med, &vh_lo, &vh_hi)) {
        samples_free(&s);
        events_free(e, n_e);
        return -1;
    }
    int status = 0;
    snprintf(path, sizeof path, "%s/%s.kml", r->out, fr->base);
    int have_kml = write_kml(r->db, path, fr->id, err, sizeof err) == 0;
    if (!have_kml) {
        fprintf(stderr, "hfdm-report: flight '%s': %s\n", fr->name, err);
        status = -1;
    }
    snprintf(path, sizeof path, "%s/%s.html", r->out, fr->base);
    FILE *f = fopen(path, "w");
    if (!f) {
        fprintf(stderr, "hfdm-report: cannot write %s: %s\n", path, strerror(errno));
        samples_free(&s);
        events_free(e, n_e);
        return -1;
    }
    char title[300];
    snprintf(title, sizeof title, "Flight %s", fr->name);
    html_begin(f, title);
    fputs("<p><a href=\"index.html\">fleet</a></p>\n<h1>", f);
    svg_text(f, title);
    fputs("</h1>\n<h2>Summary</h2>\n", f);
    flight_summary(f, r->db, fr, &s, vh_med, vh_lo, vh_hi);
    fputs("<h2>Events</h2>\n", f);
    events_table(f, e, n_e);
    fputs("<h2>Vortex ring state</h2>\n<figure id=\"fig5\">\n", f);
    fig_speeds(f, r->db, &s, vh_med, vh_lo, vh_hi);
    fputs("<figcaption>Vertical speed against air-relative horizontal speed (view "
          "sample_derived: TAS, else IAS corrected for density, else ground speed). "
          "The shaded band is Johnson's VRS region for the flight's <b>median</b> hover "
          "induced velocity vh (dotted: for its lowest and highest vh); the red samples are "
          "those inside the region for their <b>own</b> vh (in_vrs, with the mass and "
          "density of that sample), so one may lie just outside the band drawn. The dashed "
          "box is the traditional rule (descent above 300 ft/min below 30 kt; it also asks "
          "for torque above 20 %). After the paper's Fig. 5.</figcaption>\n</figure>\n", f);
    fputs("<figure id=\"fig6\">\n", f);
    fig_profile(f, &s);
    fputs("<figcaption>Altitude (pressure altitude, else ground elevation plus radio "
          "height) and ground elevation against time; shaded in red the VRS segments "
          "(runs of samples inside VRS). After the paper's Fig. 6.</figcaption>\n</figure>\n", f);
    fputs("<h2>Track</h2>\n<figure id=\"fig7\">\n", f);
    fig_track(f, &s, e, n_e);
    fputs("<figcaption>The track in plan view, km from the first position, with the "
          "samples inside VRS and the events at their peaks.", f);
    if (have_kml) {
        fputs(" For Google Earth (the paper's Fig. 7): <a class=\"kml\" href=\"", f);
        svg_text(f, fr->base);
        fputs(".kml\">", f);
        svg_text(f, fr->base);
        fputs(".kml</a> (track and events, styled by level).", f);
    }
    fputs("</figcaption>\n</figure>\n", f);
    html_end(f);
    if (fclose(f) != 0) {
        fprintf(stderr, "hfdm-report: cannot write %s: %s\n", path, strerror(errno));
        status = -1;
    } else if (!r->quiet) {
        printf("%s (%d events, %ld samples inside VRS)\n", path, n_e, fr->in_vrs);
    }
    samples_free(&s);
    events_free(e, n_e);
    return status;
}

/* ------------------------------------------------------------ fleet page */

static void rates_table(FILE *f, const report *r)
{
    char *sql = sqlite3_mprintf(
        "WITH chosen AS (SELECT f.id, f.t_last - f.t_first AS duration FROM flight f WHERE "
        FLIGHT_FILTER "), hours AS (SELECT sum(duration) / 3600.0 AS h FROM chosen) "
        "SELECT e.definition, d.description, %s, count(*), count(DISTINCT e.flight), "
        "100.0 * count(*) / hours.h, e.level FROM event e JOIN chosen c ON c.id = e.flight "
        "LEFT JOIN event_definition d ON d.name = e.definition, hours "
        "WHERE e.review <> 'false alarm' GROUP BY e.definition, e.level "
        "ORDER BY e.level DESC, e.definition", level_expr(r->db));
    sqlite3_stmt *st = NULL;
    int rc = sql ? sqlite3_prepare_v2(r->db, sql, -1, &st, NULL) : SQLITE_NOMEM;
    sqlite3_free(sql);
    if (rc != SQLITE_OK) {
        fputs("<p class=\"note\">No event rates: ", f);
        svg_text(f, sqlite3_errmsg(r->db));
        fputs("</p>\n", f);
        return;
    }
    bind_filter(st, r);
    fputs("<table class=\"rates\"><thead><tr><th>definition</th><th>description</th>"
          "<th>level</th><th>events</th><th>flights with it</th>"
          "<th>per 100 flight hours</th></tr></thead>\n<tbody>\n", f);
    while (sqlite3_step(st) == SQLITE_ROW) {
        event e = {0};
        e.level_int = sqlite3_column_type(st, 6) == SQLITE_INTEGER ? sqlite3_column_int(st, 6) : 0;
        char cls[40];
        if (e.level_int) snprintf(cls, sizeof cls, "level%d", e.level_int);
        else svg_safe_name(cls, sizeof cls, (const char *)sqlite3_column_text(st, 6) ?
                           (const char *)sqlite3_column_text(st, 6) : "");
        fprintf(f, "<tr class=\"rate %s\">", cls);
        for (int c = 0; c < 3; c++) td_text(f, (const char *)sqlite3_column_text(st, c));
        td(f, "%.0f", num_col(st, 3));
        td(f, "%.0f", num_col(st, 4));
        td(f, "%.1f", num_col(st, 5));
        fputs("</tr>\n", f);
    }
    fputs("</tbody></table>\n", f);
    sqlite3_finalize(st);
}

static int fleet_page(const report *r, const flight_row *fl, int n)
{
    char path[1200];
    snprintf(path, sizeof path, "%s/index.html", r->out);
    FILE *f = fopen(path, "w");
    if (!f) {
        fprintf(stderr, "hfdm-report: cannot write %s: %s\n", path, strerror(errno));
        return -1;
    }
    double hours = 0;
    for (int i = 0; i < n; i++) hours += isfinite(fl[i].duration) ? fl[i].duration / 3600 : 0;
    html_begin(f, "Fleet report");
    fprintf(f, "<h1>Fleet report</h1>\n<p>%d flight%s, %.2f flight hours (first to last "
            "sample).</p>\n<h2>Event rates</h2>\n", n, n == 1 ? "" : "s", hours);
    rates_table(f, r);
    fputs("<p class=\"note\">Events of table event per 100 flight hours of the flights "
          "below, by definition and level; events reviewed as false alarms are left "
          "out.</p>\n<h2>Flights</h2>\n<table class=\"flights\"><thead><tr><th>flight</th>"
          "<th>vehicle</th><th>date</th><th>duration [min]</th><th>events</th>"
          "<th>level 3</th><th>level 2</th><th>level 1</th><th>other levels</th>"
          "<th>samples inside VRS</th></tr></thead>\n<tbody>\n", f);
    for (int i = 0; i < n; i++) {
        fputs("<tr class=\"flight\"><td><a href=\"", f);
        svg_text(f, fl[i].base);
        fputs(".html\">", f);
        svg_text(f, fl[i].name);
        fputs("</a></td>", f);
        td_text(f, fl[i].vehicle);
        td_text(f, fl[i].date);
        td(f, "%.1f", fl[i].duration / 60);
        td(f, "%.0f", fl[i].events);
        for (int l = 3; l >= 0; l--) td(f, "%.0f", fl[i].by_level[l]);
        td(f, "%.0f", (double)fl[i].in_vrs);
        fputs("</tr>\n", f);
    }
    fputs("</tbody></table>\n", f);
    html_end(f);
    if (fclose(f) != 0) {
        fprintf(stderr, "hfdm-report: cannot write %s: %s\n", path, strerror(errno));
        return -1;
    }
    if (!r->quiet) printf("%s (%d flight%s)\n", path, n, n == 1 ? "" : "s");
    return 0;
}

/* ------------------------------------------------------------ main */

/* The extension next to this program: DIR/hfdm for argv[0] DIR/hfdm-report. */
static void default_ext(char *out, size_t n, const char *argv0)
{
    const char *slash = strrchr(argv0, '/');
    if (slash) snprintf(out, n, "%.*s/hfdm", (int)(slash - argv0), argv0);
    else snprintf(out, n, "hfdm");
}

static sqlite3 *open_db(const char *path, const char *ext)
{
    sqlite3 *db;
    char *msg = NULL;
    if (sqlite3_open_v2(path, &db, SQLITE_OPEN_READONLY, NULL) != SQLITE_OK) {
        fprintf(stderr, "hfdm-report: cannot open %s: %s\n", path, sqlite3_errmsg(db));
        sqlite3_close(db);
        return NULL;
    }
    sqlite3_db_config(db, SQLITE_DBCONFIG_ENABLE_LOAD_EXTENSION, 1, NULL);
    if (sqlite3_load_extension(db, ext, NULL, &msg) != SQLITE_OK) {
        fprintf(stderr, "hfdm-report: cannot load the hfdm extension %s: %s (see --ext)\n", ext,
                msg ? msg : sqlite3_errmsg(db));
        sqlite3_free(msg);
        sqlite3_close(db);
        return NULL;
    }
    sqlite3_db_config(db, SQLITE_DBCONFIG_ENABLE_LOAD_EXTENSION, 0, NULL);
    if (sqlite3_exec(db, "SELECT flight, definition, level, t_start, t_end, samples, peak, "
                     "t_peak, lat, lon, review FROM event LIMIT 0; "
                     "SELECT id, name, t_first, t_last FROM flight LIMIT 0", NULL, NULL, NULL)
        != SQLITE_OK) {
        fprintf(stderr, "hfdm-report: %s is not an hfdm database (%s)\n", path, sqlite3_errmsg(db));
        sqlite3_close(db);
        return NULL;
    }
    return db;
}

/* The chosen flights, with their file names; the number, or -1. */
static int read_flights(const report *r, flight_row **out)
{
    sqlite3_stmt *st;
    if (sqlite3_prepare_v2(r->db, "SELECT f.id, f.name, f.vehicle, f.date, f.t_last - f.t_first "
                           "FROM flight f WHERE " FLIGHT_FILTER " ORDER BY f.id", -1, &st, NULL)
        != SQLITE_OK) {
        fprintf(stderr, "hfdm-report: %s\n", sqlite3_errmsg(r->db));
        return -1;
    }
    bind_filter(st, r);
    flight_row *fl = NULL;
    int n = 0, cap = 0;
    while (sqlite3_step(st) == SQLITE_ROW) {
        if (n == cap) {
            cap = cap ? 2 * cap : 16;
            flight_row *p = realloc(fl, sizeof *p * (size_t)cap);
            if (!p) break;
            fl = p;
        }
        flight_row *v = &fl[n++];
        memset(v, 0, sizeof *v);
        v->id = sqlite3_column_int64(st, 0);
        v->name = dup_col(st, 1);
        v->vehicle = dup_col(st, 2);
        v->date = dup_col(st, 3);
        v->duration = num_col(st, 4);
        char safe[200], base[260];
        svg_safe_name(safe, sizeof safe, v->name ? v->name : "");
        snprintf(base, sizeof base, "%ld-%s", v->id, safe);
        v->base = malloc(strlen(base) + 1);
        if (v->base) strcpy(v->base, base);
    }
    sqlite3_finalize(st);
    *out = fl;
    return n;
}

int main(int argc, char **argv)
{
    static const struct option opts[] = {
        {"db", required_argument, NULL, 'd'}, {"out", required_argument, NULL, 'o'},
        {"flight", required_argument, NULL, 'f'}, {"ext", required_argument, NULL, 'e'},
        {"quiet", no_argument, NULL, 'q'}, {"help", no_argument, NULL, 'h'}, {0, 0, 0, 0}};
    const char *db_path = NULL, *ext = NULL;
    const char *flights[MAX_FLIGHTS_ARG + 1];
    int n_flights = 0, c;
    report r = {0};
    while ((c = getopt_long(argc, argv, "qh", opts, NULL)) != -1) {
        switch (c) {
        case 'd': db_path = optarg; break;
        case 'o': r.out = optarg; break;
        case 'e': ext = optarg; break;
        case 'q': r.quiet = 1; break;
        case 'f':
            if (n_flights == MAX_FLIGHTS_ARG) {
                fprintf(stderr, "hfdm-report: at most %d --flight options\n", MAX_FLIGHTS_ARG);
                return 2;
            }
            flights[n_flights++] = optarg;
            break;
        case 'h': fputs(usage_text, stdout); return 0;
        default: fputs("hfdm-report: see hfdm-report --help\n", stderr); return 2;
        }
    }
    if (optind < argc) {
        fprintf(stderr, "hfdm-report: unexpected argument '%s' (see hfdm-report --help)\n",
                argv[optind]);
        return 2;
    }
    if (!db_path || !r.out) {
        fputs("hfdm-report: --db and --out are required (see hfdm-report --help)\n", stderr);
        return 2;
    }
    flights[n_flights] = NULL;
    r.flights = n_flights ? flights : NULL;
    char ext_buf[1100];
    if (!ext) {
        default_ext(ext_buf, sizeof ext_buf, argv[0]);
        ext = ext_buf;
    }
    r.db = open_db(db_path, ext);
    if (!r.db) return 2;
    if (mkdir(r.out, 0777) != 0 && errno != EEXIST) {
        fprintf(stderr, "hfdm-report: cannot make %s: %s\n", r.out, strerror(errno));
        sqlite3_close(r.db);
        return 2;
    }
    flight_row *fl = NULL;
    int n = read_flights(&r, &fl), status = n < 0 ? 2 : 0;
    if (n == 0) {
        if (r.flights) fprintf(stderr, "hfdm-report: no such flight in %s\n", db_path);
        else fprintf(stderr, "hfdm-report: %s holds no flight\n", db_path);
        status = 2;
    }
    for (int i = 0; i < n; i++)
        if (flight_page(&r, &fl[i])) status = 1;
    if (n > 0 && fleet_page(&r, fl, n)) status = 1;
    for (int i = 0; i < n; i++) {
        free(fl[i].name);
        free(fl[i].base);
        free(fl[i].vehicle);
        free(fl[i].date);
    }
    free(fl);
    sqlite3_close(r.db);
    return status;
}
