/*
 * aefin offline: beam spline (aefin/spline.h). The natural cubic spline's
 * second derivatives come from the tridiagonal system
 *   h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1}
 *     = 6 [(w_{i+1} - w_i)/h_i - (w_i - w_{i-1})/h_{i-1}],  M_0 = M_{n-1} = 0,
 * solved by the Thomas algorithm (diagonally dominant).
 */
#include "aefin/spline.h"

#include <math.h>
#include <stdlib.h>

aef_status_t aef_beam_spline(const double *a, const double *t, unsigned n, const double *s,
                             const double *w, const double *th, unsigned np, const double *p,
                             double *h, double *dhdx)
{
    double *M, *c, *r;
    unsigned i, j;
    if (a == NULL || t == NULL || s == NULL || w == NULL || th == NULL || p == NULL ||
        h == NULL || dhdx == NULL) {
        return AEF_ERR_NULL;
    }
    if (n < 2 || fabs(t[0] * t[0] + t[1] * t[1] - 1.0) > 1e-12) {
        return AEF_ERR_RANGE;
    }
    for (i = 0; i + 1 < n; ++i) {
        if (!(s[i + 1] > s[i])) {
            return AEF_ERR_RANGE;
        }
    }
    M = calloc(n, sizeof *M);
    c = calloc(n, sizeof *c);
    r = calloc(n, sizeof *r);
    if (M == NULL || c == NULL || r == NULL) {
        free(M);
        free(c);
        free(r);
        return AEF_ERR_NOMEM;
    }
    /* forward sweep over the interior unknowns M_1 .. M_{n-2} */
    for (i = 1; i + 1 < n; ++i) {
        const double hl = s[i] - s[i - 1], hr = s[i + 1] - s[i];
        const double rhs = 6.0 * ((w[i + 1] - w[i]) / hr - (w[i] - w[i - 1]) / hl);
        const double diag = 2.0 * (hl + hr) - (i > 1 ? hl * c[i - 1] : 0.0);
        c[i] = hr / diag;
        r[i] = (rhs - (i > 1 ? hl * r[i - 1] : 0.0)) / diag;
    }
    for (i = n - 1; i-- > 1;) {
        M[i] = r[i] - (i + 2 < n ? c[i] * M[i + 1] : 0.0);
    }
    for (j = 0; j < np; ++j) {
        const double dx0 = p[2 * j] - a[0], dy0 = p[2 * j + 1] - a[1];
        const double sp = dx0 * t[0] + dy0 * t[1];
        const double dx = dx0 - sp * t[0], dy = dy0 - sp * t[1];
        const double cz = t[0] * dy - t[1] * dx;
        double wv, wd, tv, td;
        unsigned k = 0;
        while (k + 2 < n && sp > s[k + 1]) {
            ++k;
        }
        {
            const double hk = s[k + 1] - s[k];
            const double u = sp - s[k], v = s[k + 1] - sp;
            if (sp < s[0] || sp > s[n - 1]) { /* linear continuation */
                const unsigned e = sp < s[0] ? 0 : n - 1;
                /* slope at the end from the spline */
                const double slope = e == 0
                                         ? (w[1] - w[0]) / hk - hk * (2.0 * M[0] + M[1]) / 6.0
                                         : (w[n - 1] - w[n - 2]) / hk +
                                               hk * (M[n - 2] + 2.0 * M[n - 1]) / 6.0;
                wv = w[e] + slope * (sp - s[e]);
                wd = slope;
                tv = th[e];
                td = 0.0;
            } else {
                wv = (M[k] * v * v * v + M[k + 1] * u * u * u) / (6.0 * hk) +
                     (w[k] / hk - M[k] * hk / 6.0) * v + (w[k + 1] / hk - M[k + 1] * hk / 6.0) * u;
                wd = (-M[k] * v * v + M[k + 1] * u * u) / (2.0 * hk) +
                     (w[k + 1] - w[k]) / hk - (M[k + 1] - M[k]) * hk / 6.0;
                tv = th[k] + (th[k + 1] - th[k]) * u / hk;
                td = (th[k + 1] - th[k]) / hk;
            }
        }
        h[j] = wv + tv * cz;
        /* d/dx: ds/dx = t_x, d(cz)/dx = -t_y */
        dhdx[j] = t[0] * wd + t[0] * td * cz - t[1] * tv;
    }
    free(M);
    free(c);
    free(r);
    return AEF_OK;
}
