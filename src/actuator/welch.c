/* aefin offline: Welch estimates (aefin/actuator/welch.h), with FFTW3. */
#include "aefin/actuator/welch.h"

#include <fftw3.h>
#include <math.h>
#include <string.h>

aef_status_t aef_welch(const double *x, const double *y, size_t n, double fs, size_t nseg,
                       double overlap, double *sxx, double *syy, double complex *sxy)
{
    const size_t nf = nseg / 2 + 1;
    const int want_y = syy != NULL || sxy != NULL;
    double *win, *buf, U = 0.0, scale;
    fftw_complex *X, *Y;
    fftw_plan px, py = NULL;
    size_t step, start, i, k, K = 0;
    if (x == NULL || sxx == NULL || (want_y && y == NULL)) {
        return AEF_ERR_NULL;
    }
    if (nseg < 8 || nseg % 2 != 0 || nseg > n || !(overlap >= 0.0 && overlap <= 0.95) ||
        !(fs > 0.0)) {
        return AEF_ERR_RANGE;
    }
    step = (size_t)((double)nseg * (1.0 - overlap));
    if (step < 1) {
        step = 1;
    }
    win = fftw_malloc(nseg * sizeof *win);
    buf = fftw_malloc(2 * nseg * sizeof *buf);
    X = fftw_malloc(nf * sizeof *X);
    Y = fftw_malloc(nf * sizeof *Y);
    if (win == NULL || buf == NULL || X == NULL || Y == NULL) {
        fftw_free(win);
        fftw_free(buf);
        fftw_free(X);
        fftw_free(Y);
        return AEF_ERR_NOMEM;
    }
    /* FFTW_ESTIMATE: no timing-based planning, so results do not depend
     * on the machine's load */
    px = fftw_plan_dft_r2c_1d((int)nseg, buf, X, FFTW_ESTIMATE);
    if (want_y) {
        py = fftw_plan_dft_r2c_1d((int)nseg, buf + nseg, Y, FFTW_ESTIMATE);
    }
    for (i = 0; i < nseg; ++i) {
        win[i] = 0.5 * (1.0 - cos(6.28318530717958647692 * (double)i / (double)nseg));
        U += win[i] * win[i];
    }
    memset(sxx, 0, nf * sizeof *sxx);
    if (syy != NULL) {
        memset(syy, 0, nf * sizeof *syy);
    }
    if (sxy != NULL) {
        for (k = 0; k < nf; ++k) {
            sxy[k] = 0.0;
        }
    }
    for (start = 0; start + nseg <= n; start += step, ++K) {
        for (i = 0; i < nseg; ++i) {
            buf[i] = win[i] * x[start + i];
            if (want_y) {
                buf[nseg + i] = win[i] * y[start + i];
            }
        }
        fftw_execute(px);
        if (want_y) {
            fftw_execute(py);
        }
        for (k = 0; k < nf; ++k) {
            const double complex xk = X[k]; /* fftw_complex is C99's after <complex.h> */
            sxx[k] += creal(xk) * creal(xk) + cimag(xk) * cimag(xk);
            if (want_y) {
                const double complex yk = Y[k];
                if (syy != NULL) {
                    syy[k] += creal(yk) * creal(yk) + cimag(yk) * cimag(yk);
                }
                if (sxy != NULL) {
                    sxy[k] += conj(xk) * yk;
                }
            }
        }
    }
    scale = 2.0 / (fs * U * (double)K);
    for (k = 0; k < nf; ++k) {
        const double s = (k == 0 || k == nf - 1) ? 0.5 * scale : scale;
        sxx[k] *= s;
        if (syy != NULL) {
            syy[k] *= s;
        }
        if (sxy != NULL) {
            sxy[k] *= s;
        }
    }
    fftw_destroy_plan(px);
    if (py != NULL) {
        fftw_destroy_plan(py);
    }
    fftw_free(win);
    fftw_free(buf);
    fftw_free(X);
    fftw_free(Y);
    return AEF_OK;
}
