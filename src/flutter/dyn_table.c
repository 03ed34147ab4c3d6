/* aefin offline: dynamic root-stiffness tables (aefin/flutter/dyn_table.h). */
#include "aefin/flutter/dyn_table.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "aefin/io/csv.h"

void aef_dyn_table_free(aef_dyn_table_t *t)
{
    if (t != NULL) {
        free(t->f);
        free(t->K);
        memset(t, 0, sizeof *t);
    }
}

aef_status_t aef_dyn_table_init(aef_dyn_table_t *t, size_t n, const double *f,
                                const double complex *K)
{
    size_t i;
    if (t == NULL || f == NULL || K == NULL) {
        return AEF_ERR_NULL;
    }
    memset(t, 0, sizeof *t);
    if (n < 2) {
        return AEF_ERR_RANGE;
    }
    for (i = 0; i + 1 < n; ++i) {
        if (!(f[i + 1] > f[i])) {
            return AEF_ERR_RANGE;
        }
    }
    t->f = malloc(n * sizeof *t->f);
    t->K = malloc(n * sizeof *t->K);
    if (t->f == NULL || t->K == NULL) {
        aef_dyn_table_free(t);
        return AEF_ERR_NOMEM;
    }
    t->n = n;
    memcpy(t->f, f, n * sizeof *f);
    memcpy(t->K, K, n * sizeof *K);
    return AEF_OK;
}

aef_status_t aef_dyn_table_load(aef_dyn_table_t *t, const char *path, char *err, size_t len)
{
    aef_csv_table_t c;
    long cf, cr, ci;
    double *f;
    double complex *K;
    size_t i;
    aef_status_t st = aef_csv_read(path, &c, err, len);
    if (st != AEF_OK) {
        return st;
    }
    cf = aef_csv_column(&c, "f");
    cr = aef_csv_column(&c, "K_re");
    ci = aef_csv_column(&c, "K_im");
    if (cf < 0 || cr < 0 || ci < 0 || c.nrow < 2) {
        snprintf(err, len, "%s: want columns f, K_re, K_im and two rows or more", path);
        aef_csv_table_free(&c);
        return AEF_ERR_PARSE;
    }
    f = malloc(c.nrow * sizeof *f);
    K = malloc(c.nrow * sizeof *K);
    if (f == NULL || K == NULL) {
        free(f);
        free(K);
        aef_csv_table_free(&c);
        return AEF_ERR_NOMEM;
    }
    for (i = 0; i < c.nrow; ++i) {
        f[i] = c.v[i * c.ncol + (size_t)cf];
        K[i] = c.v[i * c.ncol + (size_t)cr] + (double complex)I * c.v[i * c.ncol + (size_t)ci];
    }
    st = aef_dyn_table_init(t, c.nrow, f, K);
    if (st == AEF_ERR_RANGE) {
        snprintf(err, len, "%s: frequencies must rise", path);
        st = AEF_ERR_PARSE;
    }
    free(f);
    free(K);
    aef_csv_table_free(&c);
    return st;
}

int aef_dyn_table_root(double omega, double complex *K, void *table)
{
    const aef_dyn_table_t *t = table;
    const double f = omega / 6.28318530717958647692;
    size_t lo = 0, hi;
    if (!(f >= t->f[0] && f <= t->f[t->n - 1])) {
        return 1;
    }
    hi = t->n - 1;
    while (hi - lo > 1) { /* bisection for the interval */
        const size_t mid = (lo + hi) / 2;
        if (t->f[mid] <= f) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    *K = t->K[lo] + (t->K[hi] - t->K[lo]) * ((f - t->f[lo]) / (t->f[hi] - t->f[lo]));
    return 0;
}
