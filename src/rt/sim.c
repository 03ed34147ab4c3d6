/* aefin runtime: real-time integrator with freeplay joints (sim.h). */
#include "aefin/rt/sim.h"

#include <math.h>
#include <string.h>

#define TERMS (AEF_TAYLOR_TERMS + 1)
#define MAX_SUBSTEPS 1000000.0
#define SAMPLES 8        /* sign samples per segment for a crossing */
#define ROOT_ITERS 100   /* Illinois iterations (converges in ~10) */
#define ROOT_TOL 1e-14   /* on normalized time within a segment */

static unsigned substeps_for(double norm, double tau)
{
    double m = ceil(norm * tau / AEF_TAYLOR_THETA);
    return m < 1.0 ? 1u : (unsigned)m;
}

static void discretize(aef_sim_t *sim, unsigned c)
{
    const aef_ssm_t *s = &sim->ssm;
    const unsigned nx = s->nx, nv = s->nv, row = nx + nv;
    double *pg = sim->pg[c];
    unsigned k, i;
    memset(pg, 0, sizeof sim->pg[c]); /* padding rows stay zero */
    for (k = 0; k < nx + nv; ++k) {
        memset(sim->seg, 0, nx * sizeof sim->seg[0]);
        if (k < nx) { /* column k of Phi: response to the unit state e_k */
            sim->seg[k] = 1.0;
            aef_ssm_taylor(s, c, sim->seg, NULL, sim->h, sim->sub[c], sim->x1,
                           NULL, sim->work);
        } else { /* column of Gamma: unit forcing from rest */
            for (i = 0; i < s->n; ++i) {
                sim->acc[i] = s->Bv[i * nv + (k - nx)];
            }
            aef_ssm_taylor(s, c, sim->seg, sim->acc, sim->h, sim->sub[c],
                           sim->x1, NULL, sim->work);
        }
        for (i = 0; i < nx; ++i) { /* blocked layout, see sim.h */
            pg[(i / AEF_SIM_BLOCK) * row * AEF_SIM_BLOCK + k * AEF_SIM_BLOCK +
               i % AEF_SIM_BLOCK] = sim->x1[i];
        }
    }
}

/* Regions, displacements and rates of the joints at the current state. */
static void update_regions(aef_sim_t *sim)
{
    unsigned j;
    for (j = 0; j < sim->ssm.nj; ++j) {
        sim->jeps[j] = aef_ssm_joint_eps(&sim->ssm, j, sim->x);
        sim->jrate[j] = aef_ssm_joint_rate(&sim->ssm, j, sim->x);
        sim->region[j] = aef_ssm_region(&sim->ssm, j, sim->jeps[j]);
    }
}

aef_status_t aef_sim_set_condition(aef_sim_t *sim, double U, double rho,
                                   double h)
{
    aef_status_t st;
    unsigned c;
    if (sim == NULL) {
        return AEF_ERR_NULL;
    }
    if (!isfinite(h)) {
        return AEF_ERR_NONFINITE;
    }
    if (!(h > 0.0)) {
        return AEF_ERR_RANGE;
    }
    sim->ready = 0;
    st = aef_ssm_build(&sim->ssm, sim->ssm.model, U, rho);
    if (st != AEF_OK) {
        return st;
    }
    sim->h = h;
    sim->nconf = 1u << sim->ssm.nj;
    for (c = 0; c < sim->nconf; ++c) {
        /* the configuration's own [Phi | Gamma] storage is the scratch */
        sim->norm[c] = aef_ssm_norm(&sim->ssm, c, sim->pg[c]);
        if (!(sim->norm[c] * h / AEF_TAYLOR_THETA < MAX_SUBSTEPS)) {
            return AEF_ERR_RANGE;
        }
        sim->sub[c] = substeps_for(sim->norm[c], h);
    }
    for (c = 0; c < sim->nconf; ++c) {
        discretize(sim, c);
    }
    sim->ready = 1;
    return AEF_OK;
}

aef_status_t aef_sim_init(aef_sim_t *sim, const aef_model_t *model, double U,
                          double rho, double h)
{
    if (sim == NULL || model == NULL) {
        return AEF_ERR_NULL;
    }
    memset(sim, 0, sizeof *sim);
    sim->ssm.model = model;
    return aef_sim_set_condition(sim, U, rho, h);
}

aef_status_t aef_sim_set_state(aef_sim_t *sim, const double *x, double t)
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
    for (i = 0; i < sim->ssm.nx; ++i) {
        if (!isfinite(x[i])) {
            return AEF_ERR_NONFINITE;
        }
    }
    memcpy(sim->x, x, sim->ssm.nx * sizeof sim->x[0]);
    sim->t = t;
    update_regions(sim);
    sim->ready = 1; /* clears a divergence */
    return AEF_OK;
}

aef_status_t aef_sim_set_bounds(aef_sim_t *sim, double max_joint,
                                double max_state)
{
    if (sim == NULL) {
        return AEF_ERR_NULL;
    }
    if (!isfinite(max_joint) || !isfinite(max_state)) {
        return AEF_ERR_NONFINITE;
    }
    if (max_joint < 0.0 || max_state < 0.0) {
        return AEF_ERR_RANGE;
    }
    sim->bound_joint = max_joint;
    sim->bound_state = max_state;
    return AEF_OK;
}

/* y(s) - threshold side function of joint j: > 0 once it has left region r
 * through the given threshold. which = +1: upper threshold, -1: lower. */
static double leave_fn(const double *coef, double offset, double delta,
                       int region, int which, double s)
{
    double p = 0.0;
    int k;
    for (k = TERMS - 1; k >= 0; --k) {
        p = p * s + coef[k];
    }
    p -= offset;
    if (region == 0) {
        return which > 0 ? p - delta : -delta - p;
    }
    return region > 0 ? delta - p : p + delta;
}

/* Earliest s in (0, 1] where leave_fn becomes > 0; returns 0 if none. */
static double first_crossing(const double *coef, double offset, double delta,
                             int region, int which)
{
    double a = 0.0, fa = 0.0, b = 0.0, fb = 0.0;
    int k, it, side = 0;
    for (k = 1; k <= SAMPLES; ++k) {
        b = (double)k / SAMPLES;
        fb = leave_fn(coef, offset, delta, region, which, b);
        if (fb > 0.0) {
            break;
        }
        a = b;
        fa = fb;
    }
    if (!(fb > 0.0)) {
        return 0.0;
    }
    if (a == 0.0) {
        fa = leave_fn(coef, offset, delta, region, which, 0.0);
        if (fa > 0.0) {
            fa = 0.0; /* just switched here: treat the start as inside */
        }
    }
    /* Illinois: regula falsi with halving of the stale end */
    for (it = 0; it < ROOT_ITERS && b - a > ROOT_TOL; ++it) {
        double c = (fa == fb) ? 0.5 * (a + b) : (a * fb - b * fa) / (fb - fa);
        double fc;
        if (!(c > a && c < b)) {
            c = 0.5 * (a + b);
        }
        fc = leave_fn(coef, offset, delta, region, which, c);
        if (fc > 0.0) {
            b = c;
            fb = fc;
            if (side == -1) {
                fa *= 0.5;
            }
            side = -1;
        } else {
            a = c;
            fa = fc;
            if (side == 1) {
                fb *= 0.5;
            }
            side = 1;
        }
    }
    return b > 0.0 ? b : ROOT_TOL;
}

/* Does the cubic Hermite interpolant of joint displacement y (values y0, y1,
 * rates d0, d1 over a step h) leave the region r at an interior extremum? */
static int grazes(double y0, double d0, double y1, double d1, double h,
                  double delta, int r)
{
    double c1 = h * d0, c2 = 3.0 * (y1 - y0) - h * (2.0 * d0 + d1);
    double c3 = 2.0 * (y0 - y1) + h * (d0 + d1);
    double qa = 3.0 * c3, qb = 2.0 * c2, qc = c1, roots[2];
    /* The Hermite basis bounds the interpolant: |H - convex combination of
     * y0, y1| <= (4/27) h (|d0| + |d1|). Far from every threshold, no
     * extremum can cross one: skip the cubic. */
    const double reach = (4.0 / 27.0) * h * (fabs(d0) + fabs(d1));
    const double hi = (y0 > y1 ? y0 : y1) + reach, lo = (y0 < y1 ? y0 : y1) - reach;
    int nroot = 0, i;
    if ((r == 0 && hi <= delta && lo >= -delta) || (r > 0 && lo >= delta) ||
        (r < 0 && hi <= -delta)) {
        return 0;
    }
    if (qa != 0.0) {
        double disc = qb * qb - 4.0 * qa * qc;
        if (disc >= 0.0) {
            double sq = sqrt(disc);
            double q = -0.5 * (qb + (qb >= 0.0 ? sq : -sq));
            roots[nroot++] = q / qa;
            if (q != 0.0) {
                roots[nroot++] = qc / q;
            }
        }
    } else if (qb != 0.0) {
        roots[nroot++] = -qc / qb;
    }
    for (i = 0; i < nroot; ++i) {
        double s = roots[i];
        if (s > 0.0 && s < 1.0) {
            double y = y0 + s * (c1 + s * (c2 + s * c3));
            if ((r == 0 && (y > delta || y < -delta)) || (r > 0 && y < delta) ||
                (r < 0 && y > -delta)) {
                return 1;
            }
        }
    }
    return 0;
}

static void forcing(aef_sim_t *sim, const double *u, const int *regions,
                    double *v)
{
    unsigned k, j;
    for (k = 0; k < sim->ssm.nu; ++k) {
        v[k] = u != NULL ? u[k] : 0.0;
    }
    for (j = 0; j < sim->ssm.nj; ++j) {
        v[sim->ssm.nu + j] = aef_ssm_joint_constant(&sim->ssm, j, regions[j]);
    }
}

/* Redo the step from sim->x by exact segments with located switches;
 * result in sim->x1 and sim->region. */
static void slow_step(aef_sim_t *sim, const double *u)
{
    const aef_ssm_t *s = &sim->ssm;
    const aef_model_t *m = s->model;
    const double h = sim->h;
    double done = 0.0, v[AEF_MAX_FORCING];
    unsigned nsw = 0, j;
    double *xs = sim->x1;
    memcpy(xs, sim->x, s->nx * sizeof xs[0]);
    while (h - done > 1e-13 * h) {
        const unsigned c = aef_ssm_config(s, sim->region);
        const double rem = h - done;
        unsigned msub, i;
        double dt;
        int switched = 0;
        forcing(sim, u, sim->region, v);
        aef_ssm_forcing(s, v, sim->acc);
        if (nsw >= AEF_MAX_SWITCHES_PER_STEP) {
            aef_ssm_taylor(s, c, xs, sim->acc, rem,
                           substeps_for(sim->norm[c], rem), xs, NULL, sim->work);
            ++sim->switch_overflows; /* regions refreshed from the end state */
            break;
        }
        msub = substeps_for(sim->norm[c], rem);
        dt = rem / (double)msub;
        for (i = 0; i < msub && !switched; ++i) {
            double s_best = 2.0;
            unsigned j_best = 0;
            int r_best = 0;
            aef_ssm_taylor(s, c, xs, sim->acc, dt, 1, sim->seg, sim->coef,
                           sim->work);
            for (j = 0; j < s->nj; ++j) {
                const double *cf = sim->coef + j * TERMS;
                const int r = sim->region[j];
                int which;
                for (which = -1; which <= 1; which += 2) {
                    double sc;
                    if (r != 0 && which != -r) {
                        continue; /* in contact: only the threshold behind */
                    }
                    sc = first_crossing(cf, m->joint_offset[j],
                                        m->joint_delta[j], r, which);
                    if (sc > 0.0 && sc < s_best) {
                        s_best = sc;
                        j_best = j;
                        /* into contact from the gap; out of contact into the
                         * gap, or through a zero gap to the other side */
                        r_best = (r == 0) ? which
                                 : (m->joint_delta[j] > 0.0) ? 0 : -r;
                    }
                }
            }
            if (s_best <= 1.0) {
                aef_ssm_taylor(s, c, xs, sim->acc, s_best * dt, 1, xs, NULL,
                               sim->work);
                done += s_best * dt;
                sim->region[j_best] = r_best;
                ++nsw;
                ++sim->switches;
                switched = 1;
            } else {
                memcpy(xs, sim->seg, s->nx * sizeof xs[0]);
                done += dt;
            }
        }
    }
}

/* 8 row sums of one block times one input component. */
#define ACC8(c, xk)              \
    do {                         \
        s0 += (c)[0] * (xk);     \
        s1 += (c)[1] * (xk);     \
        s2 += (c)[2] * (xk);     \
        s3 += (c)[3] * (xk);     \
        s4 += (c)[4] * (xk);     \
        s5 += (c)[5] * (xk);     \
        s6 += (c)[6] * (xk);     \
        s7 += (c)[7] * (xk);     \
    } while (0)

/*
 * y = [Phi | Gamma] [x; v] in the blocked layout of sim.h: per block of 8
 * rows, the row sums accumulated in column order (x then v; the same order
 * on every target), four columns per pass. Returns the sum of the outputs,
 * which is not finite when some output is not (or they overflow).
 */
static double matvec(const double *a, unsigned nx, unsigned nv,
                     const double *x, const double *v, double *y)
{
    const unsigned cols = nx + nv;
    double total = 0.0;
    unsigned i, k, r;
    for (i = 0; i < nx; i += AEF_SIM_BLOCK) {
        const double *c = a + (size_t)i * cols;
        double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
        double s4 = 0.0, s5 = 0.0, s6 = 0.0, s7 = 0.0;
        for (k = 0; k + 4 <= nx; k += 4, c += 4 * AEF_SIM_BLOCK) {
            const double x0 = x[k], x1 = x[k + 1], x2 = x[k + 2], x3 = x[k + 3];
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
        if (i + AEF_SIM_BLOCK <= nx) {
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
            const double sum[AEF_SIM_BLOCK] = {s0, s1, s2, s3, s4, s5, s6, s7};
            for (r = 0; i + r < nx; ++r) {
                y[i + r] = sum[r];
                total += sum[r];
            }
        }
    }
    return total;
}
#undef ACC8

static double dot(const double *a, const double *b, unsigned n)
{
    double acc = 0.0;
    unsigned i;
    for (i = 0; i < n; ++i) {
        acc += a[i] * b[i];
    }
    return acc;
}

aef_status_t aef_sim_step(aef_sim_t *sim, const double *u)
{
    const aef_ssm_t *s;
    const aef_model_t *m;
    unsigned nx, n, i, k, j;
    int slow = 0, finite;
    double jeps1[AEF_MAX_JOINTS + 1], jrate1[AEF_MAX_JOINTS + 1];
    if (sim == NULL) {
        return AEF_ERR_NULL;
    }
    if (!sim->ready) {
        return AEF_ERR_RANGE;
    }
    s = &sim->ssm;
    m = s->model;
    nx = s->nx;
    n = s->n;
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
    /* fast path: one product with [Phi | Gamma] of the current configuration */
    forcing(sim, u, sim->region, sim->v);
    finite = isfinite(matvec(sim->pg[aef_ssm_config(s, sim->region)], nx,
                             s->nv, sim->x, sim->v, sim->x1));
    for (j = 0; j < s->nj && !slow; ++j) {
        const double *cj = m->joint_c + (size_t)j * n;
        jeps1[j] = dot(cj, sim->x1, n);
        jrate1[j] = dot(cj, sim->x1 + n, n);
        if (aef_ssm_region(s, j, jeps1[j]) != sim->region[j]) {
            slow = 1;
        } else {
            const double off = m->joint_offset[j];
            slow = grazes(sim->jeps[j] - off, sim->jrate[j], jeps1[j] - off,
                          jrate1[j], sim->h, m->joint_delta[j], sim->region[j]);
        }
    }
    if (slow) {
        slow_step(sim, u);
        ++sim->slow_steps;
        finite = 1;
        for (i = 0; i < nx; ++i) {
            finite &= isfinite(sim->x1[i]) ? 1 : 0;
        }
    }
    memcpy(sim->x, sim->x1, nx * sizeof sim->x[0]);
    if (slow) {
        update_regions(sim);
    } else {
        for (j = 0; j < s->nj; ++j) {
            sim->jeps[j] = jeps1[j];
            sim->jrate[j] = jrate1[j];
        }
    }
    sim->t += sim->h;
    ++sim->steps;
    /* divergence guard */
    if (!finite) {
        sim->ready = 2;
        return AEF_DIVERGED;
    }
    if (sim->bound_state > 0.0) {
        for (i = 0; i < nx; ++i) {
            if (fabs(sim->x[i]) > sim->bound_state) {
                sim->ready = 2;
                return AEF_DIVERGED;
            }
        }
    }
    if (sim->bound_joint > 0.0) {
        for (j = 0; j < s->nj; ++j) {
            if (fabs(sim->jeps[j]) > sim->bound_joint) {
                sim->ready = 2;
                return AEF_DIVERGED;
            }
        }
    }
    return AEF_OK;
}

const double *aef_sim_state(const aef_sim_t *sim)
{
    return sim != NULL ? sim->x : NULL;
}

aef_status_t aef_sim_joint(const aef_sim_t *sim, unsigned j, double *eps)
{
    if (sim == NULL || eps == NULL) {
        return AEF_ERR_NULL;
    }
    if (j >= sim->ssm.nj) {
        return AEF_ERR_RANGE;
    }
    *eps = sim->jeps[j];
    return AEF_OK;
}

aef_status_t aef_sim_root_pitch(const aef_sim_t *sim, double *theta)
{
    const double *r;
    double a = 0.0;
    unsigned i;
    if (sim == NULL || theta == NULL) {
        return AEF_ERR_NULL;
    }
    r = sim->ssm.model->root_row;
    for (i = 0; i < sim->ssm.n; ++i) {
        a += r[i] * sim->x[i];
    }
    *theta = a;
    return AEF_OK;
}
