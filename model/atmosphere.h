/*
** atmosphere.h: the International Standard Atmosphere (troposphere and the
** lower stratosphere, ICAO Doc 7488), with an optional temperature offset.
**
** Altitudes are geopotential heights above mean sea level [m]; SI units.
*/
#ifndef HFDM_ATMOSPHERE_H
#define HFDM_ATMOSPHERE_H

#define ISA_RHO0 1.225      /* sea-level density [kg/m^3] */
#define ISA_P0 101325.0     /* sea-level pressure [Pa] */
#define ISA_T0 288.15       /* sea-level temperature [K] */
#define ISA_G0 9.80665      /* standard gravity [m/s^2] */

typedef struct {
    double temperature;   /* [K] */
    double pressure;      /* [Pa] */
    double density;       /* [kg/m^3] */
} isa_state;

/* The ISA at altitude h [m] with the temperature offset dT [K] (ISA+dT:
** the pressure follows the standard column, the density the warmer air). */
void isa_at(double h, double dT, isa_state *out);

/* The pressure altitude [m] of a static pressure [Pa]. */
double isa_pressure_altitude(double pressure);

#endif
