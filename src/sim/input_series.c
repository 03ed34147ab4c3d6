/* aefin offline: input time series (aefin/sim/input_series.h). */
#include "aefin/sim/input_series.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "aefin/io/csv.h"

aef_status_t aef_input_load(const char *path, aef_input_series_t *s, char *err, size_t len)
{
    aef_csv_table_t t;
    long ct, cu[AEF_MAX_INPUTS];
    size_t i;
    unsigned k;
    aef_status_t st;
    memset(s, 0, sizeof *s);
    st = aef_csv_read(path, &t, err, len);
    if (st != AEF_OK) {
        return st;
    }
    ct = aef_csv_column(&t, "t");
    for (k = 0; k < AEF_MAX_INPUTS; ++k) {
        char name[8];
        snprintf(name, sizeof name, "u%u", k);
        cu[k] = aef_csv_column(&t, name);
    }
    if (ct < 0 || (cu[0] < 0 && cu[1] < 0) || t.nrow < 2) {
        snprintf(err, len, "%s: want a column t and u0 and/or u1, and 2 rows or more", path);
        aef_csv_table_free(&t);
        return AEF_ERR_PARSE;
    }
    s->t = malloc(t.nrow * sizeof *s->t);
    s->u = calloc(t.nrow * AEF_MAX_INPUTS, sizeof *s->u);
    if (s->t == NULL || s->u == NULL) {
        aef_input_free(s);
        aef_csv_table_free(&t);
        return AEF_ERR_NOMEM;
    }
    for (i = 0; i < t.nrow; ++i) {
        s->t[i] = t.v[i * t.ncol + (size_t)ct];
        if (i > 0 && !(s->t[i] > s->t[i - 1])) {
            snprintf(err, len, "%s: row %zu: t does not rise", path, i + 1);
            aef_input_free(s);
            aef_csv_table_free(&t);
            return AEF_ERR_PARSE;
        }
        for (k = 0; k < AEF_MAX_INPUTS; ++k) {
            s->u[i * AEF_MAX_INPUTS + k] = cu[k] >= 0 ? t.v[i * t.ncol + (size_t)cu[k]] : 0.0;
        }
    }
    s->n = t.nrow;
    aef_csv_table_free(&t);
    return AEF_OK;
}

void aef_input_at(double t, double *u, void *ctx)
{
    const aef_input_series_t *s = ctx;
    size_t lo = 0, hi = s->n - 1;
    unsigned k;
    double f;
    if (t <= s->t[0] || t >= s->t[hi]) {
        const size_t e = t <= s->t[0] ? 0 : hi;
        for (k = 0; k < AEF_MAX_INPUTS; ++k) {
            u[k] = s->u[e * AEF_MAX_INPUTS + k];
        }
        return;
    }
    while (hi - lo > 1) { /* bisection: t[lo] <= t < t[hi] */
        const size_t mid = (lo + hi) / 2;
        if (s->t[mid] <= t) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    f = (t - s->t[lo]) / (s->t[hi] - s->t[lo]);
    for (k = 0; k < AEF_MAX_INPUTS; ++k) {
        u[k] = (1.0 - f) * s->u[lo * AEF_MAX_INPUTS + k] + f * s->u[hi * AEF_MAX_INPUTS + k];
    }
}

void aef_input_free(aef_input_series_t *s)
{
    if (s != NULL) {
        free(s->t);
        free(s->u);
        memset(s, 0, sizeof *s);
    }
}
