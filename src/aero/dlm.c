/*
 * aefin offline: doublet-lattice method, planar kernel (aefin/dlm.h).
 *
 * Incremental kernel (Landahl; Albano & Rodden) between a receiving point
 * and a point of a doublet line, with x0, y0 the receiving point relative
 * to the doublet point, r1 = |y0| (planar), beta^2 = 1 - M^2:
 *   R = sqrt(x0^2 + beta^2 r1^2), u1 = (M R - x0)/(beta^2 r1),
 *   k1 = omega r1 / U,
 *   K1 = -I1(u1, k1) - M r1 e^{-i k1 u1} / (R sqrt(1 + u1^2)),
 *   I1 = int_{u1}^inf e^{-i k1 u} (1 + u^2)^{-3/2} du,
 *   K10 = -1 - x0/R (the steady value),
 *   P = e^{-i omega x0/U} K1 - K10,   the numerator of (K - K0) r1^2.
 * With B(u) = 1 - u/sqrt(1 + u^2) ~ sum a_n e^{-n c u} (Laschka, u >= 0)
 * integration by parts gives
 *   I1(u1) = e^{-i k1 u1} [B(u1) - i k1 sum a_n e^{-n c u1}/(n c + i k1)],
 * and for u1 < 0, I1(u1) = 2 Re I1(0) - conj(I1(-u1)).
 * P is fitted by a parabola through the line's ends and middle and
 * integrated in closed form over the line:
 *   D1 = chord/(8 pi) [ 2 e A + (ybar A + B/2) ln((ybar - e)^2/(ybar + e)^2)
 *        + (ybar^2 A + ybar B + C) 2e/(ybar^2 - e^2) ].
 */
#include "aefin/dlm.h"

#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "aefin/vlm.h"

static const double pi = 3.14159265358979323846;
static const double laschka_a[11] = {0.24186198,  -2.7918027, 24.991079, -111.59196,
                                     271.43549,   -305.75288, -41.183630, 545.98537,
                                     -644.78155,  328.72755,  -64.279511};
static const double laschka_c = 0.372;

/* I1 for u1 >= 0. */
static double complex i1_pos(double u1, double k1)
{
    double complex s = 0.0;
    unsigned n;
    for (n = 1; n <= 11; ++n) {
        const double nc = n * laschka_c;
        s += laschka_a[n - 1] * exp(-nc * u1) / (nc + (double complex)I * k1);
    }
    return cexp(-(double complex)I * k1 * u1) *
           ((1.0 - u1 / sqrt(1.0 + u1 * u1)) - (double complex)I * k1 * s);
}

static double complex i1(double u1, double k1)
{
    if (u1 >= 0.0) {
        return i1_pos(u1, k1);
    }
    return 2.0 * creal(i1_pos(0.0, k1)) - conj(i1_pos(-u1, k1));
}

/* Numerator P of the incremental kernel at (x0, y0) (planar). */
static double complex numerator(double x0, double y0, double mach, double w_over_u)
{
    const double beta2 = 1.0 - mach * mach;
    const double r1 = fabs(y0);
    const double R = sqrt(x0 * x0 + beta2 * r1 * r1);
    double complex k1v;
    double u1, k1, k10;
    if (r1 < 1e-12 * (fabs(x0) + 1e-300)) {
        /* on the doublet line's extension: the limit r1 -> 0 */
        if (x0 > 0.0) { /* downstream: K1 -> -2 e^{-i w x0/U}, K10 = -2 */
            return -2.0 * cexp(-(double complex)I * w_over_u * x0) + 2.0;
        }
        return 0.0; /* upstream: both vanish */
    }
    u1 = (mach * R - x0) / (beta2 * r1);
    k1 = w_over_u * r1;
    k1v = -i1(u1, k1) - mach * r1 * cexp(-(double complex)I * k1 * u1) /
                           (R * sqrt(1.0 + u1 * u1));
    k10 = -1.0 - x0 / R;
    return cexp(-(double complex)I * w_over_u * x0) * k1v - k10;
}

aef_status_t aef_dlm_matrix(const aef_aero_mesh_t *m, double mach, double k,
                            double b_ref, int sym, double complex *D)
{
    const double w_over_u = k / b_ref; /* omega / U, 1/m */
    double *aic;
    unsigned i, j, img;
    aef_status_t st;
    if (m == NULL || D == NULL) {
        return AEF_ERR_NULL;
    }
    if (!(k >= 0.0) || !(b_ref > 0.0) || !(mach >= 0.0 && mach < 1.0) || sym < -1 ||
        sym > 1) {
        return AEF_ERR_RANGE;
    }
    for (i = 0; i < m->nbox; ++i) { /* planar only */
        if (fabs(m->normal[3 * i + 2] - 1.0) > 1e-12 ||
            fabs(m->ctrl[3 * i + 2] - m->ctrl[2]) > 1e-12) {
            return AEF_ERR_RANGE;
        }
    }
    aic = malloc((size_t)m->nbox * m->nbox * sizeof *aic);
    if (aic == NULL) {
        return AEF_ERR_NOMEM;
    }
    st = aef_vlm_aic(m, mach, sym, aic);
    if (st != AEF_OK) {
        free(aic);
        return st;
    }
    for (i = 0; i < m->nbox; ++i) {
        const double xr = m->ctrl[3 * i], yr = m->ctrl[3 * i + 1];
        for (j = 0; j < m->nbox; ++j) {
            const double *a = m->qa + 3 * (size_t)j, *b = m->qb + 3 * (size_t)j;
            const double chord = m->chord[j];
            double complex d = 0.5 * chord * aic[(size_t)i * m->nbox + j];
            if (k > 0.0) {
                for (img = 0; img < (sym != 0 ? 2u : 1u); ++img) {
                    /* the line and, for a half model, its mirror image */
                    const double ya = img ? -b[1] : a[1], yb = img ? -a[1] : b[1];
                    const double xa = img ? b[0] : a[0], xb = img ? a[0] : b[0];
                    const double e = 0.5 * (yb - ya), ym = 0.5 * (ya + yb);
                    const double xm = 0.5 * (xa + xb), tl = (xb - xa) / (yb - ya);
                    const double ybar = yr - ym;
                    const double complex pl = numerator(xr - (xm - e * tl), ybar + e, mach, w_over_u);
                    const double complex p0 = numerator(xr - xm, ybar, mach, w_over_u);
                    const double complex pr = numerator(xr - (xm + e * tl), ybar - e, mach, w_over_u);
                    const double complex A = (pr - 2.0 * p0 + pl) / (2.0 * e * e);
                    const double complex B = (pr - pl) / (2.0 * e);
                    const double complex C = p0;
                    const double complex d1 =
                        chord / (8.0 * pi) *
                        (2.0 * e * A +
                         (ybar * A + 0.5 * B) * log((ybar - e) * (ybar - e) / ((ybar + e) * (ybar + e))) +
                         (ybar * ybar * A + ybar * B + C) * 2.0 * e / (ybar * ybar - e * e));
                    /* the published kernel is written for the opposite sign
                     * of normalwash to this file's (n = +z, w up): the
                     * increment enters negated, which is what makes the
                     * 2-D limit match Theodorsen (test_dlm.c) */
                    d -= (img ? (double)sym : 1.0) * d1;
                }
            }
            D[(size_t)i * m->nbox + j] = d;
        }
    }
    free(aic);
    return AEF_OK;
}

aef_status_t aef_dlm_solve(const aef_aero_mesh_t *m, double mach, double k,
                           double b_ref, int sym, const double complex *w, double complex *dcp)
{
    double complex *D;
    lapack_int *piv, info;
    aef_status_t st;
    if (m == NULL || w == NULL || dcp == NULL) {
        return AEF_ERR_NULL;
    }
    D = malloc((size_t)m->nbox * m->nbox * sizeof *D);
    piv = malloc(m->nbox * sizeof *piv);
    if (D == NULL || piv == NULL) {
        free(D);
        free(piv);
        return AEF_ERR_NOMEM;
    }
    st = aef_dlm_matrix(m, mach, k, b_ref, sym, D);
    if (st == AEF_OK) {
        memcpy(dcp, w, m->nbox * sizeof *dcp);
        info = LAPACKE_zgesv(LAPACK_ROW_MAJOR, (lapack_int)m->nbox, 1,
                             (lapack_complex_double *)D, (lapack_int)m->nbox, piv,
                             (lapack_complex_double *)dcp, 1);
        st = info == 0 ? AEF_OK : AEF_ERR_SINGULAR;
    }
    free(D);
    free(piv);
    return st;
}
