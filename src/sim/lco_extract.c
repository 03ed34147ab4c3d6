/* aefin offline: classification of a time response (aefin/sim/lco_extract.h). */
#include "aefin/sim/lco_extract.h"

#include <complex.h>
#include <fftw3.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

const char *aef_motion_name(aef_motion_t m)
{
    switch (m) {
    case AEF_MOTION_DECAYING:
        return "decaying";
    case AEF_MOTION_LCO:
        return "LCO";
    case AEF_MOTION_QUASI_PERIODIC:
        return "quasi-periodic";
    case AEF_MOTION_CHAOTIC:
        return "chaotic";
    case AEF_MOTION_DIVERGING:
        return "diverging";
    case AEF_MOTION_UNSETTLED:
        return "unsettled";
    }
    return "?";
}

void aef_extract_opts_default(aef_extract_opts_t *o)
{
    o->transient = 0.5;
    o->rtol = 1e-3;
    o->floor = 1e-6;
    o->bound = 1e6;
    o->max_period = 8;
}

static int cmp_desc(const void *a, const void *b)
{
    const double x = *(const double *)a, y = *(const double *)b;
    return x < y ? 1 : x > y ? -1 : 0;
}

/* 1 when the spectrum of y (n) is discrete (99 % of the power in at most
 * 2 % of the bins, at least 16), 0 when broadband; -1 out of memory. */
static int discrete_spectrum(const double *y, size_t n, double mean)
{
    const size_t nb = n / 2 + 1;
    double *in = fftw_malloc(n * sizeof *in), *p = malloc(nb * sizeof *p);
    fftw_complex *out = fftw_malloc(nb * sizeof *out);
    fftw_plan plan;
    double total = 0.0, acc = 0.0;
    size_t i, used = 0;
    int discrete = -1;
    if (in != NULL && out != NULL && p != NULL) {
        plan = fftw_plan_dft_r2c_1d((int)n, in, out, FFTW_ESTIMATE);
        for (i = 0; i < n; ++i) {
            const double w = 0.5 - 0.5 * cos(2.0 * 3.14159265358979323846 * (double)i / (double)n);
            in[i] = w * (y[i] - mean);
        }
        fftw_execute(plan);
        fftw_destroy_plan(plan);
        for (i = 0; i < nb; ++i) {
            p[i] = creal(out[i]) * creal(out[i]) + cimag(out[i]) * cimag(out[i]);
            total += p[i];
        }
        qsort(p, nb, sizeof *p, cmp_desc);
        while (used < nb && acc < 0.99 * total) {
            acc += p[used++];
        }
        discrete = (double)used <= fmax(16.0, 0.02 * (double)nb);
    }
    fftw_free(in);
    fftw_free(out);
    free(p);
    return discrete;
}

aef_status_t aef_lco_extract(const double *y, size_t n, double dt, const aef_extract_opts_t *o,
                             aef_extract_t *r, double *poincare, size_t max_poincare,
                             size_t *n_poincare)
{
    size_t i0, i, m, nc = 0, cap;
    double mean = 0.0, ymax = -HUGE_VAL, ymin = HUGE_VAL, big = 0.0;
    double *tc = NULL, *cmax = NULL, *camp = NULL, se = 0.0;
    unsigned p;
    if (y == NULL || o == NULL || r == NULL) {
        return AEF_ERR_NULL;
    }
    if (n < 16 || !(dt > 0.0) || !(o->transient >= 0.0 && o->transient <= 0.9) ||
        !(o->rtol > 0.0) || !(o->floor >= 0.0) || !(o->bound > 0.0) || o->max_period < 1 ||
        o->max_period > 16) {
        return AEF_ERR_RANGE;
    }
    memset(r, 0, sizeof *r);
    if (n_poincare != NULL) {
        *n_poincare = 0;
    }
    for (i = 0; i < n; ++i) {
        if (!isfinite(y[i]) || fabs(y[i]) > o->bound) {
            r->motion = AEF_MOTION_DIVERGING;
            return isfinite(y[i]) ? AEF_OK : AEF_ERR_NONFINITE;
        }
    }
    i0 = (size_t)(o->transient * (double)n);
    m = n - i0;
    for (i = i0; i < n; ++i) {
        mean += y[i];
        ymax = fmax(ymax, y[i]);
        ymin = fmin(ymin, y[i]);
        big = fmax(big, fabs(y[i]));
    }
    mean /= (double)m;
    r->amplitude = 0.5 * (ymax - ymin);
    r->bias = 0.5 * (ymax + ymin);
    if (big < o->floor) {
        r->motion = AEF_MOTION_DECAYING;
        return AEF_OK;
    }
    /* upward mean crossings, and each cycle's extremes */
    cap = m / 2 + 2;
    tc = malloc(cap * sizeof *tc);
    cmax = malloc(cap * sizeof *cmax);
    camp = malloc(cap * sizeof *camp);
    if (tc == NULL || cmax == NULL || camp == NULL) {
        free(tc);
        free(cmax);
        free(camp);
        return AEF_ERR_NOMEM;
    }
    {
        double hi = -HUGE_VAL, lo = HUGE_VAL;
        size_t ncross = 0;
        for (i = i0 + 1; i < n; ++i) {
            hi = fmax(hi, y[i]);
            lo = fmin(lo, y[i]);
            if (y[i - 1] < mean && y[i] >= mean) {
                const double t = ((double)(i - 1) + (mean - y[i - 1]) / (y[i] - y[i - 1])) * dt;
                if (ncross > 0 && nc < cap) { /* a whole cycle ended here */
                    cmax[nc] = hi;
                    camp[nc] = 0.5 * (hi - lo);
                    ++nc;
                }
                if (ncross < cap) {
                    tc[ncross] = t;
                }
                ++ncross;
                hi = -HUGE_VAL;
                lo = HUGE_VAL;
            }
        }
    }
    r->cycles = (unsigned)nc;
    if (poincare != NULL) {
        for (i = 0; i < nc && i < max_poincare; ++i) {
            poincare[i] = cmax[i];
        }
    }
    if (n_poincare != NULL) {
        *n_poincare = nc;
    }
    if (nc < 4) {
        r->motion = AEF_MOTION_UNSETTLED;
        goto out;
    }
    {
        /* the trend of the cycle amplitudes: a least-squares line through
         * their logarithms, its slope the relative change per cycle */
        double sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0;
        for (i = 0; i < nc; ++i) {
            const double lx = (double)i, ly = log(fmax(camp[i], 1e-300));
            sx += lx;
            sy += ly;
            sxx += lx * lx;
            sxy += lx * ly;
        }
        const double sxxc = sxx - sx * sx / (double)nc;
        double res = 0.0, a0;
        r->growth = ((double)nc * sxy - sx * sy) / ((double)nc * sxx - sx * sx);
        a0 = (sy - r->growth * sx) / (double)nc;
        for (i = 0; i < nc; ++i) {
            const double e = log(fmax(camp[i], 1e-300)) - a0 - r->growth * (double)i;
            res += e * e;
        }
        /* the slope's standard error: a trend must stand out of the
         * cycle-to-cycle scatter (chaos has scatter and no trend) */
        se = sqrt(res / (double)(nc - 2) / sxxc);
    }
    r->frequency = (double)(nc) / (tc[nc] - tc[0]);
    if (r->growth < -o->rtol && -r->growth > 3.0 * se) {
        r->motion = AEF_MOTION_DECAYING;
        goto out;
    }
    if (r->growth > o->rtol && r->growth > 3.0 * se) {
        r->motion = AEF_MOTION_DIVERGING;
        goto out;
    }
    for (p = 1; p <= o->max_period && 2 * p <= nc; ++p) {
        int same = 1;
        for (i = 0; i + p < nc && same; ++i) {
            same = fabs(cmax[i + p] - cmax[i]) <= o->rtol * r->amplitude;
        }
        if (same) {
            r->motion = AEF_MOTION_LCO;
            r->period_count = p;
            break;
        }
    }
    if (r->motion == AEF_MOTION_LCO) {
        /* harmonics of the base frequency over whole cycles, trapezoids */
        const double w0 = 2.0 * 3.14159265358979323846 * r->frequency;
        double complex c[AEF_EXTRACT_HARMONICS];
        const size_t a = (size_t)ceil(tc[0] / dt), b = (size_t)floor(tc[nc] / dt);
        unsigned h;
        for (h = 0; h < AEF_EXTRACT_HARMONICS; ++h) {
            c[h] = 0.0;
        }
        for (i = a; i <= b && i < n; ++i) {
            const double t = (double)i * dt, wt = (i == a || i == b) ? 0.5 : 1.0;
            for (h = 0; h < AEF_EXTRACT_HARMONICS; ++h) {
                c[h] += wt * (y[i] - mean) * cexp(-(double complex)I * (h + 1.0) * w0 * t);
            }
        }
        for (h = 0; h < AEF_EXTRACT_HARMONICS; ++h) {
            r->harmonics[h] = cabs(c[0]) > 0.0 ? cabs(c[h]) / cabs(c[0]) : 0.0;
        }
    } else {
        const int d = discrete_spectrum(y + i0, m, mean);
        if (d < 0) {
            free(tc);
            free(cmax);
            free(camp);
            return AEF_ERR_NOMEM;
        }
        r->motion = d ? AEF_MOTION_QUASI_PERIODIC : AEF_MOTION_CHAOTIC;
    }
out:
    free(tc);
    free(cmax);
    free(camp);
    return AEF_OK;
}
