/*
 * aefin offline: the flutter and LCO sections of a case file (INI), for
 * `aefin flutter` and `aefin lco`. Every key is optional.
 *
 *   [flutter]  density (kg/m^3, default 1.225: sea level), or altitude
 *              (m; the standard atmosphere's density there, aefin/
 *              atmosphere.h; not both); speed_min, speed_max (velocity;
 *              the p-k speeds and the plots' range; default 0: from the
 *              k-method's flutter point, 0.3 to 1.5 times it),
 *              speed_count (p-k speeds, default 200, at most 20000: each
 *              solves every mode's p-k; a finer sweep takes a narrower
 *              speed range), k_count (k-method
 *              reduced frequencies over the GAF table, geometric, default
 *              150: they only bracket the crossings, which root finding on
 *              the interpolated GAFs then locates),
 *              g_struct (structural damping g, default 0), root_stiffness
 *              (N*m/rad; default the fin case's [root] k_theta), tol
 *              (iterative v-g's relative frequency change, default 0.01),
 *              max_iter (default 30), sweep_max (largest K/K_theta of the
 *              root-stiffness sweep, default 3), sweep_count (default 31),
 *              matched (0 or 1: also the flutter speed over altitude and
 *              the altitude where it matches the GAFs' Mach number),
 *              altitude_max (m, default 20000)
 *   [lco]      amplitude_max (largest A/delta, > 1, default 20),
 *              amplitude_count (default 100)
 * Errors "FILE:LINE: [section] key: reason" in err.
 */
#ifndef AEFIN_CASE_FLUTTER_H
#define AEFIN_CASE_FLUTTER_H

#include <stddef.h>

#include "aefin/rt/status.h"

typedef struct aef_case_flutter {
    double rho;               /* kg/m^3 */
    double altitude;          /* m, < 0 when not given */
    double speed_min, speed_max;  /* m/s, 0: automatic */
    unsigned speed_count, k_count;
    double g_struct;
    double root_stiffness;    /* N m/rad, < 0 when not given */
    double tol;
    unsigned max_iter;
    double sweep_max;
    unsigned sweep_count;
    int matched;
    double altitude_max;      /* m */
    double amplitude_max;
    unsigned amplitude_count;
} aef_case_flutter_t;

/* AEF_OK (defaults for what the file does not give), AEF_ERR_IO,
 * AEF_ERR_PARSE (message in err), AEF_ERR_NULL. */
aef_status_t aef_case_flutter_load(const char *path, aef_case_flutter_t *c, char *err,
                                   size_t err_len);

#endif /* AEFIN_CASE_FLUTTER_H */
