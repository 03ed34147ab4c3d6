/* aefin offline: steady vortex lattice (aefin/vlm.h). */
#include "aefin/vlm.h"

#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

static const double four_pi = 12.566370614359172954;

/* Velocity at p of a unit vortex segment a -> b (Biot-Savart). */
static void segment(const double *p, const double *a, const double *b, double *v)
{
    double r1[3], r2[3], r0[3], c[3], c2, n1, n2, k;
    unsigned d;
    for (d = 0; d < 3; ++d) {
        r1[d] = p[d] - a[d];
        r2[d] = p[d] - b[d];
        r0[d] = b[d] - a[d];
    }
    c[0] = r1[1] * r2[2] - r1[2] * r2[1];
    c[1] = r1[2] * r2[0] - r1[0] * r2[2];
    c[2] = r1[0] * r2[1] - r1[1] * r2[0];
    c2 = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
    n1 = sqrt(r1[0] * r1[0] + r1[1] * r1[1] + r1[2] * r1[2]);
    n2 = sqrt(r2[0] * r2[0] + r2[1] * r2[1] + r2[2] * r2[2]);
    /* on the segment's line (to 1e-12 of its length squared): no velocity */
    if (c2 <= 1e-24 * (r0[0] * r0[0] + r0[1] * r0[1] + r0[2] * r0[2]) || n1 == 0.0 ||
        n2 == 0.0) {
        v[0] = v[1] = v[2] = 0.0;
        return;
    }
    k = (r0[0] * (r1[0] / n1 - r2[0] / n2) + r0[1] * (r1[1] / n1 - r2[1] / n2) +
         r0[2] * (r1[2] / n1 - r2[2] / n2)) /
        (four_pi * c2);
    for (d = 0; d < 3; ++d) {
        v[d] = k * c[d];
    }
}

/* Velocity at p of a unit semi-infinite vortex from a to +infinity in x. */
static void trailing(const double *p, const double *a, double *v)
{
    const double r[3] = {p[0] - a[0], p[1] - a[1], p[2] - a[2]};
    /* e_x x r = (0, -r_z, r_y) */
    const double c2 = r[1] * r[1] + r[2] * r[2];
    const double nr = sqrt(r[0] * r[0] + c2);
    double k;
    if (c2 <= 1e-24 * (nr * nr + 1e-300)) {
        v[0] = v[1] = v[2] = 0.0;
        return;
    }
    k = (1.0 + r[0] / nr) / (four_pi * c2);
    v[0] = 0.0;
    v[1] = -k * r[2];
    v[2] = k * r[1];
}

/* Horseshoe a -> b with legs to +infinity: (inf -> a) + (a -> b) + (b -> inf). */
static void horseshoe(const double *p, const double *a, const double *b, double *v)
{
    double va[3], vb[3], vs[3];
    unsigned d;
    segment(p, a, b, vs);
    trailing(p, a, va);
    trailing(p, b, vb);
    for (d = 0; d < 3; ++d) {
        v[d] = vs[d] + vb[d] - va[d];
    }
}

void aef_vlm_aic_row(const aef_aero_mesh_t *m, double mach, int sym, unsigned i, double *row)
{
    const double beta = sqrt(1.0 - mach * mach);
    const double *n = m->normal + 3 * (size_t)i;
    double p[3];
    unsigned j, d;
    memcpy(p, m->ctrl + 3 * (size_t)i, sizeof p);
    p[0] /= beta; /* Prandtl-Glauert stretch */
    for (j = 0; j < m->nbox; ++j) {
        double a[3], b[3], v[3], w;
        memcpy(a, m->qa + 3 * (size_t)j, sizeof a);
        memcpy(b, m->qb + 3 * (size_t)j, sizeof b);
        a[0] /= beta;
        b[0] /= beta;
        horseshoe(p, a, b, v);
        w = n[0] * v[0] + n[1] * v[1] + n[2] * v[2];
        if (sym != 0) { /* image about y = 0, its ends swapped */
            double ai[3], bi[3], vi[3];
            for (d = 0; d < 3; ++d) {
                ai[d] = b[d];
                bi[d] = a[d];
            }
            ai[1] = -ai[1];
            bi[1] = -bi[1];
            horseshoe(p, ai, bi, vi);
            w += (double)sym * (n[0] * vi[0] + n[1] * vi[1] + n[2] * vi[2]);
        }
        row[j] = w;
    }
}

aef_status_t aef_vlm_aic(const aef_aero_mesh_t *m, double mach, int sym, double *aic)
{
    unsigned i;
    if (m == NULL || aic == NULL) {
        return AEF_ERR_NULL;
    }
    if (!(mach >= 0.0 && mach < 1.0) || sym < -1 || sym > 1) {
        return AEF_ERR_RANGE;
    }
    for (i = 0; i < m->nbox; ++i) {
        aef_vlm_aic_row(m, mach, sym, i, aic + (size_t)i * m->nbox);
    }
    return AEF_OK;
}

aef_status_t aef_vlm_solve(const aef_aero_mesh_t *m, double mach, int sym,
                           const double *rhs, double *gamma)
{
    double *aic;
    lapack_int *piv, info;
    aef_status_t st;
    if (m == NULL || rhs == NULL || gamma == NULL) {
        return AEF_ERR_NULL;
    }
    aic = malloc((size_t)m->nbox * m->nbox * sizeof *aic);
    piv = malloc(m->nbox * sizeof *piv);
    if (aic == NULL || piv == NULL) {
        free(aic);
        free(piv);
        return AEF_ERR_NOMEM;
    }
    st = aef_vlm_aic(m, mach, sym, aic);
    if (st == AEF_OK) {
        memcpy(gamma, rhs, m->nbox * sizeof *gamma);
        info = LAPACKE_dgesv(LAPACK_ROW_MAJOR, (lapack_int)m->nbox, 1, aic,
                             (lapack_int)m->nbox, piv, gamma, 1);
        st = info == 0 ? AEF_OK : AEF_ERR_SINGULAR;
    }
    free(aic);
    free(piv);
    return st;
}
