/* aefin runtime: real-time integrator with freeplay joints (sim.h): the
 * interface and the step's prediction; the grid is made in sim_grid.c,
 * switch steps run in sim_switch.c. */
#include "aefin/rt/sim.h"

#include "aefin/rt/sim_parts.h"

#include <math.h>
#include <string.h>

#define BANK(sim) (&(sim)->bank[(sim)->active])

/* Regions, displacements and rates of the joints at the current state. */
static void update_regions(aef_sim_t *sim)
{
    const aef_ssm_t *s = &BANK(sim)->ssm;
    unsigned j;
    for (j = 0; j < s->nj; ++j) {
        AEF_SIM_JEPS(sim)[j] = aef_ssm_joint_eps(s, j, AEF_SIM_X(sim));
        AEF_SIM_JRATE(sim)[j] = aef_ssm_joint_rate(s, j, AEF_SIM_X(sim));
        sim->region[j] = aef_ssm_region(s, j, AEF_SIM_JEPS(sim)[j]);
    }
    sim->config = aef_ssm_config(s, sim->region);
    sim->vzero = 0; /* v is made again at the next step */
}

/* The bank a new condition goes to: the spare one, or the only one. */
static unsigned spare_bank(const aef_sim_t *sim)
{
    return AEF_SIM_BANKS > 1 ? 1u - sim->active : 0u;
}

aef_status_t aef_sim_set_condition_mach(aef_sim_t *sim, aef_real_t U, aef_real_t rho,
                                        aef_real_t mach, aef_real_t h)
{
    unsigned bank;
    aef_status_t st;
    int done = 0;
    if (sim == NULL) {
        return AEF_ERR_NULL;
    }
    bank = spare_bank(sim);
    if (sim->model == NULL) {
        return AEF_ERR_RANGE;
    }
    st = aef_sim_grid_begin(sim, bank, U, rho, mach, h);
    if (st == AEF_OK) {
        if (AEF_SIM_BANKS == 1) {
            sim->ready = 0; /* the one bank is being rewritten */
        }
        st = aef_sim_grid_run(sim, ~0ul, &done);
    }
    if (st != AEF_OK) {
        return st;
    }
    sim->active = bank;
    sim->vzero = 0;
    if (sim->ready == 0) {
        sim->ready = 1;
    }
    return AEF_OK;
}

aef_status_t aef_sim_set_condition(aef_sim_t *sim, aef_real_t U, aef_real_t rho,
                                   aef_real_t h)
{
    if (sim == NULL) {
        return AEF_ERR_NULL;
    }
    return aef_sim_set_condition_mach(sim, U, rho, BANK(sim)->mach, h);
}

aef_status_t aef_sim_prepare_mach(aef_sim_t *sim, aef_real_t U, aef_real_t rho,
                                  aef_real_t mach, aef_real_t h)
{
    if (sim == NULL) {
        return AEF_ERR_NULL;
    }
    if (AEF_SIM_BANKS == 1 || !sim->ready) {
        return AEF_ERR_RANGE;
    }
    return aef_sim_grid_begin(sim, spare_bank(sim), U, rho, mach, h);
}

aef_status_t aef_sim_prepare(aef_sim_t *sim, aef_real_t U, aef_real_t rho, aef_real_t h)
{
    if (sim == NULL) {
        return AEF_ERR_NULL;
    }
    return aef_sim_prepare_mach(sim, U, rho, BANK(sim)->mach, h);
}

aef_status_t aef_sim_prepare_run(aef_sim_t *sim, unsigned long budget, int *done)
{
    aef_status_t st;
    if (sim == NULL || done == NULL) {
        return AEF_ERR_NULL;
    }
    *done = 0;
    if (AEF_SIM_BANKS == 1 || !sim->ready) {
        return AEF_ERR_RANGE;
    }
    st = aef_sim_grid_run(sim, budget, done);
    if (st == AEF_OK && *done) {
        sim->active = sim->prep.bank; /* between two steps */
        sim->vzero = 0;
    }
    return st;
}

unsigned long aef_sim_step_work(const aef_sim_t *sim)
{
    const aef_ssm_t *s;
    if (sim == NULL) {
        return 0;
    }
    s = &BANK(sim)->ssm;
    return ((unsigned long)s->nx + 2ul * s->nj) * (s->nx + s->nv);
}

const aef_sim_bank_t *aef_sim_active(const aef_sim_t *sim)
{
    return sim != NULL ? BANK(sim) : NULL;
}

/* Init of a cleared sim on model (checked), or on sched's tables when
 * sched is not NULL. */
static aef_status_t init(aef_sim_t *sim, const aef_model_t *model,
                         const aef_schedule_t *sched, aef_real_t U, aef_real_t rho,
                         aef_real_t mach, aef_real_t h)
{
    aef_status_t st;
    sim->model = model;
    sim->sched = sched;
    sim->active = spare_bank(sim); /* so that the first goes to bank 0 */
    st = aef_sim_set_condition_mach(sim, U, rho, mach, h);
    if (st == AEF_OK) {
        const aef_ssm_t *s = &BANK(sim)->ssm;
        unsigned j;
        int r;
        for (j = 0; j < s->nj; ++j) {
            for (r = -1; r <= 1; ++r) {
                sim->f0[j][r + 1] = aef_ssm_joint_constant(s, j, r);
            }
        }
    }
    return st;
}

aef_status_t aef_sim_init_cfg(unsigned long signature, size_t size,
                              aef_sim_t *sim, const aef_model_t *model,
                              aef_real_t U, aef_real_t rho, aef_real_t h)
{
    aef_status_t st = aef_config_check(signature, size, sizeof(aef_sim_t));
    if (st != AEF_OK) {
        return st;
    }
    if (sim == NULL || model == NULL) {
        return AEF_ERR_NULL;
    }
    memset(sim, 0, sizeof *sim);
    st = aef_model_check(model);
    if (st != AEF_OK) {
        return st;
    }
    return init(sim, model, NULL, U, rho, model->mach, h);
}

aef_status_t aef_sim_init_schedule_cfg(unsigned long signature, size_t size,
                                       aef_sim_t *sim, const aef_schedule_t *sched,
                                       aef_real_t U, aef_real_t rho, aef_real_t mach,
                                       aef_real_t h)
{
    aef_status_t st = aef_config_check(signature, size, sizeof(aef_sim_t));
    if (st != AEF_OK) {
        return st;
    }
    if (sim == NULL || sched == NULL) {
        return AEF_ERR_NULL;
    }
    memset(sim, 0, sizeof *sim);
    if (sched->n == 0 || sched->n > AEF_MAX_MACH) {
        return AEF_ERR_DIM;
    }
    return init(sim, &sched->model[0], sched, U, rho, mach, h);
}

aef_status_t aef_sim_set_state(aef_sim_t *sim, const aef_real_t *x, aef_real_t t)
{
    unsigned i;
    if (sim == NULL || x == NULL) {
        return AEF_ERR_NULL;
    }
    if (!sim->ready) {
        return AEF_ERR_RANGE;
    }
    if (!isfinite(t)) {
        return AEF_ERR_NONFINITE;
    }
    for (i = 0; i < BANK(sim)->ssm.nx; ++i) {
        if (!isfinite(x[i])) {
            return AEF_ERR_NONFINITE;
        }
    }
    memcpy(AEF_SIM_X(sim), x, BANK(sim)->ssm.nx * sizeof x[0]);
    sim->t = t;
    update_regions(sim);
    sim->ready = 1; /* clears a divergence */
    return AEF_OK;
}

aef_status_t aef_sim_set_bounds(aef_sim_t *sim, aef_real_t max_joint,
                                aef_real_t max_state)
{
    if (sim == NULL) {
        return AEF_ERR_NULL;
    }
    if (!isfinite(max_joint) || !isfinite(max_state)) {
        return AEF_ERR_NONFINITE;
    }
    if (max_joint < AEF_R(0.0) || max_state < AEF_R(0.0)) {
        return AEF_ERR_RANGE;
    }
    sim->bound_joint = max_joint;
    sim->bound_state = max_state;
    return AEF_OK;
}

void aef_sim_forcing(const aef_sim_t *sim, const aef_real_t *u, const int *regions,
                     aef_real_t *v)
{
    const aef_ssm_t *ssm = &BANK(sim)->ssm;
    unsigned k, j;
    for (k = 0; k < ssm->nu; ++k) {
        v[k] = u != NULL ? u[k] : AEF_R(0.0);
    }
    for (j = 0; j < ssm->nj; ++j) {
        v[ssm->nu + j] = sim->f0[j][regions[j] + 1];
    }
}

/* Four row sums a0..a3 of a block's column c (4 entries) times one input
 * component; a full block of 8 rows is two of them. */
#define ACC4(a0, a1, a2, a3, c, xk)     \
    do {                                \
        a0 = AEF_MAC(a0, (c)[0], (xk)); \
        a1 = AEF_MAC(a1, (c)[1], (xk)); \
        a2 = AEF_MAC(a2, (c)[2], (xk)); \
        a3 = AEF_MAC(a3, (c)[3], (xk)); \
    } while (0)
#define ACC8(c, xk)                              \
    do {                                         \
        ACC4(s0, s1, s2, s3, (c), (xk));         \
        ACC4(s4, s5, s6, s7, (c) + 4, (xk));     \
    } while (0)

/* The r <= 4 sums of a last block into y; returns their sum. Four are
 * stored directly, fewer through a small array. */
static aef_real_t store_tail(aef_real_t *y, unsigned r, aef_real_t s0, aef_real_t s1,
                             aef_real_t s2, aef_real_t s3)
{
    if (r == AEF_SIM_BLOCK / 2) {
        y[0] = s0;
        y[1] = s1;
        y[2] = s2;
        y[3] = s3;
        return (s0 + s1) + (s2 + s3);
    } else {
        const aef_real_t sum[AEF_SIM_BLOCK / 2] = {s0, s1, s2, s3};
        aef_real_t total = AEF_R(0.0);
        unsigned k;
        for (k = 0; k < r; ++k) {
            y[k] = sum[k];
            total += sum[k];
        }
        return total;
    }
}

/* The last block of P when it holds r <= 4 rows: its first 4 rows of
 * each column only (the rest are padding), summed as the full blocks are
 * (the same operations in the same order, so the same bits). Returns the
 * sum of the r outputs. */
static aef_real_t tail4(const aef_real_t *c, unsigned r, unsigned nx, unsigned nv,
                        const aef_real_t *x, const aef_real_t *v, aef_real_t *y)
{
    aef_real_t s0 = AEF_R(0.0), s1 = AEF_R(0.0), s2 = AEF_R(0.0), s3 = AEF_R(0.0);
    unsigned k;
    for (k = 0; k + 4 <= nx; k += 4, c += 4 * AEF_SIM_BLOCK) {
        const aef_real_t x0 = x[k], x1 = x[k + 1], x2 = x[k + 2], x3 = x[k + 3];
        ACC4(s0, s1, s2, s3, c, x0);
        ACC4(s0, s1, s2, s3, c + AEF_SIM_BLOCK, x1);
        ACC4(s0, s1, s2, s3, c + 2 * AEF_SIM_BLOCK, x2);
        ACC4(s0, s1, s2, s3, c + 3 * AEF_SIM_BLOCK, x3);
    }
    for (; k < nx; ++k, c += AEF_SIM_BLOCK) {
        ACC4(s0, s1, s2, s3, c, x[k]);
    }
    for (k = 0; k < nv; ++k, c += AEF_SIM_BLOCK) {
        ACC4(s0, s1, s2, s3, c, v[k]);
    }
    return store_tail(y, r, s0, s1, s2, s3);
}

#ifdef AEF_REAL_FLOAT
/*
 * Two full blocks (16 rows) at once, for float builds, and with TAIL the
 * last block after them when it holds r <= 4 rows (20 rows at once): 16
 * or 20 accumulators and four inputs fit the 32 single-precision
 * registers of Cortex-M4F and M7 (double has 16 registers: it stays with
 * one block), so each input is loaded once for all the rows. The same
 * operations in the same order per row as one block at a time, so the
 * same bits. Returns the sum of the outputs.
 */
#define AEF_SIM_PAIR_KERNEL(NAME, TAIL)                                                  \
    static aef_real_t NAME(const aef_real_t *c, unsigned cols, unsigned nx, unsigned nv, \
                           const aef_real_t *x, const aef_real_t *v, aef_real_t *y,      \
                           unsigned r)                                                   \
    {                                                                                    \
        const aef_real_t *d = c + (size_t)cols * AEF_SIM_BLOCK;                          \
        const aef_real_t *e = d + (size_t)cols * AEF_SIM_BLOCK;                          \
        aef_real_t s0 = AEF_R(0.0), s1 = AEF_R(0.0), s2 = AEF_R(0.0), s3 = AEF_R(0.0);   \
        aef_real_t s4 = AEF_R(0.0), s5 = AEF_R(0.0), s6 = AEF_R(0.0), s7 = AEF_R(0.0);   \
        aef_real_t t0 = AEF_R(0.0), t1 = AEF_R(0.0), t2 = AEF_R(0.0), t3 = AEF_R(0.0);   \
        aef_real_t t4 = AEF_R(0.0), t5 = AEF_R(0.0), t6 = AEF_R(0.0), t7 = AEF_R(0.0);   \
        aef_real_t u0 = AEF_R(0.0), u1 = AEF_R(0.0), u2 = AEF_R(0.0), u3 = AEF_R(0.0);   \
        aef_real_t total;                                                                \
        unsigned k;                                                                      \
        for (k = 0; k + 4 <= nx; k += 4, c += 4 * AEF_SIM_BLOCK, d += 4 * AEF_SIM_BLOCK, \
            e += 4 * AEF_SIM_BLOCK) {                                                    \
            const aef_real_t x0 = x[k], x1 = x[k + 1], x2 = x[k + 2], x3 = x[k + 3];     \
            ACC_ROWS(TAIL, 0, x0);                                                       \
            ACC_ROWS(TAIL, 1, x1);                                                       \
            ACC_ROWS(TAIL, 2, x2);                                                       \
            ACC_ROWS(TAIL, 3, x3);                                                       \
        }                                                                                \
        for (; k < nx; ++k, c += AEF_SIM_BLOCK, d += AEF_SIM_BLOCK, e += AEF_SIM_BLOCK) { \
            ACC_ROWS(TAIL, 0, x[k]);                                                     \
        }                                                                                \
        for (k = 0; k < nv; ++k, c += AEF_SIM_BLOCK, d += AEF_SIM_BLOCK, e += AEF_SIM_BLOCK) { \
            ACC_ROWS(TAIL, 0, v[k]);                                                     \
        }                                                                                \
        y[0] = s0;                                                                       \
        y[1] = s1;                                                                       \
        y[2] = s2;                                                                       \
        y[3] = s3;                                                                       \
        y[4] = s4;                                                                       \
        y[5] = s5;                                                                       \
        y[6] = s6;                                                                       \
        y[7] = s7;                                                                       \
        y[8] = t0;                                                                       \
        y[9] = t1;                                                                       \
        y[10] = t2;                                                                      \
        y[11] = t3;                                                                      \
        y[12] = t4;                                                                      \
        y[13] = t5;                                                                      \
        y[14] = t6;                                                                      \
        y[15] = t7;                                                                      \
        total = (((s0 + s1) + (s2 + s3)) + ((s4 + s5) + (s6 + s7))) +                    \
                (((t0 + t1) + (t2 + t3)) + ((t4 + t5) + (t6 + t7)));                     \
        if (TAIL) {                                                                      \
            total += store_tail(y + 2 * AEF_SIM_BLOCK, r, u0, u1, u2, u3);               \
        }                                                                                \
        (void)e;                                                                         \
        (void)r;                                                                         \
        return total;                                                                    \
    }
/* column o of the 4 in hand, times xk, into the 16 (or 20) row sums */
#define ACC_ROWS(TAIL, o, xk)                                            \
    do {                                                                 \
        ACC8(c + (o) * AEF_SIM_BLOCK, (xk));                             \
        ACC4(t0, t1, t2, t3, d + (o) * AEF_SIM_BLOCK, (xk));             \
        ACC4(t4, t5, t6, t7, d + (o) * AEF_SIM_BLOCK + 4, (xk));         \
        if (TAIL) {                                                      \
            ACC4(u0, u1, u2, u3, e + (o) * AEF_SIM_BLOCK, (xk));         \
        }                                                                \
    } while (0)
AEF_SIM_PAIR_KERNEL(pair16, 0)
AEF_SIM_PAIR_KERNEL(pair16_tail4, 1)
#undef ACC_ROWS
#undef AEF_SIM_PAIR_KERNEL
#endif

/*
 * y = P [x; v] in the blocked layout of sim.h: per block of 8
 * rows, the row sums accumulated in column order (x then v; the same order
 * on every target), four columns per pass (in float, two blocks at once
 * while two full ones remain). Returns the sum of the outputs, which is
 * not finite when some output is not (or they overflow).
 */
aef_real_t aef_sim_matvec(const aef_real_t *a, unsigned rows, unsigned nx, unsigned nv,
                      const aef_real_t *x, const aef_real_t *v, aef_real_t *y)
{
    const unsigned cols = nx + nv;
    aef_real_t total = AEF_R(0.0);
    unsigned i, k, r;
    for (i = 0; i < rows; i += AEF_SIM_BLOCK) {
        const aef_real_t *c = a + (size_t)i * cols;
        aef_real_t s0 = AEF_R(0.0), s1 = AEF_R(0.0), s2 = AEF_R(0.0), s3 = AEF_R(0.0);
        aef_real_t s4 = AEF_R(0.0), s5 = AEF_R(0.0), s6 = AEF_R(0.0), s7 = AEF_R(0.0);
        if (rows - i <= AEF_SIM_BLOCK / 2) { /* a last block of at most 4 rows */
            total += tail4(c, rows - i, nx, nv, x, v, y + i);
            break;
        }
#ifdef AEF_REAL_FLOAT
        if (rows - i > 2 * AEF_SIM_BLOCK && rows - i <= 2 * AEF_SIM_BLOCK + 4) {
            total += pair16_tail4(c, cols, nx, nv, x, v, y + i, rows - i - 2 * AEF_SIM_BLOCK);
            break; /* the last rows */
        }
        if (rows - i >= 2 * AEF_SIM_BLOCK) {
            total += pair16(c, cols, nx, nv, x, v, y + i, 0);
            i += AEF_SIM_BLOCK; /* and the loop's own */
            continue;
        }
#endif
        for (k = 0; k + 4 <= nx; k += 4, c += 4 * AEF_SIM_BLOCK) {
            const aef_real_t x0 = x[k], x1 = x[k + 1], x2 = x[k + 2], x3 = x[k + 3];
            ACC8(c, x0);
            ACC8(c + AEF_SIM_BLOCK, x1);
            ACC8(c + 2 * AEF_SIM_BLOCK, x2);
            ACC8(c + 3 * AEF_SIM_BLOCK, x3);
        }
        for (; k < nx; ++k, c += AEF_SIM_BLOCK) {
            ACC8(c, x[k]);
        }
        for (k = 0; k < nv; ++k, c += AEF_SIM_BLOCK) {
            ACC8(c, v[k]);
        }
        if (i + AEF_SIM_BLOCK <= rows) {
            y[i] = s0;
            y[i + 1] = s1;
            y[i + 2] = s2;
            y[i + 3] = s3;
            y[i + 4] = s4;
            y[i + 5] = s5;
            y[i + 6] = s6;
            y[i + 7] = s7;
            total += ((s0 + s1) + (s2 + s3)) + ((s4 + s5) + (s6 + s7));
        } else { /* the last, partial block */
            const aef_real_t sum[AEF_SIM_BLOCK] = {s0, s1, s2, s3, s4, s5, s6, s7};
            for (r = 0; i + r < rows; ++r) {
                y[i + r] = sum[r];
                total += sum[r];
            }
        }
    }
    return total;
}
#undef ACC8
#undef ACC4

/* A joint's end values from its two rows of the full step (interleaved,
 * `last` of sim.h), in one pass over [x; v], each summed in column order
 * with AEF_MAC (two columns per pass over x: the same operations in the
 * same order). */
static void predict(const aef_real_t *r, unsigned nx, unsigned nv, const aef_real_t *x,
                    const aef_real_t *v, aef_real_t *eps, aef_real_t *rate)
{
    aef_real_t e = AEF_R(0.0), d = AEF_R(0.0);
    unsigned i;
    for (i = 0; i + 2 <= nx; i += 2, r += 4) {
        const aef_real_t x0 = x[i], x1 = x[i + 1];
        e = AEF_MAC(e, r[0], x0);
        d = AEF_MAC(d, r[1], x0);
        e = AEF_MAC(e, r[2], x1);
        d = AEF_MAC(d, r[3], x1);
    }
    if (i < nx) {
        e = AEF_MAC(e, r[0], x[i]);
        d = AEF_MAC(d, r[1], x[i]);
        r += 2;
    }
    for (i = 0; i < nv; ++i, r += 2) {
        e = AEF_MAC(e, r[0], v[i]);
        d = AEF_MAC(d, r[1], v[i]);
    }
    *eps = e;
    *rate = d;
}

aef_status_t aef_sim_step(aef_sim_t *sim, const aef_real_t *u)
{
    const aef_sim_bank_t *b;
    const aef_ssm_t *s;
    const aef_model_t *m;
    const aef_sim_conf_t *cf;
    unsigned nx, nv, i, k, j;
    unsigned long row, ops = 0;
    int slow = 0, finite;
    const aef_real_t *x, *jeps, *jrate;
    aef_real_t *xn, *jeps1, *jrate1;
    if (sim == NULL) {
        return AEF_ERR_NULL;
    }
    if (!sim->ready) {
        return AEF_ERR_RANGE;
    }
    b = BANK(sim);
    s = &b->ssm;
    m = s->model;
    nx = s->nx;
    nv = s->nv;
    row = nx + nv;
    if (u != NULL) {
        for (k = 0; k < s->nu; ++k) {
            if (!isfinite(u[k])) {
                return AEF_ERR_NONFINITE;
            }
        }
    }
    if (sim->ready == 2) {
        return AEF_DIVERGED;
    }
    /* prediction: each joint's end values from its rows of the full step;
     * v is kept from the last step while it has no input and no switch */
    if (u != NULL || !sim->vzero) {
        aef_sim_forcing(sim, u, sim->region, sim->v);
    }
    sim->vzero = u == NULL;
    cf = &b->conf[sim->config];
    x = AEF_SIM_X(sim);
    xn = AEF_SIM_XNEXT(sim);
    jeps = AEF_SIM_JEPS(sim);
    jrate = AEF_SIM_JRATE(sim);
    jeps1 = sim->jeps[1u - sim->xi]; /* the joints at xn */
    jrate1 = sim->jrate[1u - sim->xi];
    for (j = 0; j < s->nj && !slow; ++j) {
        const aef_real_t off = m->joint_offset[j];
        predict(cf->last[j], nx, nv, x, sim->v, &jeps1[j], &jrate1[j]);
        ops += 2 * row;
        slow = aef_ssm_region(s, j, jeps1[j]) != sim->region[j] ||
               aef_sim_grazes(jeps[j] - off, jrate[j], jeps1[j] - off,
                              jrate1[j], b->h, m->joint_delta[j],
                              sim->region[j]);
    }
    if (slow) {
        sim->ops_last = ops;
        aef_sim_switch_step(sim, u); /* adds its own */
        ops = sim->ops_last;
        ++sim->slow_steps;
        finite = 1;
        for (i = 0; i < nx; ++i) {
            finite &= isfinite(xn[i]) ? 1 : 0;
        }
    } else {
        /* fast path: one product with the full step's [Phi | Gamma] */
        finite = isfinite(aef_sim_matvec(cf->pg[b->ngrid - 1], nx, nx, nv, x, sim->v, xn));
        ops += (unsigned long)nx * row;
    }
    sim->ops_last = ops;
    sim->ops_max = ops > sim->ops_max ? ops : sim->ops_max;
    sim->xi = 1u - sim->xi;
    if (slow) {
        update_regions(sim); /* the joints at the new state */
    }
    sim->t += b->h;
    ++sim->steps;
    /* divergence guard */
    if (!finite) {
        sim->ready = 2;
        return AEF_DIVERGED;
    }
    if (sim->bound_state > AEF_R(0.0)) {
        for (i = 0; i < nx; ++i) {
            if (AEF_FABS(AEF_SIM_X(sim)[i]) > sim->bound_state) {
                sim->ready = 2;
                return AEF_DIVERGED;
            }
        }
    }
    if (sim->bound_joint > AEF_R(0.0)) {
        for (j = 0; j < s->nj; ++j) {
            if (AEF_FABS(AEF_SIM_JEPS(sim)[j]) > sim->bound_joint) {
                sim->ready = 2;
                return AEF_DIVERGED;
            }
        }
    }
    return AEF_OK;
}

const aef_real_t *aef_sim_state(const aef_sim_t *sim)
{
    return sim != NULL ? AEF_SIM_X(sim) : NULL;
}

aef_status_t aef_sim_joint(const aef_sim_t *sim, unsigned j, aef_real_t *eps)
{
    if (sim == NULL || eps == NULL) {
        return AEF_ERR_NULL;
    }
    if (j >= BANK(sim)->ssm.nj) {
        return AEF_ERR_RANGE;
    }
    *eps = AEF_SIM_JEPS(sim)[j];
    return AEF_OK;
}

aef_status_t aef_sim_root_pitch(const aef_sim_t *sim, aef_real_t *theta)
{
    const aef_real_t *r;
    aef_real_t a = AEF_R(0.0);
    unsigned i;
    if (sim == NULL || theta == NULL) {
        return AEF_ERR_NULL;
    }
    r = sim->model->root_row;
    for (i = 0; i < BANK(sim)->ssm.n; ++i) {
        a += r[i] * AEF_SIM_X(sim)[i];
    }
    *theta = a;
    return AEF_OK;
}
