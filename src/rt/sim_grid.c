/* aefin runtime: the integrator's per-condition data (sim_parts.h, sim.h
 * "Method"), made by a preparation that runs in units of bounded work, so
 * that it can be sliced between the steps of a running loop
 * (aef_sim_prepare) or run at once (aef_sim_set_condition). */
#include "aefin/rt/sim_parts.h"

#include <math.h>
#include <string.h>

#include "aefin/rt/eig.h"

/* rho = ||A_c|| dt the grid aims at; 2^-53, the truncation the Taylor
 * terms must reach (relative, in the balanced norm); balancing sweeps
 * (Parlett-Reinsch converges in a few; a cap keeps the work bounded, and
 * a norm of a partly balanced matrix still bounds the series). */
#define GRID_RHO 1.0
#define TRUNC_TOL 1.1102230246251565e-16
#define MAX_SWEEPS 32u
#define MAX_STEP_NORM 1e6 /* ||A_c|| h beyond which a step is refused */

/* The preparation's phases, in order (prep.phase; 0: none). Each unit of
 * a phase does a bounded piece and moves the cursors. */
enum {
    PH_NONE, PH_ROWS, PH_FACTOR, PH_SOLVE, PH_FINISH, /* the state space */
    PH_NDENSE, PH_NBAL, PH_NSUM,                      /* per c: its norm */
    PH_GRID,                                          /* N and K */
    PH_TDENSE, PH_TAYLOR, PH_GCORR, PH_DISC, PH_COMPOSE, PH_JROWS, /* per c */
    PH_DONE
};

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

/* Zero the padding rows (nx .. pad) of a blocked matrix of `cols`
 * columns: the rows below are all written. */
static void zero_padding(double *p, unsigned nx, unsigned cols)
{
    unsigned r, k;
    for (r = nx; r < AEF_SIM_PAD(nx); ++r) {
        for (k = 0; k < cols; ++k) {
            p[aef_sim_blk(r, k, cols)] = 0.0;
        }
    }
}

/* Row m of joint j's Taylor rows: T_0 = [c_j; 0], T_m = T_(m-1) Abar dt / m
 * with the augmented Abar = [A_c, Bf; 0, 0] on z = [x; v] (v constant), so
 * eps_j(s dt) = sum_m (T_m . z) s^m. a: A_c dense; prev/cur: the rows. */
static void taylor_row(const aef_sim_bank_t *b, unsigned j, unsigned m,
                       const double *a, double *prev, double *cur, double *t)
{
    const aef_ssm_t *s = &b->ssm;
    const unsigned n = s->n, nx = s->nx, nv = s->nv, cols = nx + nv;
    unsigned k, i;
    if (m == 0) {
        memset(t, 0, sizeof b->conf[0].taylor[0]);
        memset(cur, 0, cols * sizeof *cur);
        memcpy(cur, s->model->joint_c + (size_t)j * n, n * sizeof *cur);
    } else {
        const double f = b->dt / (double)m;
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
    }
    for (k = 0; k < cols; ++k) {
        t[aef_sim_blk(m, k, cols)] = cur[k];
    }
}

/* Joint j's rows of transition p (eps_j and its rate after it, on [x; v])
 * into rows 2 i and 2 i + 1 of its grid row set, and into `last` for the
 * full step. */
static void joint_rows(const aef_sim_bank_t *b, unsigned j, unsigned i,
                       aef_sim_conf_t *cf)
{
    const aef_ssm_t *s = &b->ssm;
    const unsigned n = s->n, cols = s->nx + s->nv;
    const double *cj = s->model->joint_c + (size_t)j * n, *p = cf->pg[i];
    unsigned r, k;
    for (k = 0; k < cols; ++k) {
        double e = 0.0, d = 0.0;
        for (r = 0; r < n; ++r) {
            e += cj[r] * p[aef_sim_blk(r, k, cols)];
            d += cj[r] * p[aef_sim_blk(n + r, k, cols)];
        }
        cf->grid[j][aef_sim_blk(2 * i, k, cols)] = e;
        cf->grid[j][aef_sim_blk(2 * i + 1, k, cols)] = d;
        if (i + 1 == b->ngrid) {
            cf->last[j][0][k] = e;
            cf->last[j][1][k] = d;
        }
    }
}

/* Move to the next configuration's `phase`, or to `next` after the last. */
static void next_conf(aef_sim_prep_t *p, const aef_sim_bank_t *b, int phase, int next)
{
    p->i = p->j = p->k = 0;
    if (++p->c < b->nconf) {
        p->phase = phase;
    } else {
        p->c = 0;
        p->phase = next;
    }
}

/*
 * One unit of the preparation: at most AEF_SIM_UNIT_MAX(nx, nv)
 * multiply-adds, returned (its nominal count). Errors go to p->status and
 * end the preparation (phase PH_NONE).
 */
static unsigned long unit(aef_sim_t *sim)
{
    aef_sim_prep_t *p = &sim->prep;
    aef_sim_bank_t *b = &sim->bank[p->bank];
    aef_ssm_t *s = &b->ssm;
    const unsigned n = s->n, nx = s->nx, nv = s->nv, cols = nx + nv;
    const unsigned long apply = (unsigned long)n * nx + (unsigned long)s->nl * s->nm;
    aef_sim_conf_t *cf = &b->conf[p->c];
    aef_status_t st = AEF_OK;
    unsigned long cost = 0;
    unsigned k;
    switch (p->phase) {
    case PH_ROWS:
        aef_ssm_form_row(s, p->i);
        cost = (unsigned long)n * nx;
        if (++p->i == n) {
            p->i = 0;
            p->phase = PH_FACTOR;
        }
        break;
    case PH_FACTOR:
        st = aef_ssm_factor_step(s, p->i);
        cost = (unsigned long)(n - p->i) * (n - p->i);
        if (++p->i == n) {
            p->i = 0;
            p->phase = PH_SOLVE;
        }
        break;
    case PH_SOLVE:
        aef_ssm_solve_column(s, p->i);
        cost = (unsigned long)n * n;
        if (++p->i == cols) {
            p->i = 0;
            p->phase = PH_FINISH;
        }
        break;
    case PH_FINISH:
        st = aef_ssm_finish(s);
        b->nconf = 1u << s->nj;
        cost = (unsigned long)n * nx;
        p->c = 0;
        p->phase = PH_NDENSE;
        break;
    case PH_NDENSE: /* the configuration's first transition is the scratch */
        aef_ssm_dense(s, p->c, cf->pg[0]);
        cost = (unsigned long)nx * nx;
        p->i = 1;
        p->sweeps = 0;
        p->scaled = 0;
        p->phase = PH_NBAL;
        break;
    case PH_NBAL: /* one row of a balancing sweep */
        p->scaled |= aef_eig_balance_row(cf->pg[0], nx, p->i);
        cost = 2ul * nx;
        if (++p->i > nx) {
            p->i = 1;
            if (!p->scaled || ++p->sweeps == MAX_SWEEPS) {
                p->phase = PH_NSUM;
            }
            p->scaled = 0;
        }
        break;
    case PH_NSUM: {
        double norm = 0.0;
        unsigned i;
        for (i = 0; i < nx; ++i) {
            double r = 0.0;
            for (k = 0; k < nx; ++k) {
                r += fabs(cf->pg[0][i * nx + k]);
            }
            norm = r > norm ? r : norm;
        }
        cf->norm = norm;
        cost = (unsigned long)nx * nx;
        if (!(norm * b->h < MAX_STEP_NORM)) {
            st = AEF_ERR_RANGE;
        }
        next_conf(p, b, PH_NDENSE, PH_GRID);
        break;
    }
    case PH_GRID: {
        double nmax = 0.0, ngrid;
        unsigned c;
        for (c = 0; c < b->nconf; ++c) {
            nmax = b->conf[c].norm > nmax ? b->conf[c].norm : nmax;
        }
        ngrid = ceil(nmax * b->h / GRID_RHO);
        ngrid = ngrid < 1.0 ? 1.0 : ngrid > AEF_SIM_MAX_GRID ? AEF_SIM_MAX_GRID : ngrid;
        b->ngrid = (unsigned)ngrid;
        b->dt = b->h / ngrid;
        b->rho = nmax * b->dt;
        b->nterms = terms_for(b->rho);
        if (b->nterms == 0) {
            st = AEF_ERR_RANGE;
        }
        for (k = 0; k < b->nterms; ++k) {
            b->inv[k] = 1.0 / (double)(k + 1);
        }
        cost = b->nterms;
        p->c = 0;
        p->phase = PH_TDENSE;
        break;
    }
    case PH_TDENSE: /* A_c into the last transition, the scratch until composed */
        aef_ssm_dense(s, p->c, cf->pg[b->ngrid - 1]);
        cost = (unsigned long)nx * nx;
        p->j = p->k = 0;
        p->phase = s->nj > 0 ? PH_TAYLOR : PH_GCORR;
        break;
    case PH_TAYLOR: { /* Taylor row k of joint j */
        double *prev = p->rowbuf[p->k % 2], *cur = p->rowbuf[(p->k + 1) % 2];
        taylor_row(b, p->j, p->k, cf->pg[b->ngrid - 1], prev, cur, cf->taylor[p->j]);
        cost = (unsigned long)nx * nx + (unsigned long)n * nv;
        if (++p->k > b->nterms) {
            p->k = 0;
            if (++p->j == s->nj) {
                p->j = 0;
                p->phase = PH_GCORR;
            }
        }
        break;
    }
    case PH_GCORR: /* correction vector k of joint j: G_k = (dt/k) A_c G_(k-1) */
        if (s->nj == 0) {
            p->phase = PH_DISC;
            break;
        }
        if (p->k == 0) {
            memset(cf->gcorr[p->j], 0, sizeof cf->gcorr[p->j]);
            memset(p->tv, 0, nx * sizeof p->tv[0]);
            for (k = 0; k < n; ++k) {
                p->tv[n + k] = b->dt * s->Bv[k * nv + s->nu + p->j];
            }
        } else {
            aef_ssm_apply(s, p->c, p->tv, NULL, p->tw);
            for (k = 0; k < nx; ++k) {
                p->tv[k] = p->tw[k] * b->dt / (double)p->k;
            }
            cost = apply + nx;
        }
        for (k = 0; k < nx; ++k) {
            cf->gcorr[p->j][aef_sim_blk(k, p->k, b->nterms)] = p->tv[k];
        }
        if (++p->k == b->nterms) {
            p->k = 0;
            if (++p->j == s->nj) {
                p->j = 0;
                p->phase = PH_DISC;
            }
        }
        break;
    case PH_DISC: /* term k of column i of P_c(dt): x_e = sum_k (A dt)^k / k! z */
        if (p->k == 0) {
            memset(p->xe, 0, nx * sizeof p->xe[0]);
            memset(p->acc, 0, n * sizeof p->acc[0]);
            if (p->i < nx) { /* column i of Phi: from the unit state e_i */
                p->xe[p->i] = 1.0;
            } else { /* a column of Gamma: unit forcing from rest */
                for (k = 0; k < n; ++k) {
                    p->acc[k] = s->Bv[k * nv + (p->i - nx)];
                }
            }
            aef_ssm_apply(s, p->c, p->xe, p->acc, p->tv); /* dt (A x + acc) */
            for (k = 0; k < nx; ++k) {
                p->tv[k] *= b->dt;
                p->xe[k] += p->tv[k];
            }
        } else {
            aef_ssm_apply(s, p->c, p->tv, NULL, p->tw);
            for (k = 0; k < nx; ++k) {
                p->tv[k] = p->tw[k] * b->dt / (double)(p->k + 1);
                p->xe[k] += p->tv[k];
            }
        }
        cost = apply + 2ul * nx;
        if (++p->k == b->nterms) {
            if (p->i == 0) {
                zero_padding(cf->pg[0], nx, cols);
            }
            for (k = 0; k < nx; ++k) {
                cf->pg[0][aef_sim_blk(k, p->i, cols)] = p->xe[k];
            }
            p->k = 0;
            if (++p->i == cols) {
                p->i = 1; /* the next transition to compose */
                p->phase = b->ngrid > 1 ? PH_COMPOSE : PH_JROWS;
                if (b->ngrid == 1) {
                    p->i = 0;
                }
            }
        }
        break;
    case PH_COMPOSE: { /* column k of P(i + 1) = P(1) o P(i) */
        const double *prev = cf->pg[p->i - 1];
        double *out = cf->pg[p->i];
        for (k = 0; k < nx; ++k) {
            p->col[k] = prev[aef_sim_blk(k, p->k, cols)];
        }
        memset(p->e, 0, nv * sizeof p->e[0]);
        if (p->k >= nx) {
            p->e[p->k - nx] = 1.0;
        }
        aef_sim_matvec(cf->pg[0], nx, nx, nv, p->col, p->e, p->y);
        if (p->k == 0) {
            zero_padding(out, nx, cols);
        }
        for (k = 0; k < nx; ++k) {
            out[aef_sim_blk(k, p->k, cols)] = p->y[k];
        }
        cost = (unsigned long)nx * cols + 2ul * nx;
        if (++p->k == cols) {
            p->k = 0;
            if (++p->i == b->ngrid) {
                p->i = 0;
                p->phase = PH_JROWS;
            }
        }
        break;
    }
    case PH_JROWS: /* joint j's rows at grid point i */
        if (s->nj == 0) {
            next_conf(p, b, PH_TDENSE, PH_DONE);
            break;
        }
        if (p->i == 0) {
            memset(cf->grid[p->j], 0, sizeof cf->grid[p->j]);
        }
        joint_rows(b, p->j, p->i, cf);
        cost = 2ul * n * cols;
        if (++p->i == b->ngrid) {
            p->i = 0;
            if (++p->j == s->nj) {
                next_conf(p, b, PH_TDENSE, PH_DONE);
            }
        }
        break;
    default:
        break;
    }
    if (st != AEF_OK) {
        p->status = st;
        p->phase = PH_NONE;
    }
    return cost;
}

aef_status_t aef_sim_grid_begin(aef_sim_t *sim, unsigned bank, double U,
                                double rho, double h)
{
    aef_sim_prep_t *p = &sim->prep;
    aef_sim_bank_t *b = &sim->bank[bank];
    aef_status_t st;
    if (!isfinite(h)) {
        return AEF_ERR_NONFINITE;
    }
    if (!(h > 0.0)) {
        return AEF_ERR_RANGE;
    }
    st = aef_ssm_begin(&b->ssm, sim->model, U, rho);
    if (st != AEF_OK) {
        return st;
    }
    b->h = h;
    p->bank = bank;
    p->c = p->i = p->j = p->k = 0;
    p->work = 0;
    p->slices = 0;
    p->status = AEF_OK;
    p->phase = PH_ROWS;
    return AEF_OK;
}

aef_status_t aef_sim_grid_run(aef_sim_t *sim, unsigned long budget, int *done)
{
    aef_sim_prep_t *p = &sim->prep;
    unsigned long spent = 0;
    *done = 0;
    if (p->phase == PH_NONE) {
        return p->status != AEF_OK ? p->status : AEF_ERR_RANGE;
    }
    ++p->slices;
    while (p->phase != PH_DONE && p->phase != PH_NONE && spent < budget) {
        spent += unit(sim);
    }
    p->work += spent;
    if (p->phase == PH_NONE) {
        return p->status;
    }
    if (p->phase == PH_DONE) {
        p->phase = PH_NONE;
        *done = 1;
    }
    return AEF_OK;
}
