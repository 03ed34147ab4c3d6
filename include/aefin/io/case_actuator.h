/*
 * aefin offline: the actuator sections of a case file (INI; values with
 * units as in aefin/io/units.h, SI without; '*' = required):
 *   [actuator]  the drive train of aefin/actuator/drive_train.h: Jm*, J1, J2, JL*
 *               (inertia, J1 and J2 default 0), Cm, c1, CL (rotational
 *               damping, default 0), Km, k1*, k*, KL (rotational
 *               stiffness, Km and KL default 0), N1*, N2* (reductions),
 *               freeplay (angle: the half-gap of the load-link
 *               transmission, default 0)
 *   [sweep]     the shaker tests: lever_arm* (length, from the load links'
 *               axis to the shaker), tests* (a list "F0-F1 Hz FORCE, ...",
 *               e.g. "5-500 Hz 23 kgf, 5-250 Hz 42 kgf"; at most
 *               AEF_CASE_MAX_TESTS), duration (time, default 10 s), sweep
 *               (linear or log, default linear), fs (frequency, default
 *               2048 Hz), noise_force (force, default 0.2 N rms),
 *               noise_angle (angle, default 5e-6 rad rms), seed (default 1),
 *               records (optional: the tests' recorded time series, CSV
 *               files as aefin actuator writes them, one per test in the
 *               order of tests, comma separated, relative to the case
 *               file's folder; with them the tests are read, not
 *               simulated)
 *   [identify]  unknowns (names of [actuator] keys, space separated,
 *               default "Jm Cm Km k JL CL"), bounds (factor b > 1: each
 *               unknown within [p/b, p b] of the case's value, default 100)
 * Other sections are left to the other readers. Errors as in
 * aefin/io/case_fin.h: "FILE:LINE: [section] key: reason".
 */
#ifndef AEFIN_CASE_ACTUATOR_H
#define AEFIN_CASE_ACTUATOR_H

#include <stddef.h>

#include "aefin/actuator/drive_train.h"

#define AEF_CASE_MAX_TESTS 16
#define AEF_CASE_PATH_MAX 512 /* bytes of a record's path, with the NUL */

typedef struct aef_case_actuator {
    aef_drive_train_t train;
    double arm, duration, fs, noise_force, noise_angle;
    unsigned long seed;
    int log;
    unsigned ntests;
    double f0[AEF_CASE_MAX_TESTS], f1[AEF_CASE_MAX_TESTS], force[AEF_CASE_MAX_TESTS];
    unsigned nrecords;    /* 0 (simulate the tests) or ntests */
    char records[AEF_CASE_MAX_TESTS][AEF_CASE_PATH_MAX]; /* resolved paths */
    unsigned fit_mask;    /* bits by field, aefin/actuator/actuator_fit.h */
    double bound_factor;
} aef_case_actuator_t;

/* AEF_OK, AEF_ERR_IO, AEF_ERR_PARSE (message in err), AEF_ERR_NULL,
 * AEF_ERR_NOMEM; AEF_ERR_RANGE when the file has no [actuator]. */
aef_status_t aef_case_actuator_load(const char *path, aef_case_actuator_t *c, char *err,
                                    size_t err_len);

#endif /* AEFIN_CASE_ACTUATOR_H */
