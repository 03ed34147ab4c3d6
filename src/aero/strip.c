/* aefin offline: strip-theory (Theodorsen) GAFs (aefin/aero/strip.h). */
#define _XOPEN_SOURCE 700 /* j0, j1, y0, y1 */
#include <math.h>
#include <stddef.h>

#include "aefin/aero/strip.h"
#include "aefin/fem/fem_element.h"

#define CI ((double complex)I)

double complex aef_theodorsen(double k)
{
    double complex h0, h1;
    if (!(k > 1e-12)) {
        return 1.0; /* the limit; y0, y1 diverge below */
    }
    h1 = j1(k) - CI * y1(k);
    h0 = j0(k) - CI * y0(k);
    return h1 / (h1 + CI * h0);
}

void aef_strip_section(double k, double a, double complex A[4])
{
    const double complex C = aef_theodorsen(k), ik = CI * k;
    const double complex circ = 1.0 + ik * (0.5 - a); /* 3/4-chord downwash per alpha */
    A[0] = k * k - 2.0 * ik * C;
    A[1] = -(ik + a * k * k + 2.0 * C * circ);
    A[2] = -a * k * k + 2.0 * ik * (a + 0.5) * C;
    A[3] = -ik * (0.5 - a) + k * k * (0.125 + a * a) + 2.0 * (a + 0.5) * C * circ;
}

aef_status_t aef_strip_gaf(const aef_strips_t *s, unsigned nm, const double *h,
                           const double *alpha, double b_ref, unsigned nk, const double *k,
                           double complex *Q)
{
    unsigned q, t, i, j;
    if (s == NULL || s->w == NULL || s->b == NULL || s->a == NULL || h == NULL ||
        alpha == NULL || k == NULL || Q == NULL) {
        return AEF_ERR_NULL;
    }
    if (nm == 0 || s->ns == 0 || !(b_ref > 0.0)) {
        return AEF_ERR_RANGE;
    }
    for (t = 0; t < s->ns; ++t) {
        if (!(s->w[t] > 0.0) || !(s->b[t] > 0.0) || !(fabs(s->a[t]) < 1.0)) {
            return AEF_ERR_RANGE;
        }
    }
    for (q = 0; q < nk; ++q) {
        if (!(k[q] >= 0.0) || !isfinite(k[q])) {
            return AEF_ERR_RANGE;
        }
    }
    for (q = 0; q < nk; ++q) {
        double complex *Qq = Q + (size_t)q * nm * nm;
        for (i = 0; i < nm * nm; ++i) {
            Qq[i] = 0.0;
        }
        for (t = 0; t < s->ns; ++t) {
            const double b = s->b[t], c = 2.0 * 3.14159265358979323846 * s->w[t];
            double complex A[4];
            aef_strip_section(k[q] * b / b_ref, s->a[t], A);
            for (i = 0; i < nm; ++i) {
                const double hi = h[(size_t)i * s->ns + t], ai = alpha[(size_t)i * s->ns + t];
                for (j = 0; j < nm; ++j) {
                    const double hj = h[(size_t)j * s->ns + t];
                    const double aj = alpha[(size_t)j * s->ns + t];
                    Qq[i * nm + j] += c * (hi * (A[0] * hj + b * A[1] * aj) +
                                           b * ai * (A[2] * hj + b * A[3] * aj));
                }
            }
        }
    }
    return AEF_OK;
}

aef_status_t aef_strip_beam_stations(unsigned nn, const double *y, unsigned nm, const double *z,
                                     const double *dzdy, const double *twist, double *ys,
                                     double *w, double *h, double *alpha)
{
    /* 2-point Gauss on [0, 1] */
    static const double gx[2] = {0.21132486540518713, 0.78867513459481287};
    const unsigned ns = 2 * (nn - 1);
    unsigned e, g, m;
    if (y == NULL || z == NULL || dzdy == NULL || twist == NULL || ys == NULL || w == NULL ||
        h == NULL || alpha == NULL) {
        return AEF_ERR_NULL;
    }
    if (nn < 2 || nm == 0) {
        return AEF_ERR_RANGE;
    }
    for (e = 0; e + 1 < nn; ++e) {
        if (!(y[e + 1] > y[e])) {
            return AEF_ERR_RANGE;
        }
    }
    for (e = 0; e + 1 < nn; ++e) {
        const double L = y[e + 1] - y[e];
        for (g = 0; g < 2; ++g) {
            const double x = gx[g];
            const unsigned t = 2 * e + g;
            double H[4];
            aef_fem_hermite(x, L, H);
            ys[t] = y[e] + x * L;
            w[t] = 0.5 * L;
            for (m = 0; m < nm; ++m) {
                const size_t o = (size_t)m * nn + e;
                const double zz = H[0] * z[o] + H[1] * dzdy[o] + H[2] * z[o + 1] +
                                  H[3] * dzdy[o + 1];
                h[(size_t)m * ns + t] = -zz;
                alpha[(size_t)m * ns + t] = (1.0 - x) * twist[o] + x * twist[o + 1];
            }
        }
    }
    return AEF_OK;
}
