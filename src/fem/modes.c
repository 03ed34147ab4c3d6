/* aefin offline: normal modes of an FE model by LAPACK dsygvx (aefin/fem.h). */
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "aefin/fem.h"

void aef_fem_modes_free(aef_fem_modes_t *md)
{
    if (md != NULL) {
        free(md->omega);
        free(md->freq);
        free(md->shape);
        memset(md, 0, sizeof *md);
    }
}

/*
 * Eliminate the ties u_d = u_i from a symmetric matrix A (in place):
 * A' = T^T A T, i.e. row d added to row i, then column d to column i (the
 * second pass sees the first's update, which supplies the A_dd term); row
 * and column d are then zero.
 */
static void eliminate_ties(const aef_fem_t *f, double *a)
{
    const size_t n = f->ndof;
    size_t d, j;
    for (d = 0; d < n; ++d) {
        const size_t i = f->tie_to[d];
        if (i == d) {
            continue;
        }
        for (j = 0; j < n; ++j) {
            a[i * n + j] += a[d * n + j];
        }
        for (j = 0; j < n; ++j) {
            a[j * n + i] += a[j * n + d];
        }
        for (j = 0; j < n; ++j) {
            a[d * n + j] = 0.0;
            a[j * n + d] = 0.0;
        }
    }
}

aef_status_t aef_fem_modes(const aef_fem_t *f, unsigned count,
                           aef_fem_modes_t *md)
{
    const double pi = 3.14159265358979323846;
    unsigned *map = NULL, nf = 0, i, j;
    double *k = NULL, *m = NULL, *w = NULL, *z = NULL, kmax = 0.0, mmax = 0.0;
    double *kt = NULL, *mt = NULL;
    lapack_int *ifail = NULL, found = 0, info;
    aef_status_t st = AEF_ERR_NOMEM;
    if (f == NULL || md == NULL) {
        return AEF_ERR_NULL;
    }
    memset(md, 0, sizeof *md);
    map = malloc(f->ndof * sizeof *map);
    kt = malloc((size_t)f->ndof * f->ndof * sizeof *kt);
    mt = malloc((size_t)f->ndof * f->ndof * sizeof *mt);
    if (map == NULL || kt == NULL || mt == NULL) {
        free(map);
        free(kt);
        free(mt);
        return AEF_ERR_NOMEM;
    }
    memcpy(kt, f->K, (size_t)f->ndof * f->ndof * sizeof *kt);
    memcpy(mt, f->M, (size_t)f->ndof * f->ndof * sizeof *mt);
    eliminate_ties(f, kt);
    eliminate_ties(f, mt);
    for (i = 0; i < f->ndof; ++i) {
        size_t d = (size_t)i * f->ndof + i;
        if (!f->fixed[i] && f->tie_to[i] == i && (kt[d] != 0.0 || mt[d] != 0.0)) {
            map[nf++] = i;
        }
    }
    if (count == 0 || count > nf) {
        free(map);
        free(kt);
        free(mt);
        return AEF_ERR_RANGE;
    }
    k = malloc((size_t)nf * nf * sizeof *k);
    m = malloc((size_t)nf * nf * sizeof *m);
    w = malloc(nf * sizeof *w);
    z = malloc((size_t)nf * count * sizeof *z);
    ifail = malloc(nf * sizeof *ifail);
    if (k == NULL || m == NULL || w == NULL || z == NULL || ifail == NULL) {
        goto out;
    }
    for (i = 0; i < nf; ++i) {
        for (j = 0; j < nf; ++j) {
            size_t g = (size_t)map[i] * f->ndof + map[j];
            k[(size_t)i * nf + j] = kt[g];
            m[(size_t)i * nf + j] = mt[g];
        }
        kmax = fmax(kmax, fabs(k[(size_t)i * nf + i]));
        mmax = fmax(mmax, fabs(m[(size_t)i * nf + i]));
    }
    info = LAPACKE_dsygvx(LAPACK_ROW_MAJOR, 1, 'V', 'I', 'U', (lapack_int)nf, k,
                          (lapack_int)nf, m, (lapack_int)nf, 0.0, 0.0, 1,
                          (lapack_int)count, 0.0, &found, w, z,
                          (lapack_int)count, ifail);
    if (info > (lapack_int)nf) {
        st = AEF_ERR_NOT_PD; /* mass not positive definite */
        goto out;
    }
    if (info != 0 || found != (lapack_int)count) {
        st = AEF_ERR_NOCONV;
        goto out;
    }
    md->n = count;
    md->ndof = f->ndof;
    md->omega = malloc(count * sizeof *md->omega);
    md->freq = malloc(count * sizeof *md->freq);
    md->shape = calloc((size_t)count * f->ndof, sizeof *md->shape);
    if (md->omega == NULL || md->freq == NULL || md->shape == NULL) {
        aef_fem_modes_free(md);
        goto out;
    }
    for (j = 0; j < count; ++j) {
        double l = w[j];
        md->omega[j] = l >= 0.0 ? sqrt(l) : -sqrt(-l);
        md->freq[j] = md->omega[j] / (2.0 * pi);
        /* rigid-body floor: 1e-8 of the model's stiffness-to-mass scale */
        if (fabs(l) < 1e-8 * kmax / mmax) {
            ++md->nrigid;
        }
        for (i = 0; i < nf; ++i) {
            md->shape[(size_t)j * f->ndof + map[i]] = z[(size_t)i * count + j];
        }
        for (i = 0; i < f->ndof; ++i) { /* dependent DOFs follow their ties */
            if (f->tie_to[i] != i) {
                md->shape[(size_t)j * f->ndof + i] =
                    md->shape[(size_t)j * f->ndof + f->tie_to[i]];
            }
        }
    }
    st = AEF_OK;
out:
    free(kt);
    free(mt);
    free(map);
    free(k);
    free(m);
    free(w);
    free(z);
    free(ifail);
    return st;
}
