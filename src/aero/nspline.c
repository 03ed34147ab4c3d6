/* aefin offline: natural cubic splines (aefin/aero/nspline.h). */
#include "aefin/aero/nspline.h"

void aef_nspline_m2(unsigned n, const double *x, const double *y, size_t stride, double *M,
                    double *work)
{
    double *c = work, *r = work + n;
    unsigned i;
    M[0] = 0.0;
    M[(size_t)(n - 1) * stride] = 0.0;
    for (i = 1; i + 1 < n; ++i) {
        const double hl = x[i] - x[i - 1], hr = x[i + 1] - x[i];
        const double d = 6.0 * ((y[(size_t)(i + 1) * stride] - y[(size_t)i * stride]) / hr -
                                (y[(size_t)i * stride] - y[(size_t)(i - 1) * stride]) / hl);
        const double diag = 2.0 * (hl + hr) - (i > 1 ? hl * c[i - 1] : 0.0);
        c[i] = hr / diag;
        r[i] = (d - (i > 1 ? hl * r[i - 1] : 0.0)) / diag;
    }
    for (i = n - 1; i-- > 1;) {
        M[(size_t)i * stride] = r[i] - (i + 2 < n ? c[i] * M[(size_t)(i + 1) * stride] : 0.0);
    }
}

unsigned aef_nspline_interval(unsigned n, const double *x, double t)
{
    unsigned j = 0;
    while (j + 2 < n && t > x[j + 1]) {
        ++j;
    }
    return j;
}

void aef_nspline_eval(const double *x, const double *y, const double *M, size_t stride,
                      unsigned j, double t, double *s, double *ds)
{
    const double h = x[j + 1] - x[j], u = t - x[j], v = x[j + 1] - t;
    const double ya = y[(size_t)j * stride], yb = y[(size_t)(j + 1) * stride];
    const double ma = M[(size_t)j * stride], mb = M[(size_t)(j + 1) * stride];
    *s = (ma * v * v * v + mb * u * u * u) / (6.0 * h) + (ya / h - ma * h / 6.0) * v +
         (yb / h - mb * h / 6.0) * u;
    if (ds != 0) {
        *ds = (-ma * v * v + mb * u * u) / (2.0 * h) + (yb - ya) / h - (mb - ma) * h / 6.0;
    }
}
