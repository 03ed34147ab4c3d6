/*
 * aefin offline: a dynamic root-stiffness table K_root(f) (the actuator
 * stage's dynamic_stiffness.csv: columns f (Hz), K_re, K_im (N m/rad)),
 * interpolated linearly in frequency (measured tables are noisy: no
 * spline overshoot between their points).
 *
 * Memory: aef_dyn_table_load allocates; aef_dyn_table_free releases.
 */
#ifndef AEFIN_DYN_TABLE_H
#define AEFIN_DYN_TABLE_H

#include <complex.h>
#include <stddef.h>

#include "aefin/rt/status.h"

typedef struct aef_dyn_table {
    size_t n;
    double *f;            /* Hz, rising */
    double complex *K;    /* N m/rad */
} aef_dyn_table_t;

/* From n >= 2 rising frequencies. AEF_ERR_RANGE, AEF_ERR_NOMEM. */
aef_status_t aef_dyn_table_init(aef_dyn_table_t *t, size_t n, const double *f,
                                const double complex *K);

/* From a CSV with columns f, K_re, K_im; errors in err as aefin/io/csv.h's
 * (AEF_ERR_PARSE also for missing columns or frequencies not rising). */
aef_status_t aef_dyn_table_load(aef_dyn_table_t *t, const char *path, char *err, size_t len);

/* The aef_root_stiffness_fn of aefin/flutter/vg_iter.h: K at omega (rad/s);
 * nonzero outside the table's band. */
int aef_dyn_table_root(double omega, double complex *K, void *table);

void aef_dyn_table_free(aef_dyn_table_t *t);

#endif /* AEFIN_DYN_TABLE_H */
