/* aefin offline: H1 dynamic stiffness from sweep records (aefin/actuator/h1.h). */
#include "aefin/actuator/h1.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "aefin/actuator/welch.h"

size_t aef_h1_default_nseg(double fs, double duration)
{
    const double span = fmax(0.8 * duration, 0.25) * fs;
    size_t n = 256;
    while ((double)(2 * n) <= span) {
        n *= 2;
    }
    return n;
}

void aef_h1_free(aef_h1_t *h)
{
    if (h != NULL) {
        free(h->stt);
        free(h->syy);
        free(h->sty);
        memset(h, 0, sizeof *h);
    }
}

aef_status_t aef_h1_init(aef_h1_t *h, double fs, size_t nseg, double overlap)
{
    size_t k;
    if (h == NULL) {
        return AEF_ERR_NULL;
    }
    memset(h, 0, sizeof *h);
    if (!(fs > 0.0) || nseg < 8 || nseg % 2 != 0 || !(overlap >= 0.0 && overlap <= 0.95)) {
        return AEF_ERR_RANGE;
    }
    h->fs = fs;
    h->overlap = overlap;
    h->nseg = nseg;
    h->nf = nseg / 2 + 1;
    h->stt = calloc(h->nf, sizeof *h->stt);
    h->syy = calloc(h->nf, sizeof *h->syy);
    h->sty = malloc(h->nf * sizeof *h->sty);
    if (h->stt == NULL || h->syy == NULL || h->sty == NULL) {
        aef_h1_free(h);
        return AEF_ERR_NOMEM;
    }
    for (k = 0; k < h->nf; ++k) {
        h->sty[k] = 0.0;
    }
    return AEF_OK;
}

aef_status_t aef_h1_add(aef_h1_t *h, const double *torque, const double *angle, size_t n)
{
    const size_t pad = h != NULL ? h->nseg / 2 : 0, N = n + 2 * pad;
    double *x, *y, *stt, *syy;
    double complex *sty;
    size_t k;
    aef_status_t st = AEF_ERR_NOMEM;
    if (h == NULL || torque == NULL || angle == NULL || h->stt == NULL) {
        return AEF_ERR_NULL;
    }
    if (n == 0) {
        return AEF_ERR_RANGE;
    }
    x = calloc(N, sizeof *x);
    y = calloc(N, sizeof *y);
    stt = malloc(h->nf * sizeof *stt);
    syy = malloc(h->nf * sizeof *syy);
    sty = malloc(h->nf * sizeof *sty);
    if (x != NULL && y != NULL && stt != NULL && syy != NULL && sty != NULL) {
        memcpy(x + pad, torque, n * sizeof *x);
        memcpy(y + pad, angle, n * sizeof *y);
        st = aef_welch(x, y, N, h->fs, h->nseg, h->overlap, stt, syy, sty);
    }
    if (st == AEF_OK) { /* running mean over the tests */
        const double w = 1.0 / (h->ntests + 1.0);
        for (k = 0; k < h->nf; ++k) {
            h->stt[k] += w * (stt[k] - h->stt[k]);
            h->syy[k] += w * (syy[k] - h->syy[k]);
            h->sty[k] += w * (sty[k] - h->sty[k]);
        }
        ++h->ntests;
    }
    free(x);
    free(y);
    free(stt);
    free(syy);
    free(sty);
    return st;
}

void aef_h1_at(const aef_h1_t *h, size_t k, double *f, double complex *K, double *coh)
{
    const double a = cabs(h->sty[k]);
    *f = (double)k * h->fs / (double)h->nseg;
    *K = a > 0.0 ? h->stt[k] / h->sty[k] : (double complex)(double)NAN;
    *coh = h->stt[k] > 0.0 && h->syy[k] > 0.0 ? a * a / (h->stt[k] * h->syy[k]) : 0.0;
}
