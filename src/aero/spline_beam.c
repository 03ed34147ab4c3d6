/*
 * aefin offline: beam spline (aefin/aero/spline.h). The natural cubic spline's
 * second derivatives come from the tridiagonal system
 *   h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1}
 *     = 6 [(w_{i+1} - w_i)/h_i - (w_i - w_{i-1})/h_{i-1}],  M_0 = M_{n-1} = 0,
 * solved by the Thomas algorithm (diagonally dominant).
 */
#include "aefin/aero/spline.h"

#include <math.h>
#include <stdlib.h>

#include "aefin/aero/nspline.h"

aef_status_t aef_beam_spline(const double *a, const double *t, unsigned n, const double *s,
                             const double *w, const double *th, unsigned np, const double *p,
                             double *h, double *dhdx)
{
    double *M, *c;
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
    c = malloc(2 * (size_t)n * sizeof *c);
    if (M == NULL || c == NULL) {
        free(M);
        free(c);
        return AEF_ERR_NOMEM;
    }
    aef_nspline_m2(n, s, w, 1, M, c);
    for (j = 0; j < np; ++j) {
        const double dx0 = p[2 * j] - a[0], dy0 = p[2 * j + 1] - a[1];
        const double sp = dx0 * t[0] + dy0 * t[1];
        const double dx = dx0 - sp * t[0], dy = dy0 - sp * t[1];
        const double cz = t[0] * dy - t[1] * dx;
        double wv, wd, tv, td;
        const unsigned k = aef_nspline_interval(n, s, sp);
        if (sp < s[0] || sp > s[n - 1]) { /* rigid beyond the ends */
            const unsigned e = sp < s[0] ? 0 : n - 1;
            double w_end, slope;
            aef_nspline_eval(s, w, M, 1, k, s[e], &w_end, &slope);
            wv = w[e] + slope * (sp - s[e]);
            wd = slope;
            tv = th[e];
            td = 0.0;
        } else {
            const double hk = s[k + 1] - s[k];
            aef_nspline_eval(s, w, M, 1, k, sp, &wv, &wd);
            tv = th[k] + (th[k + 1] - th[k]) * (sp - s[k]) / hk;
            td = (th[k + 1] - th[k]) / hk;
        }
        h[j] = wv + tv * cz;
        /* d/dx: ds/dx = t_x, d(cz)/dx = -t_y */
        dhdx[j] = t[0] * wd + t[0] * td * cz - t[1] * tv;
    }
    free(M);
    free(c);
    return AEF_OK;
}
