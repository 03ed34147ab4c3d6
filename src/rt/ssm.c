/* aefin runtime: aeroelastic state space at a flight condition (ssm.h). */
#include "aefin/rt/ssm.h"

#include <math.h>
#include <string.h>

#include "aefin/rt/eig.h"

aef_status_t aef_ssm_begin(aef_ssm_t *s, const aef_model_t *m, aef_real_t U,
                           aef_real_t rho)
{
    aef_real_t qdyn;
    if (s == NULL || m == NULL) {
        return AEF_ERR_NULL;
    }
    if (!isfinite(U) || !isfinite(rho)) {
        return AEF_ERR_NONFINITE;
    }
    if (!(U > AEF_R(0.0)) || rho < AEF_R(0.0)) {
        return AEF_ERR_RANGE;
    }
    qdyn = AEF_R(0.5) * rho * U * U;
    if (!isfinite(qdyn)) {
        return AEF_ERR_RANGE;
    }
    s->model = m;
    s->nm = m->nm;
    s->n = m->nm + m->na;
    s->nl = m->nl;
    s->nj = m->nj;
    s->nu = m->nu;
    s->nx = 2 * s->n + m->nl;
    s->nv = m->nu + m->nj;
    s->U = U;
    s->rho = rho;
    s->qdyn = qdyn;
    s->u_over_b = U / m->b_ref;
    s->pmax = AEF_R(0.0);
    s->pmin = AEF_REAL_MAX;
    return AEF_OK;
}

/* Row i of Mbar (into lu), of the right-hand sides [-Kbar, -Cbar,
 * q_dyn D] (into Z) and [B, -c_j^T] (into Bv), solved in place later. */
void aef_ssm_form_row(aef_ssm_t *s, unsigned i)
{
    const aef_model_t *m = s->model;
    const unsigned n = s->n, nm = s->nm, nx = s->nx, nv = s->nv;
    const aef_real_t half_rho_b2 = AEF_R(0.5) * s->rho * m->b_ref * m->b_ref; /* q (b/U)^2 */
    const aef_real_t half_rho_ub = AEF_R(0.5) * s->rho * s->U * m->b_ref;     /* q (b/U) */
    unsigned k, j;
    for (k = 0; k < n; ++k) {
        aef_real_t mb = m->M[i * n + k], cb = m->C[i * n + k];
        aef_real_t kb = m->K[i * n + k];
        if (i < nm && k < nm) {
            mb -= half_rho_b2 * m->A2[i * nm + k];
            cb -= half_rho_ub * m->A1[i * nm + k];
            kb -= s->qdyn * m->A0[i * nm + k];
        }
        for (j = 0; j < m->nj; ++j) {
            kb += m->joint_k_gap[j] * m->joint_c[j * n + i] * m->joint_c[j * n + k];
        }
        s->lu[i * n + k] = mb;
        s->Z[i * nx + k] = -kb;
        s->Z[i * nx + n + k] = -cb;
    }
    for (k = 0; k < m->nl; ++k) {
        s->Z[i * nx + 2 * n + k] = (i < nm) ? s->qdyn * m->D[i * m->nl + k] : AEF_R(0.0);
    }
    for (k = 0; k < m->nu; ++k) {
        s->Bv[i * nv + k] = m->B[i * m->nu + k];
    }
    for (j = 0; j < m->nj; ++j) {
        s->Bv[i * nv + m->nu + j] = -m->joint_c[j * n + i];
    }
    if (i == 0) {
        for (j = 0; j < m->nj; ++j) {
            s->dk[j] = m->joint_k[j] - m->joint_k_gap[j];
        }
    }
}

/* Step k of the LU factorization of Mbar with partial pivoting. */
aef_status_t aef_ssm_factor_step(aef_ssm_t *s, unsigned k)
{
    aef_real_t *a = s->lu;
    const unsigned n = s->n;
    unsigned p = k, i, j;
    aef_real_t best = AEF_FABS(a[k * n + k]);
    for (i = k + 1; i < n; ++i) {
        if (AEF_FABS(a[i * n + k]) > best) {
            best = AEF_FABS(a[i * n + k]);
            p = i;
        }
    }
    s->piv[k] = p;
    if (!(best > AEF_R(0.0))) {
        return AEF_ERR_SINGULAR;
    }
    if (p != k) {
        for (j = 0; j < n; ++j) {
            aef_real_t t = a[k * n + j];
            a[k * n + j] = a[p * n + j];
            a[p * n + j] = t;
        }
    }
    s->pmax = best > s->pmax ? best : s->pmax;
    s->pmin = best < s->pmin ? best : s->pmin;
    for (i = k + 1; i < n; ++i) {
        aef_real_t f = a[i * n + k] / a[k * n + k];
        a[i * n + k] = f;
        for (j = k + 1; j < n; ++j) {
            a[i * n + j] -= f * a[k * n + j];
        }
    }
    if (k + 1 == n && s->pmin < AEF_SSM_PIVOT_RTOL * s->pmax) {
        return AEF_ERR_SINGULAR;
    }
    return AEF_OK;
}

/* Solve (LU) X = B in place for column c of b (row stride `stride`). */
static void lu_solve_column(const aef_ssm_t *s, aef_real_t *b, unsigned stride,
                            unsigned c)
{
    const aef_real_t *lu = s->lu;
    const unsigned n = s->n;
    unsigned i, k;
    for (k = 0; k < n; ++k) {
        if (s->piv[k] != k) {
            aef_real_t t = b[k * stride + c];
            b[k * stride + c] = b[s->piv[k] * stride + c];
            b[s->piv[k] * stride + c] = t;
        }
    }
    for (i = 1; i < n; ++i) {
        aef_real_t acc = b[i * stride + c];
        for (k = 0; k < i; ++k) {
            acc -= lu[i * n + k] * b[k * stride + c];
        }
        b[i * stride + c] = acc;
    }
    for (i = n; i-- > 0;) {
        aef_real_t acc = b[i * stride + c];
        for (k = i + 1; k < n; ++k) {
            acc -= lu[i * n + k] * b[k * stride + c];
        }
        b[i * stride + c] = acc / lu[i * n + i];
    }
}

void aef_ssm_solve_column(aef_ssm_t *s, unsigned k)
{
    if (k < s->nx) {
        lu_solve_column(s, s->Z, s->nx, k);
    } else {
        lu_solve_column(s, s->Bv, s->nv, k - s->nx);
    }
}

aef_status_t aef_ssm_finish(const aef_ssm_t *s)
{
    unsigned i;
    for (i = 0; i < s->n * s->nx; ++i) {
        if (!isfinite(s->Z[i])) {
            return AEF_ERR_SINGULAR;
        }
    }
    return AEF_OK;
}

aef_status_t aef_ssm_build_cfg(unsigned long signature, size_t size,
                               aef_ssm_t *s, const aef_model_t *m, aef_real_t U,
                               aef_real_t rho)
{
    aef_status_t st = aef_config_check(signature, size, sizeof(aef_ssm_t));
    unsigned i;
    if (st == AEF_OK) {
        st = aef_ssm_begin(s, m, U, rho);
    }
    if (st == AEF_OK) {
        st = aef_model_check(m);
    }
    if (st != AEF_OK) {
        return st;
    }
    for (i = 0; i < s->n; ++i) {
        aef_ssm_form_row(s, i);
    }
    for (i = 0; i < s->n && st == AEF_OK; ++i) {
        st = aef_ssm_factor_step(s, i);
    }
    if (st != AEF_OK) {
        return st;
    }
    for (i = 0; i < s->nx + s->nv; ++i) {
        aef_ssm_solve_column(s, i);
    }
    return aef_ssm_finish(s);
}

aef_real_t aef_ssm_joint_eps(const aef_ssm_t *s, unsigned j, const aef_real_t *x)
{
    const aef_real_t *c = s->model->joint_c + (size_t)j * s->n;
    aef_real_t e = AEF_R(0.0);
    unsigned i;
    for (i = 0; i < s->n; ++i) {
        e += c[i] * x[i];
    }
    return e;
}

aef_real_t aef_ssm_joint_rate(const aef_ssm_t *s, unsigned j, const aef_real_t *x)
{
    return aef_ssm_joint_eps(s, j, x + s->n);
}

aef_real_t aef_ssm_joint_constant(const aef_ssm_t *s, unsigned j, int region)
{
    const aef_model_t *m = s->model;
    aef_real_t e = m->joint_offset[j];
    if (region == 0) {
        return -m->joint_k_gap[j] * e;
    }
    return -m->joint_k[j] * e +
           (aef_real_t)region * (m->joint_preload[j] - s->dk[j] * m->joint_delta[j]);
}

void aef_ssm_apply(const aef_ssm_t *s, unsigned config, const aef_real_t *x,
                   const aef_real_t *acc, aef_real_t *dx)
{
    const unsigned n = s->n, nx = s->nx, nm = s->nm;
    const aef_real_t *xa = x + 2 * n;
    unsigned i, k, j;
    for (i = 0; i < n; ++i) {
        dx[i] = x[n + i];
    }
    for (i = 0; i < n; ++i) {
        const aef_real_t *z = s->Z + (size_t)i * nx;
        aef_real_t a = acc != NULL ? acc[i] : AEF_R(0.0);
        for (k = 0; k < nx; ++k) {
            a += z[k] * x[k];
        }
        dx[n + i] = a;
    }
    for (j = 0; j < s->nj; ++j) {
        if (config & (1u << j)) {
            aef_real_t f = s->dk[j] * aef_ssm_joint_eps(s, j, x);
            const aef_real_t *col = s->Bv + s->nu + j;
            for (i = 0; i < n; ++i) {
                dx[n + i] += f * col[(size_t)i * s->nv];
            }
        }
    }
    for (k = 0; k < s->nl; ++k) {
        const aef_real_t *e = s->model->E + (size_t)k * nm;
        aef_real_t a = s->u_over_b * s->model->R[k] * xa[k];
        for (i = 0; i < nm; ++i) {
            a += e[i] * x[n + i];
        }
        dx[2 * n + k] = a;
    }
}

void aef_ssm_forcing(const aef_ssm_t *s, const aef_real_t *v, aef_real_t *acc)
{
    unsigned i, k;
    for (i = 0; i < s->n; ++i) {
        aef_real_t a = AEF_R(0.0);
        for (k = 0; k < s->nv; ++k) {
            a += s->Bv[i * s->nv + k] * v[k];
        }
        acc[i] = a;
    }
}

void aef_ssm_rhs(const aef_ssm_t *s, const aef_real_t *x, const aef_real_t *u,
                 aef_real_t *dx, int *regions_out)
{
    aef_real_t v[AEF_MAX_FORCING], acc[AEF_MAX_DOFS];
    unsigned j, k, config = 0;
    for (k = 0; k < s->nu; ++k) {
        v[k] = u != NULL ? u[k] : AEF_R(0.0);
    }
    for (j = 0; j < s->nj; ++j) {
        int r = aef_ssm_region(s, j, aef_ssm_joint_eps(s, j, x));
        v[s->nu + j] = aef_ssm_joint_constant(s, j, r);
        config |= (r != 0) ? (1u << j) : 0u;
        if (regions_out != NULL) {
            regions_out[j] = r;
        }
    }
    aef_ssm_forcing(s, v, acc);
    aef_ssm_apply(s, config, x, acc, dx);
}

aef_real_t aef_ssm_norm(const aef_ssm_t *s, unsigned config, aef_real_t *work)
{
    const unsigned nx = s->nx;
    aef_real_t norm = AEF_R(0.0);
    unsigned i, k;
    aef_ssm_dense(s, config, work);
    aef_eig_balance(work, nx);
    for (i = 0; i < nx; ++i) {
        aef_real_t r = AEF_R(0.0);
        for (k = 0; k < nx; ++k) {
            r += AEF_FABS(work[i * nx + k]);
        }
        norm = r > norm ? r : norm;
    }
    return norm;
}

void aef_ssm_taylor(const aef_ssm_t *s, unsigned config, const aef_real_t *x0,
                    const aef_real_t *acc, aef_real_t tau, unsigned substeps,
                    aef_real_t *x_end, aef_real_t *coef, aef_real_t *work)
{
    const unsigned nx = s->nx, stride = AEF_TAYLOR_TERMS + 1;
    aef_real_t *v = work, *w = work + nx, dt;
    unsigned step, k, i, j;
    if (substeps < 1) {
        substeps = 1;
    }
    dt = tau / (aef_real_t)substeps;
    if (x_end != x0) {
        memcpy(x_end, x0, nx * sizeof *x_end);
    }
    for (step = 0; step < substeps; ++step) {
        /* v_1 = dt (A x + g); v_{k+1} = dt/(k+1) A v_k; x(dt) = x + sum v_k */
        aef_ssm_apply(s, config, x_end, acc, v);
        if (coef != NULL) {
            for (j = 0; j < s->nj; ++j) {
                coef[j * stride] = aef_ssm_joint_eps(s, j, x_end);
            }
        }
        for (k = 1; k <= AEF_TAYLOR_TERMS; ++k) {
            aef_real_t *t;
            if (k > 1) {
                aef_ssm_apply(s, config, v, NULL, w);
                t = v;
                v = w;
                w = t;
            }
            {
                const aef_real_t f = dt / (aef_real_t)k;
                for (i = 0; i < nx; ++i) {
                    v[i] *= f;
                }
            }
            for (i = 0; i < nx; ++i) {
                x_end[i] += v[i];
            }
            if (coef != NULL) {
                for (j = 0; j < s->nj; ++j) {
                    coef[j * stride + k] = aef_ssm_joint_eps(s, j, v);
                }
            }
        }
    }
}

void aef_ssm_dense_row(const aef_ssm_t *s, unsigned config, unsigned r,
                       aef_real_t *row)
{
    const unsigned n = s->n, nx = s->nx, nm = s->nm;
    unsigned i, k, j;
    for (k = 0; k < nx; ++k) {
        row[k] = AEF_R(0.0);
    }
    if (r < n) { /* q' */
        row[n + r] = AEF_R(1.0);
    } else if (r < 2 * n) { /* q'' */
        i = r - n;
        for (k = 0; k < nx; ++k) {
            row[k] = s->Z[i * nx + k];
        }
        for (j = 0; j < s->nj; ++j) {
            if (config & (1u << j)) {
                aef_real_t f = s->dk[j] * s->Bv[i * s->nv + s->nu + j];
                for (k = 0; k < n; ++k) {
                    row[k] += f * s->model->joint_c[j * n + k];
                }
            }
        }
    } else { /* lag states */
        k = r - 2 * n;
        row[2 * n + k] = s->u_over_b * s->model->R[k];
        for (i = 0; i < nm; ++i) {
            row[n + i] = s->model->E[k * nm + i];
        }
    }
}

void aef_ssm_dense(const aef_ssm_t *s, unsigned config, aef_real_t *a)
{
    unsigned r;
    for (r = 0; r < s->nx; ++r) {
        aef_ssm_dense_row(s, config, r, a + (size_t)r * s->nx);
    }
}

aef_status_t aef_ssm_eigenvalues(const aef_ssm_t *s, unsigned config,
                                 aef_real_t *wr, aef_real_t *wi, aef_real_t *work)
{
    if (s == NULL || wr == NULL || wi == NULL || work == NULL) {
        return AEF_ERR_NULL;
    }
    if (config >= (1u << s->nj)) {
        return AEF_ERR_RANGE;
    }
    aef_ssm_dense(s, config, work);
    return aef_eig_real(work, s->nx, wr, wi);
}
