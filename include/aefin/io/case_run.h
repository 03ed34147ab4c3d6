/*
 * aefin offline: the [run] section of a case file, what `aefin run` needs
 * beyond the stages' own sections (INI; values with units as in
 * aefin/io/units.h, SI without; every key optional). A speed given as 0 (the
 * default) is set by the run from the linear flutter speed U_f it found:
 *   k_theta_table     root stiffnesses of the FM-vs-direct table (the
 *                     reference paper's Table 2), comma separated, each with
 *                     an optional unit; default the case's k_theta
 *   freeplay          half-gap of the root-spring model (angle; default the
 *                     [actuator] freeplay, else 1 mrad)
 *   dt                integrator step of the time stages (time, 1e-4 s)
 *   sim_speed         speed of the time response (velocity; default the
 *                     speed nearest 0.8 U_f at which the sweep below found
 *                     limit cycles up and down, else 0.8 U_f)
 *   sim_time          its length (time, 8 s)
 *   sweep_from, sweep_to, sweep_count
 *                     the runtime sweep of the root-spring model (velocity,
 *                     0.5 and 0.98 U_f; 2..200 speeds, 10)
 *   sweep_time        per speed (time, 8 s)
 *   sweep_amplitudes  starting joint amplitudes, half-gaps ("2"; rising,
 *                     at most 8)
 *   check_from, check_to, check_count
 *                     the runtime-against-CVODE sweep of the fin held by
 *                     its actuator (velocity, 0.85 and 0.99 times its
 *                     flutter speed with the dynamic stiffness; 2..50, 4)
 *   check_time        per speed (time, 2 s)
 * Errors as in aefin/io/case_fin.h: "FILE:LINE: [run] key: reason".
 */
#ifndef AEFIN_CASE_RUN_H
#define AEFIN_CASE_RUN_H

#include <stddef.h>

#include "aefin/rt/status.h"

#define AEF_RUN_MAX_KT 16
#define AEF_RUN_MAX_AMP 8

typedef struct aef_case_run {
    unsigned nkt;                       /* 0: the case's k_theta */
    double k_theta[AEF_RUN_MAX_KT];     /* N m/rad */
    double freeplay;                    /* rad; 0: not given */
    double dt;                          /* s */
    double sim_speed, sim_time;         /* m/s (0: derived), s */
    double sweep_from, sweep_to;        /* m/s (0: derived) */
    unsigned sweep_count;
    double sweep_time;                  /* s */
    unsigned namp;
    double amplitudes[AEF_RUN_MAX_AMP]; /* half-gaps */
    double check_from, check_to;        /* m/s (0: derived) */
    unsigned check_count;
    double check_time;                  /* s */
} aef_case_run_t;

/* AEF_OK (also without a [run] section: the defaults), AEF_ERR_IO,
 * AEF_ERR_PARSE (message in err), AEF_ERR_NULL. */
aef_status_t aef_case_run_load(const char *path, aef_case_run_t *r, char *err, size_t err_len);

#endif /* AEFIN_CASE_RUN_H */
