/*
 * aefin offline: the standard atmosphere (ISO 2533 / US 1976, to 32 km
 * geopotential altitude: troposphere lapse -6.5 K/km to 11 km, isothermal
 * 216.65 K to 20 km, +1 K/km to 32 km; sea level 288.15 K, 101325 Pa;
 * R = 287.05287 J/(kg K), gamma 1.4, g0 9.80665 m/s^2), for flutter at
 * matched flight conditions.
 */
#ifndef AEFIN_ATMOSPHERE_H
#define AEFIN_ATMOSPHERE_H

#include "aefin/rt/status.h"

typedef struct aef_atmosphere {
    double T;    /* K */
    double p;    /* Pa */
    double rho;  /* kg/m^3 */
    double a;    /* speed of sound, m/s */
} aef_atmosphere_t;

/* At altitude h (m, geopotential, 0..32000). AEF_ERR_RANGE outside. */
aef_status_t aef_atmosphere(double h, aef_atmosphere_t *out);

#endif /* AEFIN_ATMOSPHERE_H */
