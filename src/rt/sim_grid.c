/* aefin runtime: the integrator's per-condition data (sim_parts.h, sim.h
 * "Method"), made by a preparation that runs in units of bounded work, so
 * that it can be sliced between the steps of a running loop
 * (aef_sim_prepare) or run at once (aef_sim_set_condition). */
#include "aefin/rt/sim_parts.h"

#include <math.h>
#include <string.h>

#include "aefin/rt/eig.h"

/* rho = ||A_c|| dt the grid aims at; the unit roundoff (2^-53, 2^-24 in
 * float), the truncation the Taylor terms must reach (relative, in the
 * balanced norm); balancing sweeps
 * (Parlett-Reinsch converges in a few; a cap keeps the work bounded, and
 * a norm of a partly balanced matrix still bounds the series). */
#define GRID_RHO AEF_R(1.0)
#define TRUNC_TOL AEF_REAL_EPS
#define MAX_SWEEPS 32u
#define MAX_STEP_NORM AEF_R(1e6) /* ||A_c|| h beyond which a step is refused */

/* The preparation's phases, in order (prep.phase; 0: none). Each unit of
 * a phase does a bounded piece and moves the cursors. */
enum {
    PH_NONE, PH_ROWS, PH_FACTOR, PH_SOLVE, PH_FINISH, /* the state space */
    PH_NDENSE, PH_NBAL, PH_NSUM,                      /* per c: its norm */
    PH_GRID,                                          /* N and K */
    PH_TDENSE, PH_TAYLOR, PH_GCORR, PH_DISC, PH_COMPOSE, PH_JROWS, /* per c */
    PH_DONE
};

#define INV(q) (AEF_R(1.0) / AEF_R(q))
const aef_real_t aef_sim_inv[AEF_SIM_INV_LEN] = {
    INV(1), INV(2), INV(3), INV(4), INV(5), INV(6), INV(7), INV(8),
    INV(9), INV(10), INV(11), INV(12), INV(13), INV(14), INV(15), INV(16),
    INV(17), INV(18), INV(19), INV(20), INV(21), INV(22), INV(23), INV(24),
    INV(25), INV(26), INV(27), INV(28), INV(29), INV(30), INV(31), INV(32),
    INV(33), INV(34), INV(35), INV(36), INV(37), INV(38), INV(39), INV(40),
    INV(41), INV(42), INV(43), INV(44), INV(45), INV(46), INV(47), INV(48),
    INV(49), INV(50), INV(51), INV(52), INV(53), INV(54), INV(55), INV(56),
    INV(57), INV(58), INV(59), INV(60), INV(61), INV(62), INV(63), INV(64)};
#undef INV

/* K: the fewest terms (at least 8) with rho^(K+1) / (K+1)! <= TRUNC_TOL, or 0
 * when more than AEF_SIM_MAX_TERMS would be needed. */
static unsigned terms_for(aef_real_t rho)
{
    aef_real_t t = AEF_R(1.0);
    unsigned k;
    for (k = 1; k <= AEF_SIM_MAX_TERMS + 1; ++k) {
        t *= rho * aef_sim_inv[k - 1];
        if (k > 8 && t <= TRUNC_TOL) {
            return k - 1;
        }
    }
    return 0;
}

/* Row m of joint j's Taylor rows: T_0 = [c_j; 0], T_m = T_(m-1) Abar dt / m
 * with the augmented Abar = [A_c, Bf; 0, 0] on z = [x; v] (v constant), so
 * eps_j(s dt) = sum_m (T_m . z) s^m. a: A_c dense; prev/cur: the rows.
 * Done in two halves for m > 0 (half 0: the rows i < nx/2 of A_c; half 1:
 * the rest, Bf, the scaling and the store), each entry summed in the order
 * of i either way; the products run along the rows of A_c (contiguous). */
static void taylor_row(const aef_sim_bank_t *b, unsigned j, unsigned m, unsigned half,
                       const aef_real_t *a, const aef_real_t *prev, aef_real_t *cur,
                       aef_real_t *t)
{
    const aef_ssm_t *s = &b->ssm;
    const unsigned n = s->n, nx = s->nx, nv = s->nv, cols = nx + nv, mid = nx / 2;
    unsigned k, i;
    if (half == 0) {
        for (k = 0; k < cols; ++k) {
            cur[k] = AEF_R(0.0);
        }
    }
    if (m == 0) {
        memcpy(cur, s->model->joint_c + (size_t)j * n, n * sizeof *cur);
    } else {
        for (i = half == 0 ? 0 : mid; i < (half == 0 ? mid : nx); ++i) {
            const aef_real_t r = prev[i], *ai = a + (size_t)i * nx;
            if (r != AEF_R(0.0)) {
                for (k = 0; k < nx; ++k) {
                    cur[k] += r * ai[k];
                }
            }
        }
        if (half == 0) {
            return;
        }
        for (i = 0; i < n; ++i) {
            const aef_real_t r = prev[n + i], *bi = s->Bv + (size_t)i * nv;
            if (r != AEF_R(0.0)) {
                for (k = 0; k < nv; ++k) {
                    cur[nx + k] += r * bi[k];
                }
            }
        }
        for (k = 0; k < cols; ++k) {
            cur[k] *= b->dt * aef_sim_inv[m - 1];
        }
    }
    for (k = 0; k < cols; ++k) {
        t[aef_sim_blk(m, k, cols)] = cur[k];
    }
}

/* c . column k of rows r0 .. r0 + nr - 1 of the blocked p (cols columns),
 * summed in the order of the rows. */
static aef_real_t column_dot(const aef_real_t *p, unsigned r0, unsigned nr, unsigned k,
                             unsigned cols, const aef_real_t *c)
{
    aef_real_t acc = AEF_R(0.0);
    unsigned r = r0;
    while (r < r0 + nr) {
        const aef_real_t *blk = p + (size_t)(r / AEF_SIM_BLOCK) * cols * AEF_SIM_BLOCK +
                                (size_t)k * AEF_SIM_BLOCK;
        unsigned rr;
        for (rr = r % AEF_SIM_BLOCK; rr < AEF_SIM_BLOCK && r < r0 + nr; ++rr, ++r) {
            acc += c[r - r0] * blk[rr];
        }
    }
    return acc;
}

/* Joint j's row of transition p, eps_j (rate 0) or its rate (rate 1)
 * after it, on [x; v]: into row 2 i + rate of its grid row set, and into
 * `last` for the full step. */
static void joint_row(const aef_sim_bank_t *b, unsigned j, unsigned i, unsigned rate,
                      aef_sim_conf_t *cf)
{
    const aef_ssm_t *s = &b->ssm;
    const unsigned n = s->n, cols = s->nx + s->nv;
    const aef_real_t *cj = s->model->joint_c + (size_t)j * n, *p = cf->pg[i];
    unsigned k;
    for (k = 0; k < cols; ++k) {
        const aef_real_t e = column_dot(p, rate * n, n, k, cols, cj);
        cf->grid[j][aef_sim_blk(2 * i + rate, k, cols)] = e;
        if (i + 1 == b->ngrid) {
            cf->last[j][2 * k + rate] = e;
        }
    }
}

/*
 * The weighted cost of the unit the preparation stands at, in multiply-add
 * equivalents: its multiply-adds times a weight for the instructions a
 * multiply-add of that unit costs against one of the step's (its
 * divisions, strided or absolute-value loops, copies), measured on
 * Cortex-M7 and M4F (README, "Firmware"): a slice of at most one normal
 * step's weighted work then takes at most two normal steps' instructions.
 */
static unsigned long unit_cost(const aef_sim_t *sim)
{
    const aef_sim_prep_t *p = &sim->prep;
    const aef_sim_bank_t *b = &sim->bank[p->bank];
    const aef_ssm_t *s = &b->ssm;
    const unsigned long n = s->n, nx = s->nx, cols = s->nx + s->nv;
    const unsigned long apply = n * nx + (unsigned long)s->nl * s->nm;
    switch (p->phase) {
    case PH_ROWS: /* with a schedule's interpolation (schedule.h) */
        return 2 * n * nx + 2 * (3 * s->nm + (s->nl + n - 1) / n * s->nm);
    case PH_FACTOR:
        return 3 * (n - p->i) * (n - p->i) + 4 * n;
    case PH_SOLVE:
        return 3 * n * n;
    case PH_FINISH:
        return n * nx;
    case PH_NDENSE:
    case PH_TDENSE:
        return 4 * nx;
    case PH_NBAL:
        return 8 * nx;
    case PH_NSUM:
        return 4 * nx;
    case PH_GRID:
        return 4ul * (AEF_SIM_MAX_TERMS + AEF_MAX_CONFIGS);
    case PH_TAYLOR: /* a half of a row's product */
        return (3 * (nx * nx + n * s->nv)) / 4 + 2 * cols;
    case PH_GCORR:
    case PH_DISC:
        return 2 * (apply + 2 * nx);
    case PH_COMPOSE:
        return nx * cols + 4 * nx;
    case PH_JROWS:
        return 3 * n * cols;
    default:
        return 0;
    }
}

/* Row p->i of A_c (configuration p->c) into the row-major scratch a;
 * 1 after the last row. */
static int dense_row(aef_sim_prep_t *p, const aef_ssm_t *s, aef_real_t *a)
{
    aef_ssm_dense_row(s, p->c, p->i, a + (size_t)p->i * s->nx);
    return ++p->i == s->nx;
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
 * One unit of the preparation (its weighted cost: unit_cost). Errors go to
 * p->status and end the preparation (phase PH_NONE).
 */
static void unit(aef_sim_t *sim)
{
    aef_sim_prep_t *p = &sim->prep;
    aef_sim_bank_t *b = &sim->bank[p->bank];
    aef_ssm_t *s = &b->ssm;
    const unsigned n = s->n, nx = s->nx, nv = s->nv, cols = nx + nv;
    aef_sim_conf_t *cf = &b->conf[p->c];
    aef_status_t st = AEF_OK;
    unsigned k;
    switch (p->phase) {
    case PH_ROWS: /* a schedule's row of the aerodynamics at mach, then the
                   * state space's */
        if (sim->sched != NULL) {
            aef_schedule_interp_row(sim->sched, b->lo, b->w, p->i, &b->aero);
        }
        aef_ssm_form_row(s, p->i);
        if (++p->i == n) {
            p->i = 0;
            p->phase = PH_FACTOR;
        }
        break;
    case PH_FACTOR:
        st = aef_ssm_factor_step(s, p->i);
        if (++p->i == n) {
            p->i = 0;
            p->phase = PH_SOLVE;
        }
        break;
    case PH_SOLVE:
        aef_ssm_solve_column(s, p->i);
        if (++p->i == cols) {
            p->i = 0;
            p->phase = PH_FINISH;
        }
        break;
    case PH_FINISH:
        st = aef_ssm_finish(s);
        b->nconf = 1u << s->nj;
        p->c = 0;
        p->phase = PH_NDENSE;
        break;
    case PH_NDENSE: /* row i of A_c into the first transition, the scratch */
        if (dense_row(p, s, cf->pg[0])) {
            p->i = 1;
            p->sweeps = 0;
            p->scaled = 0;
            p->phase = PH_NBAL;
        }
        break;
    case PH_NBAL: /* one row of a balancing sweep */
        p->scaled |= aef_eig_balance_row(cf->pg[0], nx, p->i);
        if (++p->i > nx) {
            p->i = 1;
            if (!p->scaled || ++p->sweeps == MAX_SWEEPS) {
                p->i = 0;
                p->phase = PH_NSUM;
            }
            p->scaled = 0;
        }
        break;
    case PH_NSUM: { /* the largest absolute row sum, a row at a time */
        aef_real_t r = AEF_R(0.0);
        if (p->i == 0) {
            cf->norm = AEF_R(0.0);
        }
        for (k = 0; k < nx; ++k) {
            r += AEF_FABS(cf->pg[0][p->i * nx + k]);
        }
        cf->norm = r > cf->norm ? r : cf->norm;
        if (++p->i == nx) {
            if (!(cf->norm * b->h < MAX_STEP_NORM)) {
                st = AEF_ERR_RANGE;
            }
            next_conf(p, b, PH_NDENSE, PH_GRID);
        }
        break;
    }
    case PH_GRID: {
        aef_real_t nmax = AEF_R(0.0), ngrid;
        unsigned c;
        for (c = 0; c < b->nconf; ++c) {
            nmax = b->conf[c].norm > nmax ? b->conf[c].norm : nmax;
        }
        ngrid = AEF_CEIL(nmax * b->h / GRID_RHO);
        ngrid = ngrid < AEF_R(1.0) ? AEF_R(1.0) : ngrid > AEF_SIM_MAX_GRID ? AEF_SIM_MAX_GRID : ngrid;
        b->ngrid = (unsigned)ngrid;
        b->dt = b->h / ngrid;
        b->rho = nmax * b->dt;
        b->nterms = terms_for(b->rho);
        if (b->nterms == 0) {
            st = AEF_ERR_RANGE;
        }
        p->c = 0;
        p->phase = PH_TDENSE;
        break;
    }
    case PH_TDENSE: /* row i of A_c into the last transition, the scratch
                     * until composed (the first holds the balanced one) */
        if (dense_row(p, s, cf->pg[b->ngrid - 1])) {
            p->i = 0;
            p->j = p->k = 0;
            p->phase = s->nj > 0 ? PH_TAYLOR : PH_GCORR;
        }
        break;
    case PH_TAYLOR: { /* Taylor row k of joint j, in halves */
        aef_real_t *prev = p->rowbuf[p->k % 2], *cur = p->rowbuf[(p->k + 1) % 2];
        taylor_row(b, p->j, p->k, p->half, cf->pg[b->ngrid - 1], prev, cur,
                   cf->taylor[p->j]);
        if (p->k > 0 && p->half == 0) {
            p->half = 1;
            break;
        }
        p->half = 0;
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
            memset(p->tv, 0, nx * sizeof p->tv[0]);
            for (k = 0; k < n; ++k) {
                p->tv[n + k] = b->dt * s->Bv[k * nv + s->nu + p->j];
            }
        } else {
            const aef_real_t f = b->dt * aef_sim_inv[p->k - 1];
            aef_ssm_apply(s, p->c, p->tv, NULL, p->tw);
            for (k = 0; k < nx; ++k) {
                p->tv[k] = p->tw[k] * f;
            }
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
                p->xe[p->i] = AEF_R(1.0);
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
            const aef_real_t f = b->dt * aef_sim_inv[p->k];
            aef_ssm_apply(s, p->c, p->tv, NULL, p->tw);
            for (k = 0; k < nx; ++k) {
                p->tv[k] = p->tw[k] * f;
                p->xe[k] += p->tv[k];
            }
        }
        if (++p->k == b->nterms) {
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
        const aef_real_t *prev = cf->pg[p->i - 1];
        aef_real_t *out = cf->pg[p->i];
        for (k = 0; k < nx; ++k) {
            p->col[k] = prev[aef_sim_blk(k, p->k, cols)];
        }
        memset(p->e, 0, nv * sizeof p->e[0]);
        if (p->k >= nx) {
            p->e[p->k - nx] = AEF_R(1.0);
        }
        aef_sim_matvec(cf->pg[0], nx, nx, nv, p->col, p->e, p->y);
        for (k = 0; k < nx; ++k) {
            out[aef_sim_blk(k, p->k, cols)] = p->y[k];
        }
        if (++p->k == cols) {
            p->k = 0;
            if (++p->i == b->ngrid) {
                p->i = 0;
                p->phase = PH_JROWS;
            }
        }
        break;
    }
    case PH_JROWS: /* joint j's row k (eps, rate) at grid point i */
        if (s->nj == 0) {
            next_conf(p, b, PH_TDENSE, PH_DONE);
            break;
        }
        joint_row(b, p->j, p->i, p->k, cf);
        if (++p->k < 2) {
            break;
        }
        p->k = 0;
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
}

/* The interval of mach in sim's schedule; one table takes its own only. */
static aef_status_t locate(const aef_sim_t *sim, aef_real_t mach, unsigned *lo,
                           aef_real_t *w)
{
    if (sim->sched != NULL) {
        return aef_schedule_locate(sim->sched, mach, lo, w);
    }
    if (!isfinite(mach)) {
        return AEF_ERR_NONFINITE;
    }
    *lo = 0;
    *w = AEF_R(0.0);
    return mach == sim->model->mach ? AEF_OK : AEF_ERR_RANGE;
}

aef_status_t aef_sim_grid_begin(aef_sim_t *sim, unsigned bank, aef_real_t U,
                                aef_real_t rho, aef_real_t mach, aef_real_t h)
{
    aef_sim_prep_t *p = &sim->prep;
    aef_sim_bank_t *b = &sim->bank[bank];
    aef_status_t st;
    unsigned lo;
    aef_real_t w;
    if (!isfinite(h)) {
        return AEF_ERR_NONFINITE;
    }
    if (!(h > AEF_R(0.0))) {
        return AEF_ERR_RANGE;
    }
    st = locate(sim, mach, &lo, &w);
    if (st != AEF_OK) {
        return st;
    }
    /* the dimensions and scalars are the schedule's first table's */
    st = aef_ssm_begin(&b->ssm, sim->model, U, rho);
    if (st != AEF_OK) {
        return st;
    }
    b->mach = mach;
    b->lo = lo;
    b->w = w;
    if (sim->sched != NULL) {
        aef_schedule_view(sim->sched, lo, w, mach, &b->aero);
        b->ssm.model = &b->aero.model;
    }
    b->h = h;
    p->bank = bank;
    p->c = p->i = p->j = p->k = p->half = 0;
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
    /* units while the next fits the budget, at least one */
    do {
        spent += unit_cost(sim);
        unit(sim);
    } while (p->phase != PH_DONE && p->phase != PH_NONE &&
             spent + unit_cost(sim) <= budget);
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
