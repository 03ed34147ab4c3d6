/* aefin runtime: online damping of the critical mode (aefin/rt/damping.h). */
#include "aefin/rt/damping.h"

#include <math.h>
#include <string.h>

#include "aefin/rt/eig.h"

/* x - x is 0 for finite x, NaN for NaN and infinities */
static int finite(aef_real_t x)
{
    return x - x == AEF_R(0.0);
}

aef_status_t aef_damping_init_cfg(unsigned long signature, size_t size, aef_damping_t *d,
                                  unsigned p, unsigned L, aef_real_t ts, aef_real_t lambda,
                                  aef_real_t f_lo, aef_real_t f_hi)
{
    const aef_status_t st = aef_config_check(signature, size, sizeof(aef_damping_t));
    if (st != AEF_OK) {
        return st;
    }
    if (d == NULL) {
        return AEF_ERR_NULL;
    }
    if (p < 2 || p > AEF_MAX_AR_ORDER || L < p + 2 || L > AEF_MAX_CORR_LAGS || !finite(ts) ||
        !(ts > AEF_R(0.0)) || !finite(lambda) || !(lambda > AEF_R(0.0) && lambda <= AEF_R(1.0)) ||
        !finite(f_lo) || !finite(f_hi) || !(f_lo >= AEF_R(0.0) && f_lo < f_hi) ||
        !(f_hi * ts <= AEF_R(0.5))) {
        return AEF_ERR_RANGE;
    }
    memset(d, 0, sizeof *d);
    d->p = p;
    d->L = L;
    d->ts = ts;
    d->lambda = lambda;
    d->f_lo = f_lo;
    d->f_hi = f_hi;
    return AEF_OK;
}

aef_status_t aef_damping_update(aef_damping_t *d, aef_real_t y)
{
    unsigned tau, i, top;
    aef_real_t c;
    if (d == NULL) {
        return AEF_ERR_NULL;
    }
    if (!finite(y)) {
        d->n = 0; /* no product across the gap */
        return AEF_ERR_NONFINITE;
    }
    c = y;
    d->head = d->head == d->L ? 0u : d->head + 1u;
    d->hist[d->head] = c;
    top = d->n < d->L ? (unsigned)d->n : d->L;
    for (tau = 0; tau <= d->L; ++tau) {
        d->r[tau] *= d->lambda;
    }
    i = d->head;
    for (tau = 0; tau <= top; ++tau) {
        d->r[tau] = AEF_MAC(d->r[tau], c, d->hist[i]);
        i = i == 0 ? d->L : i - 1u;
    }
    ++d->n;
    return AEF_OK;
}

/* Solve the symmetric positive definite p x p system N a = b (N row-major,
 * overwritten by its Cholesky factor). AEF_ERR_SINGULAR for a pivot lost to
 * rounding. */
static aef_status_t cholesky_solve(aef_real_t *N, aef_real_t *b, unsigned p)
{
    unsigned i, j, k;
    for (j = 0; j < p; ++j) {
        aef_real_t s = N[j * p + j];
        for (k = 0; k < j; ++k) {
            s -= N[j * p + k] * N[j * p + k];
        }
        if (!(s > AEF_R(1e3) * AEF_REAL_EPS * N[j * p + j])) {
            return AEF_ERR_SINGULAR;
        }
        N[j * p + j] = AEF_SQRT(s);
        for (i = j + 1; i < p; ++i) {
            aef_real_t t = N[i * p + j];
            for (k = 0; k < j; ++k) {
                t -= N[i * p + k] * N[j * p + k];
            }
            N[i * p + j] = t / N[j * p + j];
        }
    }
    for (i = 0; i < p; ++i) { /* L z = b */
        for (k = 0; k < i; ++k) {
            b[i] -= N[i * p + k] * b[k];
        }
        b[i] /= N[i * p + i];
    }
    for (i = p; i-- > 0;) { /* L' a = z */
        for (k = i + 1; k < p; ++k) {
            b[i] -= N[k * p + i] * b[k];
        }
        b[i] /= N[i * p + i];
    }
    return AEF_OK;
}

aef_status_t aef_damping_mode(const aef_damping_t *d, aef_real_t *f, aef_real_t *zeta)
{
    /* N: the normal equations' matrix, then the companion matrix */
    aef_real_t N[AEF_MAX_AR_ORDER * AEF_MAX_AR_ORDER], a[AEF_MAX_AR_ORDER];
    aef_real_t wr[AEF_MAX_AR_ORDER], wi[AEF_MAX_AR_ORDER];
    aef_real_t best_z = AEF_REAL_MAX, best_f = AEF_R(0.0);
    const aef_real_t two_pi = AEF_R(6.283185307179586);
    unsigned i, j, tau, p;
    aef_status_t st;
    if (d == NULL) {
        return AEF_ERR_NULL;
    }
    p = d->p;
    if (d->n < 4ul * d->L) {
        return AEF_ERR_RANGE;
    }
    /* normal equations of R(tau) = sum_i a_i R(tau - i), tau = p+1..L */
    for (i = 0; i < p; ++i) {
        aef_real_t s = AEF_R(0.0);
        for (tau = p + 1; tau <= d->L; ++tau) {
            s = AEF_MAC(s, d->r[tau], d->r[tau - 1 - i]);
        }
        a[i] = s;
        for (j = 0; j <= i; ++j) {
            aef_real_t t = AEF_R(0.0);
            for (tau = p + 1; tau <= d->L; ++tau) {
                t = AEF_MAC(t, d->r[tau - 1 - i], d->r[tau - 1 - j]);
            }
            N[i * p + j] = t;
            N[j * p + i] = t;
        }
    }
    st = cholesky_solve(N, a, p);
    if (st != AEF_OK) {
        return st;
    }
    /* companion matrix of z^p - a_1 z^(p-1) - ... - a_p */
    memset(N, 0, sizeof N);
    for (i = 0; i < p; ++i) {
        N[i] = a[i];
        if (i + 1 < p) {
            N[(i + 1) * p + i] = AEF_R(1.0);
        }
    }
    st = aef_eig_real(N, p, wr, wi);
    if (st != AEF_OK) {
        return st;
    }
    for (i = 0; i < p; ++i) {
        const aef_real_t r = AEF_SQRT(wr[i] * wr[i] + wi[i] * wi[i]);
        aef_real_t re, im, fr, z;
        if (!(wi[i] > AEF_R(0.0)) || !(r > AEF_R(0.0))) {
            continue; /* one of each pair; real poles are no oscillation */
        }
        re = AEF_LOG(r) / d->ts;
        im = AEF_ATAN2(wi[i], wr[i]) / d->ts;
        fr = im / two_pi;
        z = -re / AEF_SQRT(re * re + im * im);
        if (fr >= d->f_lo && fr <= d->f_hi && z < best_z) {
            best_z = z;
            best_f = fr;
        }
    }
    if (best_z == AEF_REAL_MAX) {
        return AEF_ERR_RANGE;
    }
    if (f != NULL) {
        *f = best_f;
    }
    if (zeta != NULL) {
        *zeta = best_z;
    }
    return AEF_OK;
}
