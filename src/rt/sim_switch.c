/* aefin runtime: the integrator's switch step (sim_parts.h, sim.h
 * "Method", steps 1 to 5). */
#include "aefin/rt/sim_parts.h"

#include <math.h>
#include <string.h>

/* On normalized time within a sub-interval: 100 ulps (1.1e-14 in double,
 * 6e-6 in float). A crossing off by that moves the state by at most the
 * joint's force change over that time, O(ROOT_TOL dt) of a step. */
#define ROOT_TOL (AEF_R(100.0) * AEF_REAL_EPS)

int aef_sim_grazes(aef_real_t y0, aef_real_t d0, aef_real_t y1, aef_real_t d1, aef_real_t len,
                   aef_real_t delta, int r)
{
    aef_real_t c1 = len * d0, c2 = AEF_R(3.0) * (y1 - y0) - len * (AEF_R(2.0) * d0 + d1);
    aef_real_t c3 = AEF_R(2.0) * (y0 - y1) + len * (d0 + d1);
    aef_real_t qa = AEF_R(3.0) * c3, qb = AEF_R(2.0) * c2, qc = c1, roots[2];
    /* The Hermite basis bounds the interpolant: |H - convex combination of
     * y0, y1| <= (4/27) len (|d0| + |d1|). Far from every threshold, no
     * extremum can cross one: skip the cubic. */
    const aef_real_t reach = (AEF_R(4.0) / AEF_R(27.0)) * len * (AEF_FABS(d0) + AEF_FABS(d1));
    const aef_real_t hi = (y0 > y1 ? y0 : y1) + reach, lo = (y0 < y1 ? y0 : y1) - reach;
    int nroot = 0, i;
    if ((r == 0 && hi <= delta && lo >= -delta) || (r > 0 && lo >= delta) ||
        (r < 0 && hi <= -delta)) {
        return 0;
    }
    if (qa != AEF_R(0.0)) {
        aef_real_t disc = qb * qb - AEF_R(4.0) * qa * qc;
        if (disc >= AEF_R(0.0)) {
            aef_real_t sq = AEF_SQRT(disc);
            aef_real_t q = -AEF_R(0.5) * (qb + (qb >= AEF_R(0.0) ? sq : -sq));
            roots[nroot++] = q / qa;
            if (q != AEF_R(0.0)) {
                roots[nroot++] = qc / q;
            }
        }
    } else if (qb != AEF_R(0.0)) {
        roots[nroot++] = -qc / qb;
    }
    for (i = 0; i < nroot; ++i) {
        aef_real_t s = roots[i];
        if (s > AEF_R(0.0) && s < AEF_R(1.0)) {
            aef_real_t y = y0 + s * (c1 + s * (c2 + s * c3));
            if ((r == 0 && (y > delta || y < -delta)) || (r > 0 && y < delta) ||
                (r < 0 && y > -delta)) {
                return 1;
            }
        }
    }
    return 0;
}

/* The joint's Taylor polynomial sum_m coef[m] s^m, m = 0..k, and its
 * derivative in s. */
static aef_real_t poly(const aef_real_t *coef, unsigned k, aef_real_t s)
{
    aef_real_t p = coef[k];
    while (k-- > 0) {
        p = p * s + coef[k];
    }
    return p;
}

/* The polynomial and its derivative in s, in one pass. */
static aef_real_t poly2(const aef_real_t *coef, unsigned k, aef_real_t s, aef_real_t *deriv)
{
    aef_real_t p = coef[k], d = AEF_R(0.0);
    while (k-- > 0) {
        d = d * s + p;
        p = p * s + coef[k];
    }
    *deriv = d;
    return p;
}

/* > 0 once the joint (y relative to the gap centre) is past the threshold
 * on `side` (+1 the upper, -1 the lower) seen from region r. */
static aef_real_t past(aef_real_t y, aef_real_t delta, int r, int side)
{
    if (r == 0) {
        return side > 0 ? y - delta : -delta - y;
    }
    return r > 0 ? delta - y : y + delta;
}

/*
 * Earliest s in (s0, 1] where the joint leaves region r on its polynomial
 * (8 samples, then safeguarded Newton on the threshold crossed, to
 * ROOT_TOL), or 2 when it stays. *side: the threshold crossed (+1 upper,
 * -1 lower). In the gap each threshold has its own side function, so that
 * the one just entered through (at s0, within rounding) cannot be taken
 * for a crossing when the joint crosses the whole gap before the first
 * sample. *evals counts polynomial evaluations, a Newton iteration two
 * (at most AEF_SIM_ROOT_EVALS).
 */
static aef_real_t first_crossing(const aef_real_t *coef, unsigned k, aef_real_t off,
                             aef_real_t delta, int r, aef_real_t s0, int *side,
                             unsigned *evals)
{
    aef_real_t a = s0, b = s0, fa[2], fb = AEF_R(0.0), fl, c, y;
    int i, sd = 0, q, sign;
    y = poly(coef, k, s0) - off;
    *evals = 1;
    for (q = 0; q < 2; ++q) { /* q = 0: the lower threshold, 1: the upper */
        fa[q] = past(y, delta, r, 2 * q - 1);
        if (fa[q] > AEF_R(0.0)) {
            fa[q] = AEF_R(0.0); /* just switched here: the start counts as inside */
        }
    }
    for (i = 1; i <= AEF_SIM_SAMPLES && sd == 0; ++i) {
        b = s0 + (AEF_R(1.0) - s0) * (aef_real_t)i / AEF_SIM_SAMPLES;
        y = poly(coef, k, b) - off;
        ++*evals;
        for (q = 0; q < 2; ++q) {
            const aef_real_t f = past(y, delta, r, 2 * q - 1);
            if (f > AEF_R(0.0) && sd == 0) {
                sd = 2 * q - 1;
                fb = f;
            } else {
                fa[q] = f;
            }
        }
        if (sd == 0) {
            a = b;
        }
    }
    if (sd == 0) {
        return AEF_R(2.0);
    }
    *side = r == 0 ? sd : -r;
    /* d(past)/dy: +1 for the upper threshold from the gap or the lower
     * contact, -1 otherwise */
    sign = r == 0 ? sd : (r > 0 ? -1 : 1);
    fl = fa[(sd + 1) / 2];
    c = (fl == fb) ? AEF_R(0.5) * (a + b) : (a * fb - b * fl) / (fb - fl);
    for (i = 0; i < AEF_SIM_ROOT_ITERS; ++i) {
        aef_real_t dp, f, df, cn;
        f = past(poly2(coef, k, c, &dp) - off, delta, r, sd);
        df = (aef_real_t)sign * dp;
        *evals += 2;
        if (f > AEF_R(0.0)) {
            b = c;
        } else {
            a = c;
        }
        cn = df != AEF_R(0.0) ? c - f / df : AEF_R(0.5) * (a + b);
        if (AEF_FABS(cn - c) <= ROOT_TOL || b - a <= ROOT_TOL) {
            return cn > a && cn < b ? cn : c;
        }
        c = (cn > a && cn < b) ? cn : AEF_R(0.5) * (a + b);
    }
    return c;
}

/* Cubic Hermite value and rate at fraction f of an interval of length len
 * from (y0, d0) to (y1, d1). */
static void hermite(aef_real_t y0, aef_real_t d0, aef_real_t y1, aef_real_t d1, aef_real_t len,
                    aef_real_t f, aef_real_t *y, aef_real_t *d)
{
    const aef_real_t f2 = f * f, f3 = f2 * f;
    *y = (AEF_R(2.0) * f3 - AEF_R(3.0) * f2 + AEF_R(1.0)) * y0 + (f3 - AEF_R(2.0) * f2 + f) * len * d0 +
         (AEF_R(3.0) * f2 - AEF_R(2.0) * f3) * y1 + (f3 - f2) * len * d1;
    *d = ((AEF_R(6.0) * f2 - AEF_R(6.0) * f) * (y0 - y1)) / len +
         (AEF_R(3.0) * f2 - AEF_R(4.0) * f + AEF_R(1.0)) * d0 + (AEF_R(3.0) * f2 - AEF_R(2.0) * f) * d1;
}

/*
 * Step 4 of sim.h: the state y at the sub-interval's start whose flow in
 * configuration cn passes through the true state after joint j switches
 * at normalized time s from region r to rn. coef: joint j's Taylor
 * polynomial in the old configuration. x is corrected in place:
 *   y = x - sum_k w_k G_k,  w_k = (-1)^k sum_{q=k+1..K} S_(q-k-1) s^q / q,
 * with the change of force along the old flow dF(s) = sum_m S_m s^m.
 */
static void correct(aef_sim_t *sim, unsigned cn, unsigned j, int r, int rn,
                    const aef_real_t *coef, aef_real_t s, aef_real_t *x)
{
    const aef_sim_bank_t *bk = &sim->bank[sim->active];
    const aef_ssm_t *ss = &bk->ssm;
    const unsigned K = bk->nterms, nx = ss->nx;
    const aef_real_t a = ss->dk[j] * (aef_real_t)((rn != 0) - (r != 0));
    const aef_real_t b0 = sim->f0[j][rn + 1] - sim->f0[j][r + 1];
    aef_real_t *u = sim->cw[0], *sm = sim->cw[1], *w = sim->cw[2];
    aef_real_t *dx = sim->seg == x ? sim->x1 : sim->seg;
    aef_real_t pw = AEF_R(1.0);
    unsigned k, q, i;
    for (q = 1; q <= K; ++q) {
        pw *= s;
        u[q] = pw * aef_sim_inv[q - 1];
    }
    sm[0] = a * coef[0] + b0;
    for (k = 1; k < K; ++k) {
        sm[k] = a * coef[k];
    }
    for (k = 0; k < K; ++k) {
        aef_real_t acc = AEF_R(0.0);
        for (q = k + 1; q <= K; ++q) {
            acc += sm[q - k - 1] * u[q];
        }
        w[k] = (k % 2 == 1) ? -acc : acc;
    }
    aef_sim_matvec(bk->conf[cn].gcorr[j], nx, K, 0, w, NULL, dx);
    for (i = 0; i < nx; ++i) {
        x[i] -= dx[i];
    }
    sim->ops_last += (unsigned long)AEF_SIM_PAD(nx) * K + (unsigned long)K * (K + 1) / 2;
}

void aef_sim_switch_step(aef_sim_t *sim, const aef_real_t *u)
{
    const aef_sim_bank_t *bk = &sim->bank[sim->active];
    const aef_ssm_t *ss = &bk->ssm;
    const aef_model_t *m = ss->model;
    const unsigned nx = ss->nx, nv = ss->nv, nj = ss->nj, K = bk->nterms;
    const unsigned ng = AEF_SIM_PAD(2 * bk->ngrid), nt = AEF_SIM_PAD(K + 1);
    const unsigned long row = nx + nv, mat = (unsigned long)nx * row;
    aef_real_t e0[AEF_MAX_JOINTS], d0[AEF_MAX_JOINTS];
    aef_real_t e1[AEF_MAX_JOINTS], d1[AEF_MAX_JOINTS];
    aef_real_t *base = sim->xa, *other = sim->seg, s0 = AEF_R(0.0);
    unsigned a = 0, i0 = 1, slots = 0, c, j;
    c = sim->config;
    memcpy(base, AEF_SIM_X(sim), nx * sizeof *base);
    for (j = 0; j < nj; ++j) {
        e0[j] = AEF_SIM_JEPS(sim)[j];
        d0[j] = AEF_SIM_JRATE(sim)[j];
    }
    aef_sim_forcing(sim, u, sim->region, sim->v);
    for (;;) {
        const unsigned R = bk->ngrid - a;
        unsigned i, found = 0, flagged = 0, evals, jb = 0;
        int side = 0, side_b = 0;
        aef_real_t best = AEF_R(2.0), sstart;
        /* 1. every joint at every grid point from the base, then the first
         * sub-interval that changes region or grazes */
        for (j = 0; j < nj; ++j) {
            aef_sim_matvec(bk->conf[c].grid[j], ng, nx, nv, base, sim->v, sim->gvals[j]);
        }
        sim->ops_last += nj * ng * row;
        for (i = i0; i <= R && !flagged; ++i) {
            const aef_real_t len = (i == 1 ? AEF_R(1.0) - s0 : AEF_R(1.0)) * bk->dt;
            for (j = 0; j < nj; ++j) {
                const aef_real_t off = m->joint_offset[j];
                e1[j] = sim->gvals[j][2 * (i - 1)];
                d1[j] = sim->gvals[j][2 * (i - 1) + 1];
                if (aef_ssm_region(ss, j, e1[j]) != sim->region[j] ||
                    aef_sim_grazes(e0[j] - off, d0[j], e1[j] - off, d1[j], len,
                                   m->joint_delta[j], sim->region[j])) {
                    flagged |= 1u << j;
                }
            }
            if (flagged) {
                found = i;
            } else {
                memcpy(e0, e1, nj * sizeof *e0);
                memcpy(d0, d1, nj * sizeof *d0);
            }
        }
        if (!found || slots >= AEF_MAX_SWITCHES_PER_STEP) {
            if (found) {
                ++sim->switch_overflows; /* regions refreshed from the end */
            }
            aef_sim_matvec(bk->conf[c].pg[R - 1], nx, nx, nv, base, sim->v,
                           AEF_SIM_XNEXT(sim));
            sim->ops_last += mat;
            return;
        }
        ++slots;
        /* 2. to the sub-interval's start */
        sstart = found == 1 ? s0 : AEF_R(0.0);
        if (found > 1) {
            aef_real_t *t = base;
            aef_sim_matvec(bk->conf[c].pg[found - 2], nx, nx, nv, base, sim->v, other);
            sim->ops_last += mat;
            base = other;
            other = t;
            a += found - 1;
        }
        /* 3. the earliest crossing of the joints flagged */
        for (j = 0; j < nj; ++j) {
            if (flagged & (1u << j)) {
                aef_real_t sc;
                aef_sim_matvec(bk->conf[c].taylor[j], nt, nx, nv, base, sim->v,
                               sim->coef[j]);
                sc = first_crossing(sim->coef[j], K, m->joint_offset[j],
                                    m->joint_delta[j], sim->region[j], sstart,
                                    &side, &evals);
                sim->ops_last += nt * row + (K + 1) * (unsigned long)evals;
                if (sc < best) {
                    best = sc;
                    jb = j;
                    side_b = side;
                }
            }
        }
        if (best > AEF_R(1.0)) { /* an alarm the exact search clears: go on after it */
            i0 = 2;
            memcpy(e0, e1, nj * sizeof *e0);
            memcpy(d0, d1, nj * sizeof *d0);
            continue;
        }
        /* 4. switch joint jb at best, correcting the start state */
        {
            const int r = sim->region[jb];
            /* into contact on the side crossed; out of contact into the
             * gap, or through a zero gap to the other side */
            const int rn = r == 0 ? side_b : m->joint_delta[jb] > AEF_R(0.0) ? 0 : -r;
            const unsigned cn = rn != 0 ? (c | (1u << jb)) : (c & ~(1u << jb));
            /* every joint's values at the switch, for the next scan */
            for (j = 0; j < nj; ++j) {
                if (flagged & (1u << j)) {
                    e0[j] = poly2(sim->coef[j], K, best, &d0[j]);
                    d0[j] /= bk->dt;
                } else {
                    const aef_real_t len = (AEF_R(1.0) - sstart) * bk->dt;
                    hermite(e0[j], d0[j], e1[j], d1[j], len,
                            (best - sstart) / (AEF_R(1.0) - sstart), &e0[j], &d0[j]);
                }
            }
            correct(sim, cn, jb, r, rn, sim->coef[jb], best, base);
            sim->region[jb] = rn;
            c = cn;
            aef_sim_forcing(sim, u, sim->region, sim->v);
            ++sim->switches;
            s0 = best;
            i0 = 1;
        }
    }
}
