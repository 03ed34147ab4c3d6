/*
 * aefin offline: an input time series for a time response (the model
 * table's inputs, aefin/rt/model.h: u0 the actuator's command torque on
 * the motor shaft, u1 an external root moment, N m), read from a CSV with
 * a column t (s, rising) and the columns u0 and/or u1 (a missing one is
 * zero), interpolated linearly in t and held at its ends.
 *
 * Memory: aef_input_load allocates; aef_input_free releases.
 */
#ifndef AEFIN_INPUT_SERIES_H
#define AEFIN_INPUT_SERIES_H

#include <stddef.h>

#include "aefin/rt/config.h"
#include "aefin/rt/status.h"

typedef struct aef_input_series {
    size_t n;
    double *t;   /* n, rising */
    double *u;   /* n x AEF_MAX_INPUTS */
} aef_input_series_t;

/* AEF_ERR_IO, AEF_ERR_PARSE (message in err: no t, no u0 or u1, fewer than
 * 2 rows, t not rising), AEF_ERR_NOMEM. */
aef_status_t aef_input_load(const char *path, aef_input_series_t *s, char *err, size_t len);

/* u (AEF_MAX_INPUTS) at t: the aefin/sim/cvode_sim.h input callback, ctx the
 * series. */
void aef_input_at(double t, double *u, void *ctx);

void aef_input_free(aef_input_series_t *s);

#endif /* AEFIN_INPUT_SERIES_H */
