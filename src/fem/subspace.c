/* aefin offline, FE modes: subspace iteration (subspace.h). */
#include "subspace.h"

#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* y = A x for p columns (n x p, column-major), A in upper band storage. */
static void band_mult(const double *ab, unsigned n, unsigned band,
                      const double *x, double *y, unsigned p)
{
    const size_t ld = (size_t)band + 1;
    unsigned c, i, j;
    memset(y, 0, (size_t)n * p * sizeof *y);
    for (c = 0; c < p; ++c) {
        const double *xc = x + (size_t)c * n;
        double *yc = y + (size_t)c * n;
        for (j = 0; j < n; ++j) {
            const unsigned i0 = j > band ? j - band : 0;
            const double *col = ab + (size_t)j * ld + band - j;
            double acc = 0.0;
            for (i = i0; i < j; ++i) {
                yc[i] += col[i] * xc[j];
                acc += col[i] * xc[i];
            }
            yc[j] += acc + col[j] * xc[j];
        }
    }
}

/* out = A^T B for n x p column-major A and B (p x p, column-major). */
static void gram(const double *a, const double *b, unsigned n, unsigned p,
                 double *out)
{
    unsigned r, c, i;
    for (c = 0; c < p; ++c) {
        for (r = 0; r <= c; ++r) {
            const double *ar = a + (size_t)r * n, *bc = b + (size_t)c * n;
            double s = 0.0;
            for (i = 0; i < n; ++i) {
                s += ar[i] * bc[i];
            }
            out[r + (size_t)c * p] = out[c + (size_t)r * p] = s;
        }
    }
}

/* dst = src S for n x p src, p x p S (all column-major). */
static void combine(double *dst, const double *src, const double *s, unsigned n,
                    unsigned p)
{
    unsigned c, r, i;
    for (c = 0; c < p; ++c) {
        double *dc = dst + (size_t)c * n;
        memset(dc, 0, n * sizeof *dc);
        for (r = 0; r < p; ++r) {
            const double f = s[r + (size_t)c * p];
            const double *sr = src + (size_t)r * n;
            for (i = 0; i < n; ++i) {
                dc[i] += f * sr[i];
            }
        }
    }
}

/*
 * M-orthonormalize the p columns of Y (with MY = M Y kept in step) by
 * modified Gram-Schmidt, twice ("twice is enough"): inverse iteration
 * makes the columns nearly parallel, which a Rayleigh-Ritz step on the raw
 * columns cannot resolve. A column that vanishes is replaced by a fresh
 * pseudo-random one.
 */
static void m_orthonormalize(double *Y, double *MY, unsigned n, unsigned p,
                             unsigned long *seed, const double *mb, unsigned band)
{
    unsigned c, r, pass, i;
    for (c = 0; c < p; ++c) {
        double *yc = Y + (size_t)c * n, *mc = MY + (size_t)c * n, norm0 = 0.0, norm;
        for (i = 0; i < n; ++i) {
            norm0 += yc[i] * mc[i];
        }
        for (pass = 0; pass < 2; ++pass) {
            for (r = 0; r < c; ++r) {
                const double *yr = Y + (size_t)r * n, *mr_ = MY + (size_t)r * n;
                double d = 0.0;
                for (i = 0; i < n; ++i) {
                    d += yr[i] * mc[i];
                }
                for (i = 0; i < n; ++i) {
                    yc[i] -= d * yr[i];
                    mc[i] -= d * mr_[i];
                }
            }
        }
        norm = 0.0;
        for (i = 0; i < n; ++i) {
            norm += yc[i] * mc[i];
        }
        if (!(norm > 1e-24 * norm0) || !(norm > 0.0)) {
            for (i = 0; i < n; ++i) { /* lost: restart this column */
                *seed = (*seed * 48271UL) % 2147483647UL;
                yc[i] = (double)*seed / 2147483647.0 - 0.5;
            }
            band_mult(mb, n, band, yc, mc, 1);
            --c; /* orthogonalize the new column again */
            continue;
        }
        norm = 1.0 / sqrt(norm);
        for (i = 0; i < n; ++i) {
            yc[i] *= norm;
            mc[i] *= norm;
        }
    }
}

aef_status_t aef_fem_subspace(unsigned n, unsigned band, const double *kb,
                              const double *mb, unsigned count, double *lambda,
                              double *x, unsigned *iterations)
{
    const size_t ld = (size_t)band + 1;
    unsigned p = 2 * count > count + 8 ? 2 * count : count + 8;
    double *a = NULL, *X = NULL, *Y = NULL, *KY = NULL, *MY = NULL, *kr = NULL;
    double *mr = NULL, *w = NULL, *wold = NULL, sigma = 0.0, kmax = 0.0, mmax = 0.0;
    unsigned long seed = 12345UL;
    double best_change = HUGE_VAL;
    unsigned stale = 0;
    unsigned i, c, it, r;
    aef_status_t st = AEF_ERR_NOMEM;
    if (p > n) {
        p = n;
    }
    a = malloc(ld * n * sizeof *a);
    X = calloc((size_t)n * p, sizeof *X);
    Y = malloc((size_t)n * p * sizeof *Y);
    KY = malloc((size_t)n * p * sizeof *KY);
    MY = malloc((size_t)n * p * sizeof *MY);
    kr = malloc((size_t)p * p * sizeof *kr);
    mr = malloc((size_t)p * p * sizeof *mr);
    w = malloc(p * sizeof *w);
    wold = malloc(p * sizeof *wold);
    if (!a || !X || !Y || !KY || !MY || !kr || !mr || !w || !wold) {
        goto out;
    }
    for (i = 0; i < n; ++i) {
        kmax = fmax(kmax, fabs(kb[band + (size_t)i * ld]));
        mmax = fmax(mmax, fabs(mb[band + (size_t)i * ld]));
    }
    /* factor K - sigma M: sigma = 0 if K is definite, else shift down */
    for (r = 0; r < 6; ++r) {
        for (i = 0; i < ld * n; ++i) {
            a[i] = kb[i] - sigma * mb[i];
        }
        if (LAPACKE_dpbtrf(LAPACK_COL_MAJOR, 'U', (lapack_int)n, (lapack_int)band, a,
                           (lapack_int)ld) == 0) {
            break;
        }
        sigma = (sigma == 0.0) ? -1e-10 * kmax / mmax : 100.0 * sigma;
    }
    if (r == 6) {
        st = AEF_ERR_NOT_PD;
        goto out;
    }
    /* start: the diagonal of M, then pseudo-random vectors */
    for (c = 0; c < p; ++c) {
        for (i = 0; i < n; ++i) {
            double u;
            seed = (seed * 48271UL) % 2147483647UL;
            u = (double)seed / 2147483647.0 - 0.5;
            X[(size_t)c * n + i] = c == 0 ? mb[band + (size_t)i * ld] : u;
        }
    }
    band_mult(mb, n, band, X, Y, p); /* Y = M X, solved in place below */
    for (i = 0; i < p; ++i) {
        wold[i] = HUGE_VAL;
    }
    for (it = 1; it <= 500; ++it) {
        if (LAPACKE_dpbtrs(LAPACK_COL_MAJOR, 'U', (lapack_int)n, (lapack_int)band,
                           (lapack_int)p, a, (lapack_int)ld, Y, (lapack_int)n) != 0) {
            st = AEF_ERR_NOCONV;
            goto out;
        }
        band_mult(mb, n, band, Y, MY, p);
        m_orthonormalize(Y, MY, n, p, &seed, mb, band);
        band_mult(kb, n, band, Y, KY, p);
        gram(Y, KY, n, p, kr);
        gram(Y, MY, n, p, mr);
        if (LAPACKE_dsygv(LAPACK_COL_MAJOR, 1, 'V', 'U', (lapack_int)p, kr,
                          (lapack_int)p, mr, (lapack_int)p, w) != 0) {
            st = AEF_ERR_NOCONV;
            goto out;
        }
        /* X = Y S and the next right-hand side M X = (M Y) S */
        combine(X, Y, kr, n, p);
        combine(Y, MY, kr, n, p);
        {
            /* converged when the wanted eigenvalues move by < 1e-12; or,
             * on an ill-conditioned model whose rounding noise is above
             * that, when they have stopped improving below 1e-8 */
            double change = 0.0;
            for (i = 0; i < count; ++i) {
                /* near-zero (rigid) eigenvalues: judged on 1e-3 of the
                 * largest wanted one */
                double d = fabs(w[i] - wold[i]) /
                           fmax(fabs(w[i]), 1e-3 * fabs(w[count - 1]));
                change = d > change ? d : change;
                wold[i] = w[i];
            }
            if (change <= 1e-12) {
                break;
            }
            if (change < best_change) {
                best_change = change;
                stale = 0;
            } else if (++stale >= 10 && best_change < 1e-8) {
                break;
            }
        }
    }
    if (it > 500) {
        st = AEF_ERR_NOCONV;
        goto out;
    }
    memcpy(lambda, w, count * sizeof *lambda);
    memcpy(x, X, (size_t)n * count * sizeof *x);
    if (iterations != NULL) {
        *iterations = it;
    }
    st = AEF_OK;
out:
    free(a);
    free(X);
    free(Y);
    free(KY);
    free(MY);
    free(kr);
    free(mr);
    free(w);
    free(wold);
    return st;
}
