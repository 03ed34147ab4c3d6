/*
 * aefin runtime: eigenvalues of a real matrix (eig.h). Indices below are
 * 1-based through A(i, j), as in the published algorithms.
 */
#include "aefin/rt/eig.h"

#include <math.h>
#include <stddef.h>

#define A(i, j) a[((size_t)(i) - 1) * n + ((size_t)(j) - 1)]

static aef_real_t sign_of(aef_real_t mag, aef_real_t s)
{
    return s >= AEF_R(0.0) ? AEF_FABS(mag) : -AEF_FABS(mag);
}

/* Scale row and column i (1-based) by a power of 2 that brings their
 * norms close; 1 when it scaled. */
int aef_eig_balance_row(aef_real_t *a, unsigned n, unsigned i)
{
    const aef_real_t radix = AEF_R(2.0), sqrdx = AEF_R(4.0);
    aef_real_t r = AEF_R(0.0), c = AEF_R(0.0);
    unsigned j;
    for (j = 1; j <= n; ++j) {
        if (j != i) {
            c += AEF_FABS(A(j, i));
            r += AEF_FABS(A(i, j));
        }
    }
    if (c > AEF_R(0.0) && r > AEF_R(0.0)) {
        aef_real_t g = r / radix, f = AEF_R(1.0), s = c + r;
        while (c < g) {
            f *= radix;
            c *= sqrdx;
        }
        g = r * radix;
        while (c > g) {
            f /= radix;
            c /= sqrdx;
        }
        if ((c + r) / f < AEF_R(0.95) * s) {
            g = AEF_R(1.0) / f;
            for (j = 1; j <= n; ++j) {
                A(i, j) *= g;
            }
            for (j = 1; j <= n; ++j) {
                A(j, i) *= f;
            }
            return 1;
        }
    }
    return 0;
}

void aef_eig_balance(aef_real_t *a, unsigned n)
{
    int scaled = 1;
    unsigned i;
    while (scaled) {
        scaled = 0;
        for (i = 1; i <= n; ++i) {
            scaled |= aef_eig_balance_row(a, n, i);
        }
    }
}

/* Reduce to upper Hessenberg form (Gaussian elimination with pivoting);
 * the part below the subdiagonal is zeroed. */
static void hessenberg(aef_real_t *a, unsigned n)
{
    unsigned m, i, j;
    for (m = 2; m < n; ++m) {
        aef_real_t x = AEF_R(0.0);
        unsigned p = m;
        for (j = m; j <= n; ++j) {
            if (AEF_FABS(A(j, m - 1)) > AEF_FABS(x)) {
                x = A(j, m - 1);
                p = j;
            }
        }
        if (p != m) {
            for (j = m - 1; j <= n; ++j) {
                aef_real_t t = A(p, j);
                A(p, j) = A(m, j);
                A(m, j) = t;
            }
            for (j = 1; j <= n; ++j) {
                aef_real_t t = A(j, p);
                A(j, p) = A(j, m);
                A(j, m) = t;
            }
        }
        if (x != AEF_R(0.0)) {
            for (i = m + 1; i <= n; ++i) {
                aef_real_t y = A(i, m - 1);
                if (y != AEF_R(0.0)) {
                    y /= x;
                    A(i, m - 1) = y;
                    for (j = m; j <= n; ++j) {
                        A(i, j) -= y * A(m, j);
                    }
                    for (j = 1; j <= n; ++j) {
                        A(j, m) += y * A(j, i);
                    }
                }
            }
        }
    }
    for (i = 3; i <= n; ++i) {
        for (j = 1; j + 1 < i; ++j) {
            A(i, j) = AEF_R(0.0);
        }
    }
}

/* Francis double-shift QR on an upper Hessenberg matrix. */
static aef_status_t hqr(aef_real_t *a, unsigned n, aef_real_t *wr, aef_real_t *wi)
{
    int nn, m, l, k, j, its, i, mmin;
    aef_real_t z = AEF_R(0.0), y, x, w, v, u, t, s, r = AEF_R(0.0), q = AEF_R(0.0), p = AEF_R(0.0), anorm = AEF_R(0.0);
    for (i = 1; i <= (int)n; ++i) {
        for (j = (i > 1 ? i - 1 : 1); j <= (int)n; ++j) {
            anorm += AEF_FABS(A(i, j));
        }
    }
    nn = (int)n;
    t = AEF_R(0.0);
    while (nn >= 1) {
        its = 0;
        do {
            for (l = nn; l >= 2; --l) {
                s = AEF_FABS(A(l - 1, l - 1)) + AEF_FABS(A(l, l));
                if (s == AEF_R(0.0)) {
                    s = anorm;
                }
                if (AEF_FABS(A(l, l - 1)) + s == s) {
                    A(l, l - 1) = AEF_R(0.0);
                    break;
                }
            }
            x = A(nn, nn);
            if (l == nn) { /* one root */
                wr[nn - 1] = x + t;
                wi[nn - 1] = AEF_R(0.0);
                --nn;
            } else {
                y = A(nn - 1, nn - 1);
                w = A(nn, nn - 1) * A(nn - 1, nn);
                if (l == nn - 1) { /* two roots */
                    p = AEF_R(0.5) * (y - x);
                    q = p * p + w;
                    z = AEF_SQRT(AEF_FABS(q));
                    x += t;
                    if (q >= AEF_R(0.0)) {
                        z = p + sign_of(z, p);
                        wr[nn - 2] = wr[nn - 1] = x + z;
                        if (z != AEF_R(0.0)) {
                            wr[nn - 1] = x - w / z;
                        }
                        wi[nn - 2] = wi[nn - 1] = AEF_R(0.0);
                    } else {
                        wr[nn - 2] = wr[nn - 1] = x + p;
                        wi[nn - 2] = z;
                        wi[nn - 1] = -z;
                    }
                    nn -= 2;
                } else {
                    if (its == 30) {
                        return AEF_ERR_NOCONV;
                    }
                    if (its == 10 || its == 20) { /* exceptional shift */
                        t += x;
                        for (i = 1; i <= nn; ++i) {
                            A(i, i) -= x;
                        }
                        s = AEF_FABS(A(nn, nn - 1)) + AEF_FABS(A(nn - 1, nn - 2));
                        y = x = AEF_R(0.75) * s;
                        w = -AEF_R(0.4375) * s * s;
                    }
                    ++its;
                    for (m = nn - 2; m >= l; --m) {
                        z = A(m, m);
                        r = x - z;
                        s = y - z;
                        p = (r * s - w) / A(m + 1, m) + A(m, m + 1);
                        q = A(m + 1, m + 1) - z - r - s;
                        r = A(m + 2, m + 1);
                        s = AEF_FABS(p) + AEF_FABS(q) + AEF_FABS(r);
                        p /= s;
                        q /= s;
                        r /= s;
                        if (m == l) {
                            break;
                        }
                        u = AEF_FABS(A(m, m - 1)) * (AEF_FABS(q) + AEF_FABS(r));
                        v = AEF_FABS(p) * (AEF_FABS(A(m - 1, m - 1)) + AEF_FABS(z) +
                                       AEF_FABS(A(m + 1, m + 1)));
                        if (u + v == v) {
                            break;
                        }
                    }
                    for (i = m + 2; i <= nn; ++i) {
                        A(i, i - 2) = AEF_R(0.0);
                        if (i != m + 2) {
                            A(i, i - 3) = AEF_R(0.0);
                        }
                    }
                    for (k = m; k <= nn - 1; ++k) {
                        if (k != m) {
                            p = A(k, k - 1);
                            q = A(k + 1, k - 1);
                            r = AEF_R(0.0);
                            if (k != nn - 1) {
                                r = A(k + 2, k - 1);
                            }
                            x = AEF_FABS(p) + AEF_FABS(q) + AEF_FABS(r);
                            if (x != AEF_R(0.0)) {
                                p /= x;
                                q /= x;
                                r /= x;
                            }
                        }
                        s = sign_of(AEF_SQRT(p * p + q * q + r * r), p);
                        if (s != AEF_R(0.0)) {
                            if (k == m) {
                                if (l != m) {
                                    A(k, k - 1) = -A(k, k - 1);
                                }
                            } else {
                                A(k, k - 1) = -s * x;
                            }
                            p += s;
                            x = p / s;
                            y = q / s;
                            z = r / s;
                            q /= p;
                            r /= p;
                            for (j = k; j <= nn; ++j) {
                                p = A(k, j) + q * A(k + 1, j);
                                if (k != nn - 1) {
                                    p += r * A(k + 2, j);
                                    A(k + 2, j) -= p * z;
                                }
                                A(k + 1, j) -= p * y;
                                A(k, j) -= p * x;
                            }
                            mmin = nn < k + 3 ? nn : k + 3;
                            for (i = l; i <= mmin; ++i) {
                                p = x * A(i, k) + y * A(i, k + 1);
                                if (k != nn - 1) {
                                    p += z * A(i, k + 2);
                                    A(i, k + 2) -= p * r;
                                }
                                A(i, k + 1) -= p * q;
                                A(i, k) -= p;
                            }
                        }
                    }
                }
            }
        } while (l < nn - 1);
    }
    return AEF_OK;
}

aef_status_t aef_eig_real(aef_real_t *a, unsigned n, aef_real_t *wr, aef_real_t *wi)
{
    size_t i;
    if (a == NULL || wr == NULL || wi == NULL) {
        return AEF_ERR_NULL;
    }
    if (n == 0) {
        return AEF_ERR_RANGE;
    }
    for (i = 0; i < (size_t)n * n; ++i) {
        if (!isfinite(a[i])) {
            return AEF_ERR_NONFINITE;
        }
    }
    aef_eig_balance(a, n);
    hessenberg(a, n);
    return hqr(a, n, wr, wi);
}
