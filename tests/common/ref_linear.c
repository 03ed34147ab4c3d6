/* Independent LAPACK references for the runtime (see ref_linear.h). */
#include "ref_linear.h"

#include <complex.h>
#include <lapacke.h>
#include <stdlib.h>
#include <string.h>

#define CI ((double complex)I) /* I is float complex */

int aef_ref_state_matrix(const aef_model_t *m, double U, double rho,
                         unsigned contacts, double *A, double *G)
{
    const unsigned nm = m->nm, n = m->nm + m->na, nl = m->nl;
    const unsigned nx = 2 * n + nl, nv = m->nu + m->nj, nr = nx + nv;
    const double q = 0.5 * rho * U * U, b = m->b_ref;
    double *mbar = calloc((size_t)n * n, sizeof *mbar);
    double *rhs = calloc((size_t)n * nr, sizeof *rhs);
    lapack_int *ipiv = calloc(n, sizeof *ipiv);
    unsigned i, k, j;
    int info;
    if (mbar == NULL || rhs == NULL || ipiv == NULL) {
        return -1;
    }
    for (i = 0; i < n; ++i) {
        for (k = 0; k < n; ++k) {
            double mm = m->M[i * n + k], cc = m->C[i * n + k], kk = m->K[i * n + k];
            if (i < nm && k < nm) {
                mm -= q * (b / U) * (b / U) * m->A2[i * nm + k];
                cc -= q * (b / U) * m->A1[i * nm + k];
                kk -= q * m->A0[i * nm + k];
            }
            for (j = 0; j < m->nj; ++j) {
                double kj = (contacts >> j & 1u) ? m->joint_k[j] : m->joint_k_gap[j];
                kk += kj * m->joint_c[j * n + i] * m->joint_c[j * n + k];
            }
            mbar[i * n + k] = mm;
            rhs[i * nr + k] = -kk;
            rhs[i * nr + n + k] = -cc;
        }
        for (k = 0; k < nl; ++k) {
            rhs[i * nr + 2 * n + k] = (i < nm) ? q * m->D[i * nl + k] : 0.0;
        }
        for (k = 0; k < m->nu; ++k) {
            rhs[i * nr + nx + k] = m->B[i * m->nu + k];
        }
        for (j = 0; j < m->nj; ++j) {
            rhs[i * nr + nx + m->nu + j] = -m->joint_c[j * n + i];
        }
    }
    info = LAPACKE_dgesv(LAPACK_ROW_MAJOR, (lapack_int)n, (lapack_int)nr, mbar,
                         (lapack_int)n, ipiv, rhs, (lapack_int)nr);
    if (info == 0) {
        memset(A, 0, (size_t)nx * nx * sizeof *A);
        if (G != NULL) {
            memset(G, 0, (size_t)nx * nv * sizeof *G);
        }
        for (i = 0; i < n; ++i) {
            A[i * nx + n + i] = 1.0;
            for (k = 0; k < nx; ++k) {
                A[(n + i) * nx + k] = rhs[i * nr + k];
            }
            for (k = 0; k < nv && G != NULL; ++k) {
                G[(n + i) * nv + k] = rhs[i * nr + nx + k];
            }
        }
        for (k = 0; k < nl; ++k) {
            A[(2 * n + k) * nx + 2 * n + k] = (U / b) * m->R[k];
            for (i = 0; i < nm; ++i) {
                A[(2 * n + k) * nx + n + i] = m->E[k * nm + i];
            }
        }
    }
    free(mbar);
    free(rhs);
    free(ipiv);
    return info == 0 ? 0 : -1;
}

int aef_ref_solution(const double *A, unsigned n, const double *x0,
                     const double *g, double t, double *xt)
{
    double *a = malloc((size_t)n * n * sizeof *a);
    double *wr = malloc(n * sizeof *wr), *wi = malloc(n * sizeof *wi);
    double *vr = malloc((size_t)n * n * sizeof *vr);
    double *shift = calloc(n, sizeof *shift);
    double complex *V = malloc((size_t)n * n * sizeof *V);
    double complex *c = malloc(n * sizeof *c);
    lapack_int *ipiv = malloc(n * sizeof *ipiv);
    unsigned i, k;
    int rc = -1;
    if (!a || !wr || !wi || !vr || !shift || !V || !c || !ipiv) {
        goto out;
    }
    /* particular solution: x_p = -A^-1 g; then x = e^{At}(x0 - x_p) + x_p */
    if (g != NULL) {
        memcpy(a, A, (size_t)n * n * sizeof *a);
        for (i = 0; i < n; ++i) {
            shift[i] = -g[i];
        }
        if (LAPACKE_dgesv(LAPACK_ROW_MAJOR, (lapack_int)n, 1, a, (lapack_int)n,
                          ipiv, shift, 1) != 0) {
            goto out;
        }
    }
    memcpy(a, A, (size_t)n * n * sizeof *a);
    if (LAPACKE_dgeev(LAPACK_ROW_MAJOR, 'N', 'V', (lapack_int)n, a,
                      (lapack_int)n, wr, wi, NULL, 1, vr, (lapack_int)n) != 0) {
        goto out;
    }
    for (k = 0; k < n; ++k) {
        if (wi[k] != 0.0 && k + 1 < n) { /* pair: columns k, k+1 = re, im */
            for (i = 0; i < n; ++i) {
                V[i * n + k] = vr[i * n + k] + CI * vr[i * n + k + 1];
                V[i * n + k + 1] = vr[i * n + k] - CI * vr[i * n + k + 1];
            }
            ++k;
        } else {
            for (i = 0; i < n; ++i) {
                V[i * n + k] = vr[i * n + k];
            }
        }
    }
    for (i = 0; i < n; ++i) {
        c[i] = x0[i] - shift[i];
    }
    {
        double complex *vc = malloc((size_t)n * n * sizeof *vc);
        if (vc == NULL) {
            goto out;
        }
        memcpy(vc, V, (size_t)n * n * sizeof *vc);
        if (LAPACKE_zgesv(LAPACK_ROW_MAJOR, (lapack_int)n, 1, vc, (lapack_int)n,
                          ipiv, c, 1) != 0) {
            free(vc);
            goto out;
        }
        free(vc);
    }
    for (i = 0; i < n; ++i) {
        double complex s = 0.0;
        for (k = 0; k < n; ++k) {
            s += V[i * n + k] * c[k] * cexp((wr[k] + CI * wi[k]) * t);
        }
        xt[i] = creal(s) + shift[i];
    }
    rc = 0;
out:
    free(a);
    free(wr);
    free(wi);
    free(vr);
    free(shift);
    free(V);
    free(c);
    free(ipiv);
    return rc;
}
