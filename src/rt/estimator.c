/*
 * aefin runtime: the switched steady-state Kalman filter (estimator.h).
 *
 * The gains' computation is a job in the workspace, cut into units of at
 * most AEF_EST_UNIT_MAX multiply-adds (an entry of an nx x nx product, a
 * row's elimination in the LU factorization, a step of a column's solve,
 * an output's row), so that the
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
    J_SETC,  /* measured row i of C */
    J_SETG,  /* entry (i, j) of G0, and H0 after the last */
    J_W,     /* entry (i, j) of W = I + G H */
    J_LU,    /* elimination step i of W's LU, part j */
    J_X1,    /* column i of X1 = W^-1 A, part j */
    J_X2,    /* column i of X2 = W^-1 G, part j */
    J_GT,    /* entry (i, j) of T = A X2 */
    J_GU,    /* entry (i, j) of G += T A^T */
    J_HT,    /* entry (i, j) of T = H X1 */
    J_HU,    /* entry (i, j) of H += A^T T, the change measured */
    J_AN,    /* entry (i, j) of W = A X1 (the new A) */
    J_ACOPY, /* row i: A = W, G and H symmetrized; the convergence test */
    J_PC,    /* entry (i, j) of PC = H C^T */
    J_S,     /* entry (i, j) of S = C PC + R */
    J_CHOL,  /* S's Cholesky factor */
    J_L,     /* row i of L = PC S^-1 */
    J_PP,    /* entry (i, j) of T = P+ = H - L PC^T */
    J_PSYM,  /* row i of P+ symmetrized */
    J_VY,    /* output i's variance, part j */
    J_VJ,    /* joint i's variance, part j; then the next configuration */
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

/* Row r's term of v P v^T (nx, P nx x nx): v_r (P_r . v); 0 where v_r = 0. */
static double quad_row(unsigned nx, unsigned r, const double *v, const double *p)
{
    double t = 0.0;
    unsigned j;
    if (v[r] == 0.0) {
        return 0.0;
    }
    for (j = 0; j < nx; ++j) {
        t += p[r * nx + j] * v[j];
    }
    return v[r] * t;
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

/* Entry (i, j) of A B (n x n, row-major); ta: A transposed; tb: B
 * transposed. */
static double mul_entry(unsigned n, unsigned i, unsigned j, const double *a, int ta,
                        const double *b, int tb)
{
    double s = 0.0;
    unsigned k;
    for (k = 0; k < n; ++k) {
        const double x = ta ? a[k * n + i] : a[i * n + k];
        const double y = tb ? b[j * n + k] : b[k * n + j];
        s += x * y;
    }
    return s;
}

/* Row i of a symmetric matrix made so: the mean with its transpose above
 * the diagonal (rows in order make the whole). */
static void symmetrize_row(unsigned n, unsigned i, double *a)
{
    unsigned j;
    for (j = i + 1; j < n; ++j) {
        const double m = 0.5 * (a[i * n + j] + a[j * n + i]);
        a[i * n + j] = m;
        a[j * n + i] = m;
    }
}

/* Step k of the LU factorization with partial pivoting of w (n x n) in
 * place, whole rows exchanged, part `part`: 0 the pivot and the exchange
 * (-1 for a zero or non-finite pivot), then 1..n-k-1 the elimination of
 * row k + part. W = I + G H is never singular in exact arithmetic (G and
 * H are symmetric positive semi-definite, so the eigenvalues of G H are
 * real and not negative), but it is badly scaled: G, the observability
 * part, grows to 1e18 and more for a lightly damped mode while the lag
 * states' rows stay near the identity's, so that a pivot small against its
 * row is normal. Rounding shows up as a non-finite result, which the
 * doubling's test catches. */
static int lu_part(unsigned n, unsigned k, unsigned part, double *w, unsigned *piv)
{
    unsigned i, j, p = k;
    if (part == 0u) {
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
        return 0;
    }
    i = k + part;
    {
        const double f = w[i * n + k] / w[k * n + k];
        w[i * n + k] = f;
        for (j = k + 1; j < n; ++j) {
            w[i * n + j] -= f * w[k * n + j];
        }
    }
    return 0;
}

/* Part `part` of column j of X = W^-1 B (n x n) from the factors: 0 the
 * column copied and its rows exchanged in their order (lu_part exchanges
 * whole rows, L's part too); 1..n forward, step part - 1 of L; n+1..2n
 * back, step 2n - part of U. */
static void solve_part(unsigned n, unsigned j, unsigned part, const double *w,
                       const unsigned *piv, const double *b, double *x)
{
    unsigned i, k;
    if (part == 0u) {
        for (i = 0; i < n; ++i) {
            x[i * n + j] = b[i * n + j];
        }
        for (k = 0; k < n; ++k) {
            if (piv[k] != k) {
                const double t = x[k * n + j];
                x[k * n + j] = x[piv[k] * n + j];
                x[piv[k] * n + j] = t;
            }
        }
    } else if (part <= n) {
        k = part - 1u;
        for (i = k + 1; i < n; ++i) {
            x[i * n + j] -= w[i * n + k] * x[k * n + j];
        }
    } else {
        double s;
        k = 2u * n - part;
        s = x[k * n + j];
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

/* The next row (or column, step, output) of a phase with `count` of them
 * whose parts run 0..last: advance (j, then i); 1 when the phase is done. */
static int advance(aef_est_ws_t *ws, unsigned last, unsigned count)
{
    if (ws->j < last) {
        ++ws->j;
        return 0;
    }
    ws->j = 0;
    if (++ws->i < count) {
        return 0;
    }
    ws->i = 0;
    return 1;
}

/* One unit of the job; its multiply-adds (at most nx, or n nx for an
 * output's row (in the build's type), or nm^3 for S's factor). */
static unsigned long unit(aef_est_t *e, aef_est_ws_t *ws)
{
    const aef_sim_bank_t *b = ws->bank;
    const unsigned nx = e->nx, n = e->n, nm = ws->nm, c = ws->c;
    const double h = (double)b->h;
    const unsigned i = ws->i, j = ws->j;
    unsigned k;
    double *L = ws->x2; /* the gain in double, once the doubling is done */
    switch (ws->phase) {
    case J_SETA: { /* row i of A0 = rho Phi^T */
        const aef_real_t *pg = b->conf[c].pg[b->ngrid - 1];
        const unsigned cols = nx + b->ssm.nv;
        for (k = 0; k < nx; ++k) {
            ws->a[k * nx + i] = (double)ws->rho * (double)pg[aef_sim_blk(i, k, cols)];
        }
        if (advance(ws, 0, nx)) {
            ws->phase = J_SETC;
        }
        return nx;
    }
    case J_SETC: /* measured row i of C */
        output_row_wide(e, ws, c, ws->meas[i]);
        memcpy(ws->c_rows + (size_t)i * nx, ws->v, nx * sizeof ws->v[0]);
        if (advance(ws, 0, nm)) {
            ws->phase = J_SETG;
        }
        return (unsigned long)n * nx;
    case J_SETG: { /* entry (i, j) of G0 = C^T R^-1 C; H0 = Q after the last */
        double sum = 0.0;
        unsigned l;
        for (l = 0; l < nm; ++l) {
            sum += ws->c_rows[l * nx + i] * ws->c_rows[l * nx + j] / (double)e->r[ws->meas[l]];
        }
        ws->g[i * nx + j] = sum;
        if (advance(ws, nx - 1u, nx)) {
            const double q = (double)e->qacc;
            memset(ws->h, 0, (size_t)nx * nx * sizeof ws->h[0]);
            for (k = 0; k < n; ++k) {
                ws->h[k * nx + k] = q * h * h * h / 3.0;
                ws->h[k * nx + n + k] = ws->h[(n + k) * nx + k] = q * h * h / 2.0;
                ws->h[(n + k) * nx + n + k] = q * h;
            }
            ws->it = 1;
            ws->phase = J_W;
            return (unsigned long)nm + 3ul * n;
        }
        return nm;
    }
    case J_W: /* W = I + G H, entry (i, j) */
        ws->w[i * nx + j] = mul_entry(nx, i, j, ws->g, 0, ws->h, 0) + (i == j ? 1.0 : 0.0);
        if (advance(ws, nx - 1u, nx)) {
            ws->phase = J_LU;
        }
        return nx;
    case J_LU: /* step i, part j */
        if (lu_part(nx, i, j, ws->w, ws->piv) != 0) {
            ws->status = AEF_ERR_SINGULAR;
            return 0;
        }
        if (advance(ws, nx - 1u - i, nx)) {
            ws->phase = J_X1;
        }
        return nx;
    case J_X1: /* X1 = W^-1 A, column i, part j */
    case J_X2: /* X2 = W^-1 G */
        solve_part(nx, i, j, ws->w, ws->piv, ws->phase == J_X1 ? ws->a : ws->g,
                   ws->phase == J_X1 ? ws->x1 : ws->x2);
        if (advance(ws, 2u * nx, nx)) {
            ws->phase = ws->phase == J_X1 ? J_X2 : J_GT;
        }
        return nx;
    case J_GT: /* T = A X2 */
    case J_HT: /* T = H X1 */
        ws->t[i * nx + j] = ws->phase == J_GT ? mul_entry(nx, i, j, ws->a, 0, ws->x2, 0)
                                              : mul_entry(nx, i, j, ws->h, 0, ws->x1, 0);
        if (advance(ws, nx - 1u, nx)) {
            ws->phase = ws->phase == J_GT ? J_GU : J_HU;
            ws->change = ws->hmax = 0.0;
        }
        return nx;
    case J_GU: /* G += T A^T */
        ws->g[i * nx + j] += mul_entry(nx, i, j, ws->t, 0, ws->a, 1);
        if (advance(ws, nx - 1u, nx)) {
            ws->phase = J_HT;
        }
        return nx;
    case J_HU: { /* H += A^T T, the change measured */
        const double d = mul_entry(nx, i, j, ws->a, 1, ws->t, 0);
        ws->change = fmax(ws->change, fabs(d));
        ws->h[i * nx + j] += d;
        ws->hmax = fmax(ws->hmax, fabs(ws->h[i * nx + j]));
        if (advance(ws, nx - 1u, nx)) {
            ws->phase = J_AN;
        }
        return nx;
    }
    case J_AN: /* the new A = A X1, into W */
        ws->w[i * nx + j] = mul_entry(nx, i, j, ws->a, 0, ws->x1, 0);
        if (advance(ws, nx - 1u, nx)) {
            ws->phase = J_ACOPY;
        }
        return nx;
    case J_ACOPY: /* row i: A = W, G and H symmetrized; then the convergence test */
        memcpy(ws->a + (size_t)i * nx, ws->w + (size_t)i * nx, nx * sizeof ws->a[0]);
        symmetrize_row(nx, i, ws->g);
        symmetrize_row(nx, i, ws->h);
        if (!advance(ws, 0, nx)) {
            return nx;
        }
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
        return nx;
    case J_PC: { /* entry (i, j) of PC = P- C^T, P- = H */
        double sum = 0.0;
        for (k = 0; k < nx; ++k) {
            sum += ws->h[i * nx + k] * ws->c_rows[j * nx + k];
        }
        ws->pc[i * nm + j] = sum;
        if (advance(ws, nm - 1u, nx)) {
            ws->phase = J_S;
        }
        return nx;
    }
    case J_S: { /* entry (i, j) of S = C PC + R */
        double sum = i == j ? (double)e->r[ws->meas[i]] : 0.0;
        for (k = 0; k < nx; ++k) {
            sum += ws->c_rows[i * nx + k] * ws->pc[k * nm + j];
        }
        ws->s[i * nm + j] = sum;
        if (advance(ws, nm - 1u, nm)) {
            ws->phase = J_CHOL;
        }
        return nx;
    }
    case J_CHOL: { /* S symmetrized, then S = U^T U, U in the upper triangle */
        unsigned l, m2;
        for (k = 0; k < nm; ++k) {
            symmetrize_row(nm, k, ws->s);
        }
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
            for (m2 = k + 1; m2 < nm; ++m2) {
                double sum = ws->s[k * nm + m2];
                for (l = 0; l < k; ++l) {
                    sum -= ws->s[l * nm + k] * ws->s[l * nm + m2];
                }
                ws->s[k * nm + m2] = sum / d;
            }
        }
        ws->phase = J_L;
        return (unsigned long)nm * nm * nm;
    }
    case J_L: { /* row i of L: U^T U z = PC row i */
        double *z = L + (size_t)i * nm;
        unsigned l;
        for (k = 0; k < nm; ++k) {
            double sum = ws->pc[i * nm + k];
            for (l = 0; l < k; ++l) {
                sum -= ws->s[l * nm + k] * z[l];
            }
            z[k] = sum / ws->s[k * nm + k];
        }
        for (k = nm; k-- > 0;) {
            double sum = z[k];
            for (l = k + 1; l < nm; ++l) {
                sum -= ws->s[k * nm + l] * z[l];
            }
            z[k] = sum / ws->s[k * nm + k];
            ws->gain[c][i * nm + k] = (aef_real_t)z[k];
            if (!isfinite(ws->gain[c][i * nm + k])) {
                ws->status = AEF_ERR_NONFINITE;
            }
        }
        if (advance(ws, 0, nx)) {
            ws->phase = J_PP;
        }
        return (unsigned long)nm * nm;
    }
    case J_PP: { /* entry (i, j) of T = P+ = P- - L PC^T */
        double sum = ws->h[i * nx + j];
        for (k = 0; k < nm; ++k) {
            sum -= L[i * nm + k] * ws->pc[j * nm + k];
        }
        ws->t[i * nx + j] = sum;
        if (advance(ws, nx - 1u, nx)) {
            ws->phase = J_PSYM;
        }
        return nm;
    }
    case J_PSYM: /* P+ symmetrized, row i */
        symmetrize_row(nx, i, ws->t);
        if (advance(ws, 0, nx)) {
            ws->phase = J_VY;
        }
        return nx;
    case J_VY: /* output i: its row (part 0), then its variance row by row */
    case J_VJ: /* joint i: likewise */
        if (j == 0u) {
            if (ws->phase == J_VY) {
                output_row_wide(e, ws, c, i);
            } else {
                for (k = 0; k < nx; ++k) {
                    ws->v[k] = k < n ? (double)b->ssm.model->joint_c[(size_t)i * n + k] : 0.0;
                }
            }
            ws->acc = 0.0;
        } else {
            ws->acc += quad_row(nx, j - 1u, ws->v, ws->t);
        }
        if (j == nx) {
            if (ws->phase == J_VY) {
                ws->var_y[c][i] = (aef_real_t)ws->acc;
            } else {
                ws->var_j[c][i] = (aef_real_t)ws->acc;
            }
        }
        if (advance(ws, nx, ws->phase == J_VY ? e->ny : b->ssm.nj)) {
            if (ws->phase == J_VY && b->ssm.nj > 0) {
                ws->phase = J_VJ;
            } else {
                ws->phase = J_SETA;
                if (++ws->c == ws->nconf) {
                    ws->phase = J_DONE;
                }
            }
        }
        return j == 0u ? (unsigned long)n * nx : nx;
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
    ws->c = ws->i = ws->j = ws->it = 0;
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
