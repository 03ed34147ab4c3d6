/* aefin offline: steady vortex lattice (aefin/aero/vlm.h). */
#include "aefin/aero/vlm.h"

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

/* The normal velocity at p (normal n) of the horseshoe a -> b with legs to
 * +infinity, (inf -> a) + (a -> b) + (b -> inf); va is the velocity of
 * the leg from a, vb is set to the one from b (shared with a horseshoe
 * starting at b). */
static double horseshoe_wash(const double *p, const double *n, const double *a, const double *b,
                             const double *va, double *vb)
{
    double vs[3];
    segment(p, a, b, vs);
    trailing(p, b, vb);
    return n[0] * (vs[0] + vb[0] - va[0]) + n[1] * (vs[1] + vb[1] - va[1]) +
           n[2] * (vs[2] + vb[2] - va[2]);
}

/* The quarter-chord ends of box j, stretched, for the image when img. */
static void ends(const aef_aero_mesh_t *m, unsigned j, double beta, int img, double *a,
                 double *b)
{
    const double *qa = m->qa + 3 * (size_t)j, *qb = m->qb + 3 * (size_t)j;
    if (img) { /* the image about y = 0, its ends swapped */
        a[0] = qb[0] / beta;
        a[1] = -qb[1];
        a[2] = qb[2];
        b[0] = qa[0] / beta;
        b[1] = -qa[1];
        b[2] = qa[2];
    } else {
        a[0] = qa[0] / beta;
        a[1] = qa[1];
        a[2] = qa[2];
        b[0] = qb[0] / beta;
        b[1] = qb[1];
        b[2] = qb[2];
    }
}

void aef_vlm_aic_row(const aef_aero_mesh_t *m, double mach, int sym, unsigned i, double *row)
{
    /* Along a chord row of a panel, box j's line ends where the next
     * one's starts: the trailing leg there is computed once for both (for
     * the image, mirrored, it is where the next one's ends). */
    const double beta = sqrt(1.0 - mach * mach);
    const double *n = m->normal + 3 * (size_t)i;
    const unsigned nimg = sym != 0 ? 2u : 1u;
    double p[3];
    unsigned j0, img;
    memcpy(p, m->ctrl + 3 * (size_t)i, sizeof p);
    p[0] /= beta; /* Prandtl-Glauert stretch */
    for (j0 = 0; j0 < m->nbox; ++j0) {
        row[j0] = 0.0;
    }
    for (j0 = 0; j0 < m->nbox; ++j0) {
        if (m->inboard[j0] >= 0) {
            continue;
        }
        for (img = 0; img < nimg; ++img) {
            const double f = img ? (double)sym : 1.0;
            double a[3], b[3], v0[3], v1[3];
            int j;
            if (img) { /* the image runs outboard to inboard: from its first box's b */
                ends(m, j0, beta, 1, a, b);
                trailing(p, b, v0);
                for (j = (int)j0; j >= 0; j = m->outboard[j]) {
                    /* leg at b known (v0): swap the roles, a is new */
                    double vs[3];
                    unsigned d;
                    ends(m, (unsigned)j, beta, 1, a, b);
                    segment(p, a, b, vs);
                    trailing(p, a, v1);
                    for (d = 0; d < 3; ++d) {
                        vs[d] += v0[d] - v1[d];
                    }
                    row[j] += f * (n[0] * vs[0] + n[1] * vs[1] + n[2] * vs[2]);
                    memcpy(v0, v1, sizeof v0);
                }
            } else {
                ends(m, j0, beta, 0, a, b);
                trailing(p, a, v0);
                for (j = (int)j0; j >= 0; j = m->outboard[j]) {
                    ends(m, (unsigned)j, beta, 0, a, b);
                    row[j] += horseshoe_wash(p, n, a, b, v0, v1);
                    memcpy(v0, v1, sizeof v0);
                }
            }
        }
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
