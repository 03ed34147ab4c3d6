/* aefin offline: infinite-plate spline (aefin/aero/spline.h). */
#include "aefin/aero/spline.h"

#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

static double kernel(double dx, double dy)
{
    const double r2 = dx * dx + dy * dy;
    return r2 > 0.0 ? r2 * log(r2) : 0.0;
}

/* d/dx of r^2 ln r^2 = 2 dx (ln r^2 + 1) */
static double kernel_dx(double dx, double dy)
{
    const double r2 = dx * dx + dy * dy;
    return r2 > 0.0 ? 2.0 * dx * (log(r2) + 1.0) : 0.0;
}

aef_status_t aef_ips_build(unsigned n, const double *xy, unsigned np,
                           const double *p, double *G, double *Gx)
{
    const unsigned m = n + 3;
    double *a, *b;
    lapack_int *piv, info;
    unsigned i, j, k;
    aef_status_t st = AEF_OK;
    if (xy == NULL || p == NULL || G == NULL) {
        return AEF_ERR_NULL;
    }
    if (n < 3) {
        return AEF_ERR_RANGE;
    }
    a = calloc((size_t)m * m, sizeof *a);
    b = calloc((size_t)m * n, sizeof *b);
    piv = malloc(m * sizeof *piv);
    if (a == NULL || b == NULL || piv == NULL) {
        st = AEF_ERR_NOMEM;
        goto out;
    }
    /* unknowns [a0, a1, a2, F_1..F_n]; rows: 3 side conditions, then
     * w(x_i) = w_i. Solved for the identity right-hand side: the columns
     * of the inverse give the coefficients per unit w_j. */
    for (i = 0; i < n; ++i) {
        const double xi = xy[2 * i], yi = xy[2 * i + 1];
        a[0 * m + 3 + i] = 1.0;
        a[1 * m + 3 + i] = xi;
        a[2 * m + 3 + i] = yi;
        a[(3 + i) * m + 0] = 1.0;
        a[(3 + i) * m + 1] = xi;
        a[(3 + i) * m + 2] = yi;
        for (j = 0; j < n; ++j) {
            a[(3 + i) * m + 3 + j] = kernel(xi - xy[2 * j], yi - xy[2 * j + 1]);
        }
        b[(3 + i) * n + i] = 1.0;
    }
    info = LAPACKE_dgesv(LAPACK_ROW_MAJOR, (lapack_int)m, (lapack_int)n, a, (lapack_int)m,
                         piv, b, (lapack_int)n);
    if (info != 0) {
        st = AEF_ERR_SINGULAR;
        goto out;
    }
    /* G(p, j) = a0_j + a1_j x + a2_j y + sum_i F_ij K(p - x_i) */
    for (k = 0; k < np; ++k) {
        const double x = p[2 * k], y = p[2 * k + 1];
        for (j = 0; j < n; ++j) {
            double g = b[0 * n + j] + b[1 * n + j] * x + b[2 * n + j] * y;
            double gx = b[1 * n + j];
            for (i = 0; i < n; ++i) {
                const double f = b[(3 + i) * n + j];
                g += f * kernel(x - xy[2 * i], y - xy[2 * i + 1]);
                gx += f * kernel_dx(x - xy[2 * i], y - xy[2 * i + 1]);
            }
            G[(size_t)k * n + j] = g;
            if (Gx != NULL) {
                Gx[(size_t)k * n + j] = gx;
            }
        }
    }
out:
    free(a);
    free(b);
    free(piv);
    return st;
}
