/*
** check.h: the few macros the C unit tests share.
**
** Every check prints one TAP-style line ("ok - what" or "not ok - what ...")
** that tests/run counts; a test program exits non-zero if any check failed.
*/
#ifndef HFDM_CHECK_H
#define HFDM_CHECK_H

#include <math.h>
#include <stdio.h>

static int check_failures;

/* A condition that must hold. */
#define CHECK(cond, ...) check_report((cond), #cond, __FILE__, __LINE__, __VA_ARGS__)

/* |got - want| <= tol, printing both numbers when it fails. */
#define CHECK_NEAR(got, want, tol, ...) \
    check_near((got), (want), (tol), __FILE__, __LINE__, __VA_ARGS__)

#include <stdarg.h>

static void check_vline(int ok, const char *file, int line, const char *fmt, va_list ap)
{
    printf("%s - ", ok ? "ok" : "not ok");
    vprintf(fmt, ap);
    if (!ok) printf("  (%s:%d)", file, line);
    printf("\n");
    if (!ok) check_failures++;
}

static __attribute__((unused, format(printf, 5, 6)))
int check_report(int ok, const char *expr, const char *file, int line, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    check_vline(ok, file, line, fmt, ap);
    va_end(ap);
    if (!ok) printf("#   failed: %s\n", expr);
    return ok;
}

static __attribute__((unused, format(printf, 6, 7)))
int check_near(double got, double want, double tol, const char *file, int line,
               const char *fmt, ...)
{
    int ok = isfinite(got) && fabs(got - want) <= tol;
    va_list ap;
    va_start(ap, fmt);
    check_vline(ok, file, line, fmt, ap);
    va_end(ap);
    if (!ok) printf("#   got %.10g, want %.10g, tolerance %.3g\n", got, want, tol);
    return ok;
}

/* The exit status of a test program. */
#define CHECK_DONE() (check_failures ? 1 : 0)

#endif
