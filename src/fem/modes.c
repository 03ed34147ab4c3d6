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

aef_status_t aef_fem_modes(const aef_fem_t *f, unsigned count,
                           aef_fem_modes_t *md)
{
    const double pi = 3.14159265358979323846;
    unsigned *map = NULL, nf = 0, i, j;
    double *k = NULL, *m = NULL, *w = NULL, *z = NULL, kmax = 0.0, mmax = 0.0;
    lapack_int *ifail = NULL, found = 0, info;
    aef_status_t st = AEF_ERR_NOMEM;
    if (f == NULL || md == NULL) {
        return AEF_ERR_NULL;
    }
    memset(md, 0, sizeof *md);
    map = malloc(f->ndof * sizeof *map);
    if (map == NULL) {
        return AEF_ERR_NOMEM;
    }
    for (i = 0; i < f->ndof; ++i) {
        size_t d = (size_t)i * f->ndof + i;
        if (!f->fixed[i] && (f->K[d] != 0.0 || f->M[d] != 0.0)) {
            map[nf++] = i;
        }
    }
    if (count == 0 || count > nf) {
        free(map);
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
            k[(size_t)i * nf + j] = f->K[g];
            m[(size_t)i * nf + j] = f->M[g];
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
    }
    st = AEF_OK;
out:
    free(map);
    free(k);
    free(m);
    free(w);
    free(z);
    free(ifail);
    return st;
}
