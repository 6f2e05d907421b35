/*
** test_units.c: unit conversion against defined factors and known readings.
*/
#include <math.h>
#include <string.h>

#include "check.h"
#include "units.h"

static double conv(double x, const char *from, const char *to)
{
    double y = NAN;
    const hfdm_unit *a = unit_find(from), *b = unit_find(to);
    if (!a || !b || unit_convert(x, a, b, &y) != UNIT_OK) return NAN;
    return y;
}

static int code(double x, const char *from, const char *to)
{
    double y;
    return unit_convert(x, unit_find(from), unit_find(to), &y);
}

int main(void)
{
    /* Defined factors (exact up to rounding). */
    CHECK_NEAR(conv(1, "ft", "m"), 0.3048, 1e-15, "1 ft = 0.3048 m");
    CHECK_NEAR(conv(1, "NM", "m"), 1852, 1e-12, "1 NM = 1852 m");
    CHECK_NEAR(conv(1, "kt", "m/s"), 1852.0 / 3600, 1e-15, "1 kt = 1852/3600 m/s");
    CHECK_NEAR(conv(100, "kt", "km/h"), 185.2, 1e-12, "100 kt = 185.2 km/h");
    CHECK_NEAR(conv(1000, "ft/min", "m/s"), 5.08, 1e-13, "1000 ft/min = 5.08 m/s");
    CHECK_NEAR(conv(1, "ft/s", "ft/min"), 60, 1e-12, "1 ft/s = 60 ft/min");
    CHECK_NEAR(conv(1, "lb", "kg"), 0.45359237, 1e-15, "1 lb = 0.45359237 kg");
    CHECK_NEAR(conv(1, "lbf", "N"), 4.4482216152605, 1e-12, "1 lbf = 4.4482216152605 N");
    CHECK_NEAR(conv(1, "daN", "N"), 10, 1e-14, "1 daN = 10 N");
    CHECK_NEAR(conv(29.92, "inHg", "hPa"), 1013.2076, 1e-4, "29.92 inHg = 1013.2076 hPa");
    CHECK_NEAR(conv(1013.25, "hPa", "Pa"), 101325, 1e-9, "1013.25 hPa = 101325 Pa");
    CHECK_NEAR(conv(1013.25, "mbar", "hPa"), 1013.25, 1e-12, "1 mbar = 1 hPa");
    CHECK_NEAR(conv(101.325, "kPa", "Pa"), 101325, 1e-9, "1 kPa = 1000 Pa");
    CHECK_NEAR(conv(1, "psi", "Pa"), 6894.757293168361, 1e-8, "1 psi = 6894.757293168 Pa");
    CHECK_NEAR(conv(14.6959487755, "psi", "Pa"), 101325, 1e-4, "14.6959 psi = 1 atm");
    CHECK_NEAR(conv(180, "deg", "rad"), M_PI, 1e-15, "180 deg = pi rad");
    CHECK_NEAR(conv(1, "rad/s", "deg/s"), 180 / M_PI, 1e-12, "1 rad/s = 57.2958 deg/s");
    CHECK_NEAR(conv(424, "rpm", "rad/s"), 44.4012, 1e-4, "424 rpm = 44.40 rad/s (Bo105 rotor)");
    CHECK_NEAR(conv(1, "km", "NM"), 1000.0 / 1852, 1e-15, "1 km = 0.5400 NM");

    /* Ratios: 1 % = 0.01. */
    CHECK_NEAR(conv(100, "%", "1"), 1, 1e-15, "100 %% = 1");
    CHECK_NEAR(conv(0.97, "1", "%"), 97, 1e-12, "0.97 = 97 %%");

    /* Temperatures: affine, absolute readings. */
    CHECK_NEAR(conv(15, "degC", "K"), 288.15, 1e-12, "15 degC = 288.15 K");
    CHECK_NEAR(conv(-40, "degC", "degF"), -40, 1e-12, "-40 degC = -40 degF");
    CHECK_NEAR(conv(212, "degF", "degC"), 100, 1e-12, "212 degF = 100 degC");
    CHECK_NEAR(conv(32, "degF", "K"), 273.15, 1e-12, "32 degF = 273.15 K");
    CHECK_NEAR(conv(0, "K", "degF"), -459.67, 1e-12, "0 K = -459.67 degF");
    CHECK(code(-273.16, "degC", "K") == UNIT_BELOW_ZERO, "-273.16 degC is below absolute zero");
    CHECK(code(-460, "degF", "degF") == UNIT_BELOW_ZERO, "-460 degF below absolute zero, same unit");
    CHECK(code(-1, "K", "degC") == UNIT_BELOW_ZERO, "-1 K refused");
    CHECK(code(-273.15, "degC", "K") == UNIT_OK, "absolute zero itself is allowed");

    /* Round trips through every unit of a dimension. */
    int n, worst_ok = 1;
    const hfdm_unit *t = unit_table(&n);
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) {
            double y, z;
            if (t[i].dim != t[j].dim) continue;
            if (unit_convert(300.0, &t[i], &t[j], &y) != UNIT_OK ||
                unit_convert(y, &t[j], &t[i], &z) != UNIT_OK || fabs(z - 300.0) > 1e-10)
                worst_ok = 0;
        }
    CHECK(worst_ok, "300 in any unit converts to any unit of its dimension and back");

    /* Dimensions do not mix; non-finite input is refused. */
    CHECK(code(1, "kt", "ft") == UNIT_INCOMPATIBLE, "kt to ft is incompatible");
    CHECK(code(1, "%", "deg") == UNIT_INCOMPATIBLE, "%% to deg is incompatible");
    CHECK(code(1, "rpm", "%") == UNIT_INCOMPATIBLE, "rpm to %% is incompatible");
    CHECK(code(NAN, "kt", "m/s") == UNIT_NOT_FINITE, "NaN refused");
    CHECK(code(INFINITY, "kt", "m/s") == UNIT_NOT_FINITE, "infinity refused");
    CHECK(code(1e308, "NM", "m") == UNIT_NOT_FINITE, "overflow to infinity refused");
    CHECK(isnan(unit_to_si(NAN, unit_find("m"))), "unit_to_si(NaN) is NaN");
    CHECK(isnan(unit_to_si(-300, unit_find("degC"))), "unit_to_si below absolute zero is NaN");
    CHECK_NEAR(unit_from_si(5.08, unit_find("fpm")), 1000, 1e-10, "unit_from_si(5.08 m/s, fpm)");

    /* Names: exact and case-sensitive, aliases documented in units.h. */
    CHECK(unit_find("furlong") == NULL, "unknown unit");
    CHECK(unit_find("KT") == NULL, "names are case-sensitive");
    CHECK(unit_find("") == NULL && unit_find(NULL) == NULL, "empty and NULL names");
    CHECK(unit_find("knots") == unit_find("kt") && unit_find("kts") == unit_find("kt"), "knots alias");
    CHECK(unit_find("fpm") == unit_find("ft/min"), "fpm alias");
    CHECK(unit_find("\xc2\xb0" "C") == unit_find("degC"), "degree sign alias");
    CHECK(strcmp(unit_find("percent")->name, "%") == 0, "canonical name of an alias");
    CHECK(unit_si(UNIT_PRESSURE) == unit_find("Pa"), "SI unit of pressure is Pa");
    CHECK(strcmp(unit_dimension_name(unit_find("deg/s")->dim), "angular rate") == 0, "dimension names");
    return CHECK_DONE();
}
