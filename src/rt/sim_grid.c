/* aefin runtime: the integrator's step grid, made at a condition change
 * (sim_parts.h, sim.h "Method"). */
#include "aefin/rt/sim_parts.h"

#include <math.h>
#include <string.h>

/* rho = ||A_c|| dt the grid aims at; 2^-53, the truncation the Taylor
 * terms must reach (relative, in the balanced norm). */
#define GRID_RHO 1.0
#define TRUNC_TOL 1.1102230246251565e-16
#define MAX_SUBSTEPS 1000000.0

/* K: the fewest terms (at least 8) with rho^(K+1) / (K+1)! <= 2^-53, or 0
 * when more than AEF_SIM_MAX_TERMS would be needed. */
static unsigned terms_for(double rho)
{
    double t = 1.0;
    unsigned k;
    for (k = 1; k <= AEF_SIM_MAX_TERMS + 1; ++k) {
        t *= rho / (double)k;
        if (k > 8 && t <= TRUNC_TOL) {
            return k - 1;
        }
    }
    return 0;
}

/* P_c(dt) into p by exact Taylor propagation of every column. */
static void discretize(aef_sim_t *sim, unsigned c, double *p)
{
    const aef_ssm_t *s = &sim->ssm;
    const unsigned nx = s->nx, nv = s->nv, cols = nx + nv;
    const double m = ceil(sim->conf[c].norm * sim->dt / AEF_TAYLOR_THETA);
    const unsigned sub = m < 1.0 ? 1u : (unsigned)m;
    unsigned k, i;
    memset(p, 0, AEF_SIM_MAT * sizeof *p); /* padding rows stay zero */
    for (k = 0; k < cols; ++k) {
        memset(sim->seg, 0, nx * sizeof sim->seg[0]);
        if (k < nx) { /* column k of Phi: response to the unit state e_k */
            sim->seg[k] = 1.0;
            aef_ssm_taylor(s, c, sim->seg, NULL, sim->dt, sub, sim->x1, NULL,
                           sim->work);
        } else { /* column of Gamma: unit forcing from rest */
            for (i = 0; i < s->n; ++i) {
                sim->acc[i] = s->Bv[i * nv + (k - nx)];
            }
            aef_ssm_taylor(s, c, sim->seg, sim->acc, sim->dt, sub, sim->x1,
                           NULL, sim->work);
        }
        for (i = 0; i < nx; ++i) {
            p[aef_sim_blk(i, k, cols)] = sim->x1[i];
        }
    }
}

/* out = p1 o prev: [Phi1 Phi | Phi1 Gamma + Gamma1], column by column as
 * products of p1 with [column of prev; 0] or [column of Gamma; e_k]. */
static void compose(aef_sim_t *sim, const double *p1, const double *prev, double *out)
{
    const unsigned nx = sim->ssm.nx, nv = sim->ssm.nv, cols = nx + nv;
    double *col = sim->seg, *y = sim->x1, *e = sim->rowbuf[0];
    unsigned k, l;
    memset(out, 0, AEF_SIM_MAT * sizeof *out);
    memset(e, 0, nv * sizeof *e);
    for (k = 0; k < cols; ++k) {
        for (l = 0; l < nx; ++l) {
            col[l] = prev[aef_sim_blk(l, k, cols)];
        }
        if (k >= nx) {
            e[k - nx] = 1.0;
        }
        aef_sim_matvec(p1, nx, nx, nv, col, e, y);
        if (k >= nx) {
            e[k - nx] = 0.0;
        }
        for (l = 0; l < nx; ++l) {
            out[aef_sim_blk(l, k, cols)] = y[l];
        }
    }
}

/* Joint j's rows of transition p (eps_j and its rate after it, on
 * [x; v]) into rows 2 i and 2 i + 1 of its grid row set, and into `last`
 * for the final transition. */
static void joint_rows(const aef_ssm_t *s, unsigned j, const double *p, unsigned i,
                       int final, aef_sim_conf_t *cf)
{
    const unsigned n = s->n, cols = s->nx + s->nv;
    const double *cj = s->model->joint_c + (size_t)j * n;
    unsigned r, k;
    for (k = 0; k < cols; ++k) {
        double e = 0.0, d = 0.0;
        for (r = 0; r < n; ++r) {
            e += cj[r] * p[aef_sim_blk(r, k, cols)];
            d += cj[r] * p[aef_sim_blk(n + r, k, cols)];
        }
        cf->grid[j][aef_sim_blk(2 * i, k, cols)] = e;
        cf->grid[j][aef_sim_blk(2 * i + 1, k, cols)] = d;
        if (final) {
            cf->last[j][0][k] = e;
            cf->last[j][1][k] = d;
        }
    }
}

/*
 * Taylor rows of joint j in configuration c over one sub-interval: with
 * the augmented Abar = [A_c, Bf; 0, 0] on z = [x; v] (v constant),
 * eps_j(s dt) = [c_j; 0] . exp(Abar s dt) z, so T_0 = [c_j; 0] and
 * T_m = T_(m-1) Abar dt / m, into the blocked row set t. a: A_c dense
 * (nx x nx).
 */
static void taylor_rows(aef_sim_t *sim, unsigned j, const double *a, double *t)
{
    const aef_ssm_t *s = &sim->ssm;
    const unsigned n = s->n, nx = s->nx, nv = s->nv, cols = nx + nv;
    const double *cj = s->model->joint_c + (size_t)j * n;
    double *prev = sim->rowbuf[0], *cur = sim->rowbuf[1];
    unsigned m, k, i;
    memset(t, 0, sizeof sim->conf[0].taylor[0]);
    memset(prev, 0, cols * sizeof *prev);
    memcpy(prev, cj, n * sizeof *cj);
    for (m = 0;; ++m) {
        const double f = sim->dt / (double)(m + 1);
        for (k = 0; k < cols; ++k) {
            t[aef_sim_blk(m, k, cols)] = prev[k];
        }
        if (m == sim->nterms) {
            break;
        }
        for (k = 0; k < nx; ++k) {
            double acc = 0.0;
            for (i = 0; i < nx; ++i) {
                acc += prev[i] * a[i * nx + k];
            }
            cur[k] = f * acc;
        }
        for (k = 0; k < nv; ++k) {
            double acc = 0.0;
            for (i = 0; i < n; ++i) {
                acc += prev[n + i] * s->Bv[i * nv + k];
            }
            cur[nx + k] = f * acc;
        }
        {
            double *sw = prev;
            prev = cur;
            cur = sw;
        }
    }
}

/* Correction vectors of joint j into configuration c: G_0 = dt g_j,
 * G_k = (dt / k) A_c G_(k-1), g_j = [0; Bv column of joint j; 0], as the
 * columns of the nx x K blocked matrix g. */
static void correction_vectors(aef_sim_t *sim, unsigned c, unsigned j, double *g)
{
    const aef_ssm_t *s = &sim->ssm;
    const unsigned n = s->n, nx = s->nx, K = sim->nterms;
    double *prev = sim->seg, *cur = sim->x1;
    unsigned k, i;
    memset(g, 0, sizeof sim->conf[0].gcorr[0]);
    memset(prev, 0, nx * sizeof *prev);
    for (i = 0; i < n; ++i) {
        prev[n + i] = sim->dt * s->Bv[i * s->nv + s->nu + j];
    }
    for (k = 0;; ++k) {
        for (i = 0; i < nx; ++i) {
            g[aef_sim_blk(i, k, K)] = prev[i];
        }
        if (k + 1 == K) {
            break;
        }
        aef_ssm_apply(s, c, prev, NULL, cur);
        for (i = 0; i < nx; ++i) {
            cur[i] *= sim->dt / (double)(k + 1);
        }
        {
            double *sw = prev;
            prev = cur;
            cur = sw;
        }
    }
}

aef_status_t aef_sim_grid_build(aef_sim_t *sim)
{
    const aef_ssm_t *s = &sim->ssm;
    double nmax = 0.0, ngrid;
    unsigned c, i, j;
    sim->nconf = 1u << s->nj;
    for (c = 0; c < sim->nconf; ++c) {
        /* the configuration's first transition slot is the scratch */
        sim->conf[c].norm = aef_ssm_norm(s, c, sim->conf[c].pg[0]);
        if (!(sim->conf[c].norm * sim->h / AEF_TAYLOR_THETA < MAX_SUBSTEPS)) {
            return AEF_ERR_RANGE;
        }
        nmax = sim->conf[c].norm > nmax ? sim->conf[c].norm : nmax;
    }
    ngrid = ceil(nmax * sim->h / GRID_RHO);
    ngrid = ngrid < 1.0 ? 1.0 : ngrid > AEF_SIM_MAX_GRID ? AEF_SIM_MAX_GRID : ngrid;
    sim->ngrid = (unsigned)ngrid;
    sim->dt = sim->h / ngrid;
    sim->rho = nmax * sim->dt;
    sim->nterms = terms_for(sim->rho);
    if (sim->nterms == 0) {
        return AEF_ERR_RANGE;
    }
    for (i = 0; i < sim->nterms; ++i) {
        sim->inv[i] = 1.0 / (double)(i + 1);
    }
    for (c = 0; c < sim->nconf; ++c) {
        aef_sim_conf_t *cf = &sim->conf[c];
        double *a = cf->pg[sim->ngrid - 1]; /* scratch until composed */
        aef_ssm_dense(s, c, a);
        for (j = 0; j < s->nj; ++j) {
            taylor_rows(sim, j, a, cf->taylor[j]);
            correction_vectors(sim, c, j, cf->gcorr[j]);
        }
        discretize(sim, c, cf->pg[0]);
        for (i = 1; i < sim->ngrid; ++i) {
            compose(sim, cf->pg[0], cf->pg[i - 1], cf->pg[i]);
        }
        for (j = 0; j < s->nj; ++j) {
            memset(cf->grid[j], 0, sizeof cf->grid[j]);
            for (i = 0; i < sim->ngrid; ++i) {
                joint_rows(s, j, cf->pg[i], i, i + 1 == sim->ngrid, cf);
            }
        }
    }
    return AEF_OK;
}
