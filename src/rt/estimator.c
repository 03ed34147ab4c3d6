/*
 * aefin runtime: the switched steady-state Kalman filter (estimator.h).
 *
 * The gains' computation is a job in the workspace, cut into units of at
 * most AEF_EST_UNIT_MAX multiply-adds (a row or a column of an nx x nx
 * product, a step of the LU factorization, a solve's column), so that the
 * same code forms them at once (aef_est_gains) or a slice per tick
 * (aef_est_gains_begin, aef_est_gains_run). Per configuration c:
 *   setup   A0 = rho Phi_c^T, the measured rows C, G0 = C^T R^-1 C, H0 = Q;
 *   doubling (Chu, Fan & Lin 2005), until H stops changing:
 *           W = I + G H;  X1 = W^-1 A;  X2 = W^-1 G;
 *           G += A X2 A^T;  H += A^T H X1;  A = A X1;
 *   final   P- = H, PC = P- C^T, S = C PC + R (Cholesky), L = PC S^-1,
 *           P+ = P- - L PC^T, each output's and joint's variance on P+.
 * All of it in double, whatever the build's type (estimator.h,
 * "Precision"); the results are stored in the build's type. They go to
 * the workspace and are copied into the estimator when every
 * configuration is done, so that a slice-by-slice computation
 * leaves the previous gains in use until then.
 */
#include "aefin/rt/estimator.h"

#include <math.h>
#include <string.h>

#include "aefin/rt/sensors.h"
#include "aefin/rt/sim_parts.h"

enum {
    J_NONE,
    J_SETA,  /* row i of A0 = rho Phi^T */
    J_SETC,  /* measured row k of C */
    J_SETG,  /* row i of G0, and H0 with the last */
    J_W,     /* row i of W = I + G H */
    J_LU,    /* elimination step k of W's LU */
    J_X1,    /* column i of X1 = W^-1 A */
    J_X2,    /* column i of X2 = W^-1 G */
    J_GT,    /* row i of T = A X2 */
    J_GU,    /* row i of G += T A^T */
    J_HT,    /* row i of T = H X1 */
    J_HU,    /* row i of H += A^T T, the change measured */
    J_AN,    /* row i of W = A X1 (the new A) */
    J_ACOPY, /* A = W, G and H symmetrized, the convergence test */
    J_PC,    /* row i of PC = H C^T */
    J_S,     /* S = C PC + R and its Cholesky factor */
    J_L,     /* row i of L = PC S^-1 */
    J_PP,    /* row i of T = P+ = H - L PC^T */
    J_VY,    /* output i's variance */
    J_VJ,    /* joint i's variance, then the next configuration */
    J_DONE
};

/* Output i's row on the state in configuration c into v (nx): a position
 * its row on q, an acceleration its row times the q'' rows of A_c. */
static void output_row(const aef_est_t *e, const aef_ssm_t *ssm, unsigned c, unsigned i,
                       aef_real_t *v, aef_real_t *work)
{
    const aef_model_t *m = ssm->model;
    const aef_real_t *row = m->sensor_row + (size_t)i * e->n;
    unsigned k, l;
    memset(v, 0, e->nx * sizeof *v);
    if ((int)m->sensor_kind[i] != AEF_SENSOR_ACCEL) {
        memcpy(v, row, e->n * sizeof *v);
        return;
    }
    for (k = 0; k < e->n; ++k) {
        if (row[k] != AEF_R(0.0)) {
            aef_ssm_dense_row(ssm, c, e->n + k, work);
            for (l = 0; l < e->nx; ++l) {
                v[l] = AEF_MAC(v[l], row[k], work[l]);
            }
        }
    }
}

/* v P v^T for a state row v (nx) and P (nx x nx). */
static double quad(unsigned nx, const double *v, const double *p)
{
    double s = 0.0;
    unsigned i, j;
    for (i = 0; i < nx; ++i) {
        double t = 0.0;
        if (v[i] == 0.0) {
            continue;
        }
        for (j = 0; j < nx; ++j) {
            t += p[i * nx + j] * v[j];
        }
        s += v[i] * t;
    }
    return s;
}

/* Output i's row in configuration c into ws->v, in double. */
static void output_row_wide(const aef_est_t *e, aef_est_ws_t *ws, unsigned c, unsigned i)
{
    unsigned k;
    output_row(e, &ws->bank->ssm, c, i, ws->orow, ws->row);
    for (k = 0; k < e->nx; ++k) {
        ws->v[k] = (double)ws->orow[k];
    }
}

/* Row i of C = A B (n x n, row-major); ta: A transposed; tb: B transposed;
 * acc: add to C's row instead. Returns the largest |entry| added. */
static double mul_row(unsigned n, unsigned i, const double *a, int ta, const double *b, int tb,
                      double *c, int acc)
{
    double big = 0.0;
    unsigned j, k;
    for (j = 0; j < n; ++j) {
        double s = 0.0;
        for (k = 0; k < n; ++k) {
            const double x = ta ? a[k * n + i] : a[i * n + k];
            const double y = tb ? b[j * n + k] : b[k * n + j];
            s += x * y;
        }
        big = fmax(big, fabs(s));
        c[i * n + j] = acc ? c[i * n + j] + s : s;
    }
    return big;
}

static void symmetrize(unsigned n, double *a)
{
    unsigned i, j;
    for (i = 0; i < n; ++i) {
        for (j = i + 1; j < n; ++j) {
            const double m = 0.5 * (a[i * n + j] + a[j * n + i]);
            a[i * n + j] = m;
            a[j * n + i] = m;
        }
    }
}

/* Step k of the LU factorization with partial pivoting of w (n x n) in
 * place, whole rows exchanged; 0, or -1 for a zero or non-finite pivot.
 * W = I + G H is never singular in exact arithmetic (G and H are
 * symmetric positive semi-definite, so the eigenvalues of G H are real and
 * not negative), but it is badly scaled: G, the observability part, grows
 * to 1e18 and more for a lightly damped mode while the lag states' rows
 * stay near the identity's, so that a pivot small against its row is
 * normal. Rounding shows up as a non-finite result, which the doubling's
 * test catches. */
static int lu_step(unsigned n, unsigned k, double *w, unsigned *piv)
{
    unsigned i, j, p = k;
    for (i = k + 1; i < n; ++i) {
        if (fabs(w[i * n + k]) > fabs(w[p * n + k])) {
            p = i;
        }
    }
    if (!(fabs(w[p * n + k]) > 0.0) || !isfinite(w[p * n + k])) {
        return -1;
    }
    piv[k] = p;
    if (p != k) {
        for (j = 0; j < n; ++j) {
            const double t = w[k * n + j];
            w[k * n + j] = w[p * n + j];
            w[p * n + j] = t;
        }
    }
    for (i = k + 1; i < n; ++i) {
        const double f = w[i * n + k] / w[k * n + k];
        w[i * n + k] = f;
        for (j = k + 1; j < n; ++j) {
            w[i * n + j] -= f * w[k * n + j];
        }
    }
    return 0;
}

/* Column j of X = W^-1 B (n x n) from lu_step's factors. */
static void lu_solve_col(unsigned n, unsigned j, const double *w, const unsigned *piv,
                         const double *b, double *x)
{
    unsigned i, k;
    for (i = 0; i < n; ++i) {
        x[i * n + j] = b[i * n + j];
    }
    for (k = 0; k < n; ++k) { /* the exchanges in their order: L's rows moved too */
        if (piv[k] != k) {
            const double t = x[k * n + j];
            x[k * n + j] = x[piv[k] * n + j];
            x[piv[k] * n + j] = t;
        }
    }
    for (k = 0; k < n; ++k) {
        for (i = k + 1; i < n; ++i) {
            x[i * n + j] -= w[i * n + k] * x[k * n + j];
        }
    }
    for (k = n; k-- > 0;) {
        double s = x[k * n + j];
        for (i = k + 1; i < n; ++i) {
            s -= w[k * n + i] * x[i * n + j];
        }
        x[k * n + j] = s / w[k * n + k];
    }
}

/* The memory factor rho = exp(-h omega_1 / (2 pi)), omega_1 the lowest of
 * sqrt(K_ii / M_ii) with every joint in contact (K + sum_j k_j c_j c_j^T):
 * 1 without joints, or when no DOF has a positive ratio. */
static aef_real_t memory_factor(const aef_model_t *m, aef_real_t h)
{
    const unsigned n = m->nm + m->na;
    aef_real_t w2 = AEF_R(0.0);
    unsigned i, j;
    if (m->nj == 0) {
        return AEF_R(1.0);
    }
    for (i = 0; i < n; ++i) {
        aef_real_t k = m->K[i * n + i];
        for (j = 0; j < m->nj; ++j) {
            const aef_real_t c = m->joint_c[j * n + i];
            k = AEF_MAC(k, m->joint_k[j] * c, c);
        }
        if (k > AEF_R(0.0) && m->M[i * n + i] > AEF_R(0.0)) {
            const aef_real_t r = k / m->M[i * n + i];
            w2 = w2 == AEF_R(0.0) || r < w2 ? r : w2;
        }
    }
    return w2 > AEF_R(0.0) ? AEF_EXP(-h * AEF_SQRT(w2) / AEF_R(6.283185307179586)) : AEF_R(1.0);
}

/* Copy the finished job's results into the estimator. */
static void publish(aef_est_t *e, const aef_est_ws_t *ws)
{
    const size_t nl = (size_t)e->nx * ws->nm;
    unsigned c;
    e->nm = ws->nm;
    memcpy(e->meas, ws->meas, sizeof e->meas);
    for (c = 0; c < ws->nconf; ++c) {
        memcpy(e->gain[c], ws->gain[c], nl * sizeof e->gain[0][0]);
        memcpy(e->var_y[c], ws->var_y[c], e->ny * sizeof e->var_y[0][0]);
        memcpy(e->var_j[c], ws->var_j[c], AEF_MAX_JOINTS * sizeof e->var_j[0][0]);
        e->iters[c] = ws->iters[c];
    }
    e->nconf = ws->nconf;
    e->rho = ws->rho;
    e->ready = 1;
}

/* One unit of the job; its multiply-adds (an estimate from above). */
static unsigned long unit(aef_est_t *e, aef_est_ws_t *ws)
{
    const aef_sim_bank_t *b = ws->bank;
    const unsigned nx = e->nx, n = e->n, nm = ws->nm, c = ws->c;
    const unsigned long sq = (unsigned long)nx * nx;
    const double h = (double)b->h;
    unsigned i = ws->i, k;
    double *L = ws->x2; /* the gain in double, once the doubling is done */
    switch (ws->phase) {
    case J_SETA: {
        const aef_real_t *pg = b->conf[c].pg[b->ngrid - 1];
        const unsigned cols = nx + b->ssm.nv;
        for (k = 0; k < nx; ++k) {
            ws->a[k * nx + i] = (double)ws->rho * (double)pg[aef_sim_blk(i, k, cols)];
        }
        if (++ws->i == nx) {
            ws->i = 0;
            ws->phase = J_SETC;
        }
        return nx;
    }
    case J_SETC:
        output_row_wide(e, ws, c, ws->meas[i]);
        memcpy(ws->c_rows + (size_t)i * nx, ws->v, nx * sizeof ws->v[0]);
        if (++ws->i == nm) {
            ws->i = 0;
            ws->phase = J_SETG;
        }
        return (unsigned long)n * nx;
    case J_SETG:
        for (k = 0; k < nx; ++k) {
            double s = 0.0;
            unsigned l;
            for (l = 0; l < nm; ++l) {
                s += ws->c_rows[l * nx + i] * ws->c_rows[l * nx + k] / (double)e->r[ws->meas[l]];
            }
            ws->g[i * nx + k] = s;
        }
        if (++ws->i == nx) {
            const double q = (double)e->qacc;
            memset(ws->h, 0, (size_t)sq * sizeof ws->h[0]);
            for (k = 0; k < n; ++k) {
                ws->h[k * nx + k] = q * h * h * h / 3.0;
                ws->h[k * nx + n + k] = ws->h[(n + k) * nx + k] = q * h * h / 2.0;
                ws->h[(n + k) * nx + n + k] = q * h;
            }
            ws->i = 0;
            ws->it = 1;
            ws->phase = J_W;
        }
        return (unsigned long)nx * nm + nx;
    case J_W:
        (void)mul_row(nx, i, ws->g, 0, ws->h, 0, ws->w, 0);
        ws->w[i * nx + i] += 1.0;
        if (++ws->i == nx) {
            ws->i = 0;
            ws->phase = J_LU;
        }
        return sq;
    case J_LU:
        if (lu_step(nx, i, ws->w, ws->piv) != 0) {
            ws->status = AEF_ERR_SINGULAR;
            return 0;
        }
        if (++ws->i == nx) {
            ws->i = 0;
            ws->phase = J_X1;
        }
        return sq;
    case J_X1:
    case J_X2:
        lu_solve_col(nx, i, ws->w, ws->piv, ws->phase == J_X1 ? ws->a : ws->g,
                     ws->phase == J_X1 ? ws->x1 : ws->x2);
        if (++ws->i == nx) {
            ws->i = 0;
            ws->phase = ws->phase == J_X1 ? J_X2 : J_GT;
        }
        return sq;
    case J_GT:
    case J_HT:
        (void)mul_row(nx, i, ws->phase == J_GT ? ws->a : ws->h, 0,
                      ws->phase == J_GT ? ws->x2 : ws->x1, 0, ws->t, 0);
        if (++ws->i == nx) {
            ws->i = 0;
            ws->phase = ws->phase == J_GT ? J_GU : J_HU;
            ws->change = ws->hmax = 0.0;
        }
        return sq;
    case J_GU:
        (void)mul_row(nx, i, ws->t, 0, ws->a, 1, ws->g, 1);
        if (++ws->i == nx) {
            ws->i = 0;
            ws->phase = J_HT;
        }
        return sq;
    case J_HU:
        ws->change = fmax(ws->change, mul_row(nx, i, ws->a, 1, ws->t, 0, ws->h, 1));
        for (k = 0; k < nx; ++k) {
            ws->hmax = fmax(ws->hmax, fabs(ws->h[i * nx + k]));
        }
        if (++ws->i == nx) {
            ws->i = 0;
            ws->phase = J_AN;
        }
        return sq;
    case J_AN:
        (void)mul_row(nx, i, ws->a, 0, ws->x1, 0, ws->w, 0);
        if (++ws->i == nx) {
            ws->i = 0;
            ws->phase = J_ACOPY;
        }
        return sq;
    case J_ACOPY:
        memcpy(ws->a, ws->w, (size_t)sq * sizeof ws->a[0]);
        symmetrize(nx, ws->g);
        symmetrize(nx, ws->h);
        if (!isfinite(ws->hmax)) {
            ws->status = AEF_ERR_NONFINITE;
        } else if (ws->change <= AEF_EST_TOL * ws->hmax) {
            ws->iters[c] = ws->it;
            ws->phase = J_PC;
        } else if (++ws->it > AEF_EST_MAX_ITERS) {
            ws->status = AEF_ERR_NOCONV;
        } else {
            ws->phase = J_W;
        }
        return sq;
    case J_PC:
        for (k = 0; k < nm; ++k) {
            double s = 0.0;
            unsigned j;
            for (j = 0; j < nx; ++j) {
                s += ws->h[i * nx + j] * ws->c_rows[k * nx + j];
            }
            ws->pc[i * nm + k] = s;
        }
        if (++ws->i == nx) {
            ws->i = 0;
            ws->phase = J_S;
        }
        return (unsigned long)nx * nm;
    case J_S: { /* S, then its Cholesky factor S = U^T U in the upper triangle */
        unsigned j, l;
        for (k = 0; k < nm; ++k) {
            for (j = 0; j < nm; ++j) {
                double s = k == j ? (double)e->r[ws->meas[k]] : 0.0;
                for (l = 0; l < nx; ++l) {
                    s += ws->c_rows[k * nx + l] * ws->pc[l * nm + j];
                }
                ws->s[k * nm + j] = s;
            }
        }
        symmetrize(nm, ws->s);
        for (k = 0; k < nm; ++k) {
            double d = ws->s[k * nm + k];
            for (l = 0; l < k; ++l) {
                d -= ws->s[l * nm + k] * ws->s[l * nm + k];
            }
            if (!(d > 0.0)) {
                ws->status = AEF_ERR_SINGULAR;
                return 0;
            }
            d = sqrt(d);
            ws->s[k * nm + k] = d;
            for (j = k + 1; j < nm; ++j) {
                double s = ws->s[k * nm + j];
                for (l = 0; l < k; ++l) {
                    s -= ws->s[l * nm + k] * ws->s[l * nm + j];
                }
                ws->s[k * nm + j] = s / d;
            }
        }
        ws->phase = J_L;
        return (unsigned long)nm * nm * (nx + nm);
    }
    case J_L: { /* row i of L: U^T U z = PC row i */
        double *z = L + (size_t)i * nm;
        unsigned j;
        for (k = 0; k < nm; ++k) {
            double s = ws->pc[i * nm + k];
            for (j = 0; j < k; ++j) {
                s -= ws->s[j * nm + k] * z[j];
            }
            z[k] = s / ws->s[k * nm + k];
        }
        for (k = nm; k-- > 0;) {
            double s = z[k];
            for (j = k + 1; j < nm; ++j) {
                s -= ws->s[k * nm + j] * z[j];
            }
            z[k] = s / ws->s[k * nm + k];
            ws->gain[c][i * nm + k] = (aef_real_t)z[k];
            if (!isfinite(ws->gain[c][i * nm + k])) {
                ws->status = AEF_ERR_NONFINITE;
            }
        }
        if (++ws->i == nx) {
            ws->i = 0;
            ws->phase = J_PP;
        }
        return (unsigned long)nm * nm;
    }
    case J_PP:
        for (k = 0; k < nx; ++k) {
            double s = ws->h[i * nx + k];
            unsigned l;
            for (l = 0; l < nm; ++l) {
                s -= L[i * nm + l] * ws->pc[k * nm + l];
            }
            ws->t[i * nx + k] = s;
        }
        if (++ws->i == nx) {
            symmetrize(nx, ws->t);
            ws->i = 0;
            ws->phase = J_VY;
        }
        return (unsigned long)nx * nm + nx;
    case J_VY:
        output_row_wide(e, ws, c, i);
        ws->var_y[c][i] = (aef_real_t)quad(nx, ws->v, ws->t);
        if (++ws->i == e->ny) {
            ws->i = 0;
            ws->phase = J_VJ;
        }
        return (unsigned long)n * nx + sq;
    case J_VJ:
        if (i < b->ssm.nj) {
            for (k = 0; k < nx; ++k) {
                ws->v[k] = k < n ? (double)b->ssm.model->joint_c[(size_t)i * n + k] : 0.0;
            }
            ws->var_j[c][i] = (aef_real_t)quad(nx, ws->v, ws->t);
        }
        if (++ws->i >= b->ssm.nj) {
            ws->i = 0;
            ws->phase = J_SETA;
            if (++ws->c == ws->nconf) {
                ws->phase = J_DONE;
            }
        }
        return sq;
    default:
        return 0;
    }
}

aef_status_t aef_est_gains_begin(aef_est_t *est, aef_est_ws_t *ws)
{
    const aef_sim_bank_t *b;
    unsigned c;
    if (est == NULL || ws == NULL || est->sim == NULL) {
        return AEF_ERR_NULL;
    }
    if (!est->sim->ready) {
        return AEF_ERR_RANGE;
    }
    b = aef_sim_active(est->sim);
    ws->nm = 0;
    for (c = 0; c < est->ny; ++c) {
        if (((est->mask & ~est->exclude) >> c) & 1u) {
            ws->meas[ws->nm++] = c;
        }
    }
    if (ws->nm == 0) {
        return AEF_ERR_RANGE;
    }
    memset(ws->var_j, 0, sizeof ws->var_j);
    ws->bank = b;
    ws->nconf = b->nconf;
    ws->rho = memory_factor(b->ssm.model, b->h);
    ws->c = ws->i = ws->it = 0;
    ws->status = AEF_OK;
    ws->work = 0;
    ws->phase = J_SETA;
    return AEF_OK;
}

aef_status_t aef_est_gains_run(aef_est_t *est, aef_est_ws_t *ws, unsigned long budget,
                               int *done)
{
    unsigned long spent = 0;
    if (est == NULL || ws == NULL || done == NULL) {
        return AEF_ERR_NULL;
    }
    *done = 0;
    if (ws->phase == J_NONE || ws->phase == J_DONE) {
        return AEF_ERR_RANGE;
    }
    if (ws->bank != aef_sim_active(est->sim)) { /* the condition changed under it */
        ws->phase = J_NONE;
        return AEF_ERR_RANGE;
    }
    while (spent < budget || spent == 0) {
        const unsigned long w = AEF_EST_WEIGHT * unit(est, ws);
        spent += w;
        ws->work += w;
        if (ws->status != AEF_OK) {
            ws->phase = J_NONE;
            return ws->status;
        }
        if (ws->phase == J_DONE) {
            publish(est, ws);
            *done = 1;
            return AEF_OK;
        }
    }
    return AEF_OK;
}

aef_status_t aef_est_exclude(aef_est_t *est, aef_est_ws_t *ws, unsigned exclude)
{
    unsigned old;
    aef_status_t st;
    if (est == NULL || ws == NULL) {
        return AEF_ERR_NULL;
    }
    if ((est->mask & ~exclude) == 0u) {
        return AEF_ERR_RANGE;
    }
    old = est->exclude;
    est->exclude = exclude;
    st = aef_est_gains_begin(est, ws);
    if (st != AEF_OK) {
        est->exclude = old;
    }
    return st;
}

aef_status_t aef_est_gains(aef_est_t *est, aef_est_ws_t *ws)
{
    int done = 0;
    aef_status_t st = aef_est_gains_begin(est, ws);
    if (st == AEF_OK) {
        est->ready = 0;
        st = aef_est_gains_run(est, ws, (unsigned long)-1, &done);
    }
    return st;
}

aef_status_t aef_est_init_cfg(unsigned long signature, size_t size, aef_est_t *est,
                              aef_sim_t *sim, unsigned mask, const aef_real_t *r,
                              const aef_real_t *ymax, aef_real_t qacc, aef_est_ws_t *ws)
{
    const aef_status_t st = aef_config_check(signature, size, sizeof(aef_est_t));
    const aef_model_t *m;
    unsigned i, nm = 0;
    if (st != AEF_OK) {
        return st;
    }
    if (est == NULL || sim == NULL || r == NULL || ws == NULL) {
        return AEF_ERR_NULL;
    }
    if (!sim->ready) {
        return AEF_ERR_RANGE;
    }
    m = aef_sim_active(sim)->ssm.model;
    if (m->n_y < AEF_MAX_SENSORS && (mask >> m->n_y) != 0u) {
        return AEF_ERR_RANGE;
    }
    if (!isfinite(qacc)) {
        return AEF_ERR_NONFINITE;
    }
    if (!(qacc > AEF_R(0.0))) {
        return AEF_ERR_RANGE;
    }
    for (i = 0; i < m->n_y; ++i) {
        if (!isfinite(r[i]) || (ymax != NULL && !isfinite(ymax[i]))) {
            return AEF_ERR_NONFINITE;
        }
        if (((mask >> i) & 1u) && (int)m->sensor_kind[i] != AEF_SENSOR_ESTIMATE) {
            if (!(r[i] > AEF_R(0.0)) || (ymax != NULL && ymax[i] < AEF_R(0.0))) {
                return AEF_ERR_RANGE;
            }
            ++nm;
        }
    }
    if (nm == 0) {
        return AEF_ERR_RANGE;
    }
    memset(est, 0, sizeof *est);
    est->sim = sim;
    est->nx = aef_sim_active(sim)->ssm.nx;
    est->n = aef_sim_active(sim)->ssm.n;
    est->ny = m->n_y;
    est->qacc = qacc;
    for (i = 0; i < m->n_y; ++i) {
        est->r[i] = r[i];
        est->ymax[i] = ymax != NULL ? ymax[i] : AEF_R(0.0);
        if (((mask >> i) & 1u) && (int)m->sensor_kind[i] != AEF_SENSOR_ESTIMATE) {
            est->mask |= 1u << i;
        }
    }
    return aef_est_gains(est, ws);
}

aef_status_t aef_est_step(aef_est_t *est, const aef_real_t *u, const aef_real_t *y)
{
    const aef_sim_bank_t *b;
    const aef_real_t *L;
    aef_status_t st, out = AEF_OK;
    unsigned i, k;
    if (est == NULL || y == NULL) {
        return AEF_ERR_NULL;
    }
    if (!est->ready) {
        return AEF_ERR_RANGE;
    }
    st = aef_sim_step(est->sim, u);
    if (st != AEF_OK) {
        return st;
    }
    b = aef_sim_active(est->sim);
    memcpy(est->x, aef_sim_state(est->sim), est->nx * sizeof est->x[0]);
    st = aef_sensors_eval(&b->ssm, est->x, u, est->yhat);
    if (st != AEF_OK) {
        return st;
    }
    est->skipped_last = 0u;
    for (k = 0; k < est->nm; ++k) {
        const unsigned j = est->meas[k];
        est->innov[j] = AEF_R(0.0);
        if ((est->exclude >> j) & 1u) {
            continue; /* excluded: its gains are being recomputed without it */
        }
        if (!isfinite(y[j])) {
            out = AEF_ERR_NONFINITE;
        } else if (est->ymax[j] > AEF_R(0.0) && AEF_FABS(y[j]) > est->ymax[j]) {
            if (out == AEF_OK) {
                out = AEF_ERR_RANGE;
            }
        } else {
            est->innov[j] = y[j] - est->yhat[j];
            continue;
        }
        est->skipped_last |= 1u << j;
        ++est->skipped;
    }
    L = est->gain[est->sim->config];
    for (i = 0; i < est->nx; ++i) {
        aef_real_t s = est->x[i];
        for (k = 0; k < est->nm; ++k) {
            s = AEF_MAC(s, L[i * est->nm + k], est->innov[est->meas[k]]);
        }
        est->x[i] = s;
    }
    ++est->steps;
    st = aef_sim_set_state(est->sim, est->x, est->sim->t);
    return st != AEF_OK ? st : out;
}

aef_status_t aef_est_joint(const aef_est_t *est, unsigned j, aef_real_t *eps, aef_real_t *var)
{
    aef_real_t e;
    aef_status_t st;
    if (est == NULL) {
        return AEF_ERR_NULL;
    }
    if (!est->ready) {
        return AEF_ERR_RANGE;
    }
    st = aef_sim_joint(est->sim, j, &e);
    if (st != AEF_OK) {
        return st;
    }
    if (eps != NULL) {
        *eps = e;
    }
    if (var != NULL) {
        *var = est->var_j[est->sim->config][j];
    }
    return AEF_OK;
}

aef_status_t aef_est_output(const aef_est_t *est, unsigned i, aef_real_t *value, aef_real_t *var)
{
    aef_real_t y[AEF_MAX_SENSORS];
    aef_status_t st;
    if (est == NULL) {
        return AEF_ERR_NULL;
    }
    if (!est->ready || i >= est->ny) {
        return AEF_ERR_RANGE;
    }
    st = aef_sensors_eval(&aef_sim_active(est->sim)->ssm, aef_sim_state(est->sim), NULL, y);
    if (st != AEF_OK) {
        return st;
    }
    if (value != NULL) {
        *value = y[i];
    }
    if (var != NULL) {
        *var = est->var_y[est->sim->config][i];
    }
    return AEF_OK;
}
