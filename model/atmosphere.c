/*
** atmosphere.c: the International Standard Atmosphere (see atmosphere.h).
*/
#include "atmosphere.h"

#include <math.h>

#define ISA_LAPSE 0.0065        /* troposphere lapse rate [K/m] */
#define ISA_R 287.05287         /* gas constant of dry air [J/(kg K)] */
#define ISA_H_TROPO 11000.0     /* tropopause [m] */

void isa_at(double h, double dT, isa_state *out)
{
    const double n = ISA_G0 / (ISA_LAPSE * ISA_R);
    double t_std, p;
    if (h <= ISA_H_TROPO) {
        t_std = ISA_T0 - ISA_LAPSE * h;
        p = ISA_P0 * pow(t_std / ISA_T0, n);
    } else {
        double t11 = ISA_T0 - ISA_LAPSE * ISA_H_TROPO;
        double p11 = ISA_P0 * pow(t11 / ISA_T0, n);
        t_std = t11;
        p = p11 * exp(-ISA_G0 * (h - ISA_H_TROPO) / (ISA_R * t11));
    }
    out->temperature = t_std + dT;
    out->pressure = p;
    out->density = p / (ISA_R * out->temperature);
}

double isa_pressure_altitude(double pressure)
{
    const double n = ISA_G0 / (ISA_LAPSE * ISA_R);
    double t11 = ISA_T0 - ISA_LAPSE * ISA_H_TROPO;
    double p11 = ISA_P0 * pow(t11 / ISA_T0, n);
    if (pressure >= p11) return (ISA_T0 / ISA_LAPSE) * (1 - pow(pressure / ISA_P0, 1 / n));
    return ISA_H_TROPO - ISA_R * t11 / ISA_G0 * log(pressure / p11);
}
