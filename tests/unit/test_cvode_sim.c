/*
 * Tests of the CVODE reference simulation under a flight condition that
 * varies in time (src/sim/cvode_sim.c, opts.condition), on the Lee, Price &
 * Wong typical section (b = 0.5 m, omega_alpha = 50 rad/s: U = 25 U* m/s):
 * - a callback returning the fixed condition gives the fixed run bit for
 *   bit;
 * - the linear section under a speed ramp (the path that combines three
 *   state spaces) and under a speed ramp with a varying density (the path
 *   that rebuilds) against classical RK4 written here, rebuilding the state
 *   space (aef_ssm_build) at every stage time, at two steps with
 *   Richardson extrapolation: CVODE at rtol 1e-10 agrees to the RK4 error
 *   estimate plus CVODE's own error, and a condition lagging by one output
 *   interval misses by far more;
 * - a speed ramp through the freeplay limit cycles (U* 4 to 6 over 5 s):
 *   CVODE at rtol 1e-8 and 1e-10 agree on the envelope of the cycle to
 *   what the looser tolerance explains;
 * - a condition that cannot be built stops CVODE with that status.
 */
#include "aef_test.h"

#include <math.h>
#include <string.h>

#include "aefin/sim/cvode_sim.h"
#include "aefin/rt/ssm.h"
#include "section_case.h"

#define NX 6          /* the section's states: h, alpha, h', alpha', 2 lags */
#define RHO 1.225     /* kg/m^3 */
#define DT_OUT 1e-3   /* s */
#define T_LIN 2.0     /* s, the linear runs */
#define NOUT_LIN 2000 /* T_LIN / DT_OUT */

static aef_section_t sec;

static double speed(double ustar) { return 25.0 * ustar; }

/* ---- conditions (all smooth in t) ---- */

typedef struct cond {
    double s0, s1, T;  /* U* from s0 to s1 over T s, linear */
    double rho_amp;    /* rho = RHO (1 + rho_amp sin(pi t)) */
    double lag;        /* s: the condition of t - lag (a wrong time) */
} cond_t;

static void cond_at(double t, double *U, double *rho, void *ctx)
{
    const cond_t *c = ctx;
    double tt = t - c->lag;
    *U = speed(c->s0 + (c->s1 - c->s0) * tt / c->T);
    if (c->rho_amp != 0.0) {
        *rho = RHO * (1.0 + c->rho_amp * sin(3.14159265358979323846 * tt));
    }
}

/* Writes the condition it was given: the fixed one. */
static void cond_same(double t, double *U, double *rho, void *ctx)
{
    (void)t;
    (void)U;
    (void)rho;
    (void)ctx;
}

/* Writes the fixed condition over the (different) defaults. */
static void cond_fixed(double t, double *U, double *rho, void *ctx)
{
    (void)t;
    (void)ctx;
    *U = speed(5.099);
    *rho = RHO;
}

/* ---- recording ---- */

typedef struct rec {
    double x[(NOUT_LIN + 1) * NX];
    unsigned n;
} rec_t;

static rec_t r_fix, r_a, r_b, r_ref, r_h, r_h2;

static int record(double t, const double *x, void *ctx)
{
    rec_t *r = ctx;
    (void)t;
    if (r->n <= NOUT_LIN) {
        memcpy(r->x + (size_t)r->n * NX, x, NX * sizeof *x);
        ++r->n;
    }
    return 0;
}

static void test_defaults(void **state)
{
    aef_cvode_opts_t o;
    (void)state;
    memset(&o, 0xff, sizeof o);
    aef_cvode_opts_default(&o);
    assert_null(o.condition);
    assert_null(o.condition_ctx);
    assert_null(o.input);
}

/* The constant condition: the same build, the same arithmetic. */
static void test_constant_bit_for_bit(void **state)
{
    const double x0[NX] = {0.0, 0.03, 0.0, 0.0, 0.0, 0.0};
    aef_cvode_opts_t o;
    aef_cvode_stats_t s0 = {0, 0, 0, 0}, s1 = {0, 0, 0, 0}, s2 = {0, 0, 0, 0};
    (void)state;
    aef_test_section(&sec, 0.01);
    aef_cvode_opts_default(&o);
    r_fix.n = r_a.n = r_b.n = 0;
    assert_int_equal(aef_cvode_sim(&sec.model, speed(5.099), RHO, x0, T_LIN, &o, record,
                                   &r_fix, &s0),
                     AEF_OK);
    o.condition = cond_same;
    assert_int_equal(aef_cvode_sim(&sec.model, speed(5.099), RHO, x0, T_LIN, &o, record,
                                   &r_a, &s1),
                     AEF_OK);
    o.condition = cond_fixed;
    assert_int_equal(aef_cvode_sim(&sec.model, 1.0, 0.5, x0, T_LIN, &o, record, &r_b, &s2),
                     AEF_OK);
    print_message("fixed condition: %ld steps, %ld switches; with the callbacks %ld, %ld steps\n",
                  s0.steps, s0.roots, s1.steps, s2.steps);
    assert_true(s0.roots > 0); /* the freeplay is crossed: the roots are exercised */
    assert_int_equal(r_fix.n, NOUT_LIN);
    assert_int_equal(r_a.n, NOUT_LIN);
    assert_int_equal(r_b.n, NOUT_LIN);
    assert_memory_equal(&s0, &s1, sizeof s0);
    assert_memory_equal(&s0, &s2, sizeof s0);
    assert_memory_equal(r_fix.x, r_a.x, NOUT_LIN * NX * sizeof(double));
    assert_memory_equal(r_fix.x, r_b.x, NOUT_LIN * NX * sizeof(double));
}

/* ---- the independent reference: classical RK4 ---- */

typedef struct rk {
    aef_ssm_t ssm;
    double U, rho;  /* of the last build; U 0: none yet */
    cond_t *c;
} rk_t;

static rk_t rk;

static void rk_rhs(double t, const double *x, double *dx)
{
    double U = 0.0, rho = RHO;
    cond_at(t, &U, &rho, rk.c);
    if (U != rk.U || rho != rk.rho) {
        assert_int_equal(aef_ssm_build(&rk.ssm, &sec.model, U, rho), AEF_OK);
        rk.U = U;
        rk.rho = rho;
    }
    aef_ssm_rhs(&rk.ssm, x, NULL, dx, NULL);
}

/* From x0 over T_LIN in steps of DT_OUT / per, recording every DT_OUT. */
static void rk4_run(cond_t *c, const double *x0, unsigned per, rec_t *r)
{
    const double h = DT_OUT / per;
    double x[NX], k1[NX], k2[NX], k3[NX], k4[NX], y[NX];
    unsigned long k, steps = (unsigned long)NOUT_LIN * per;
    unsigned i;
    rk.c = c;
    rk.U = 0.0;
    memcpy(x, x0, sizeof x);
    r->n = 0;
    for (k = 0; k < steps; ++k) {
        const double t = (double)k * h;
        rk_rhs(t, x, k1);
        for (i = 0; i < NX; ++i) {
            y[i] = x[i] + 0.5 * h * k1[i];
        }
        rk_rhs(t + 0.5 * h, y, k2);
        for (i = 0; i < NX; ++i) {
            y[i] = x[i] + 0.5 * h * k2[i];
        }
        rk_rhs(t + 0.5 * h, y, k3);
        for (i = 0; i < NX; ++i) {
            y[i] = x[i] + h * k3[i];
        }
        rk_rhs(t + h, y, k4);
        for (i = 0; i < NX; ++i) {
            x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
        if ((k + 1) % per == 0) {
            record(t + h, x, r);
        }
    }
}

/* Largest |a - b| of state i over the run, and the largest |b| of it. */
static double max_diff(const rec_t *a, const rec_t *b, unsigned i, double *scale)
{
    double d = 0.0, s = 0.0;
    unsigned k;
    for (k = 0; k < NOUT_LIN; ++k) {
        d = fmax(d, fabs(a->x[k * NX + i] - b->x[k * NX + i]));
        s = fmax(s, fabs(b->x[k * NX + i]));
    }
    if (scale != NULL) {
        *scale = s;
    }
    return d;
}

static void check_linear(const char *what, cond_t *c)
{
    const double x0[NX] = {0.01, 0.03, 0.0, 0.0, 0.0, 0.0};
    aef_cvode_opts_t o;
    aef_cvode_stats_t st = {0, 0, 0, 0};
    unsigned i, k;
    aef_test_section(&sec, -1.0);
    /* the reference: steps of 0.2 and 0.1 ms, Richardson-extrapolated
     * (RK4's global error is C h^4 + O(h^5): (x_h/2 - x_h) / 15 estimates
     * the error of x_h/2, and the extrapolation removes it) */
    rk4_run(c, x0, 5, &r_h);
    rk4_run(c, x0, 10, &r_h2);
    r_ref.n = NOUT_LIN;
    for (k = 0; k < NOUT_LIN * NX; ++k) {
        r_ref.x[k] = r_h2.x[k] + (r_h2.x[k] - r_h.x[k]) / 15.0;
    }
    aef_cvode_opts_default(&o);
    o.condition = cond_at;
    o.condition_ctx = c;
    r_a.n = 0;
    c->lag = 0.0;
    assert_int_equal(aef_cvode_sim(&sec.model, 1.0, RHO, x0, T_LIN, &o, record, &r_a, &st),
                     AEF_OK);
    assert_int_equal(r_a.n, NOUT_LIN);
    /* the same condition one output interval late */
    r_b.n = 0;
    c->lag = DT_OUT;
    assert_int_equal(aef_cvode_sim(&sec.model, 1.0, RHO, x0, T_LIN, &o, record, &r_b, NULL),
                     AEF_OK);
    c->lag = 0.0;
    for (i = 0; i < NX; ++i) {
        double scale, est = max_diff(&r_h2, &r_h, i, &scale) / 15.0;
        double err = max_diff(&r_a, &r_ref, i, NULL), lagged = max_diff(&r_b, &r_ref, i, NULL);
        /* tolerance: the reference's error (at most the estimate of the
         * unextrapolated x_h/2's) plus CVODE's at rtol 1e-10: its local
         * control gives a global error of a few to 100 rtol over these ~20
         * pitch periods (measured: 2 to 16 rtol, printed) */
        double tol = est + 100.0 * o.rtol * scale;
        print_message("%s, state %u: |CVODE - RK4| %.2e (%.1f rtol of max %.2e), RK4 "
                      "estimate %.2e, tolerance %.2e; lagged by 1 ms %.2e\n",
                      what, i, err, err / (o.rtol * scale), scale, est, tol, lagged);
        assert_true(err <= tol);
        /* the check sees a condition at the wrong time */
        assert_true(lagged > 100.0 * tol);
    }
    print_message("%s: %ld CVODE steps\n", what, st.steps);
}

static void test_speed_ramp_linear(void **state)
{
    cond_t c = {3.0, 6.0, T_LIN, 0.0, 0.0};
    (void)state;
    check_linear("speed ramp U* 3 -> 6", &c);
}

static void test_speed_density_linear(void **state)
{
    cond_t c = {3.0, 6.0, T_LIN, 0.3, 0.0};
    (void)state;
    check_linear("speed ramp, rho 1.225 (1 + 0.3 sin pi t)", &c);
}

/* ---- a ramp through the freeplay limit cycles ---- */

#define LCO_T 5.0       /* s */
#define MAX_PEAKS 64

typedef struct peaks {
    double a0, a1;      /* the last two samples of alpha, rad */
    double t[MAX_PEAKS], a[MAX_PEAKS]; /* s, rad */
    unsigned n;
} peaks_t;

/* Maxima of alpha from the 1 ms samples (parabola through three). */
static int peak_out(double t, const double *x, void *ctx)
{
    peaks_t *p = ctx;
    const double a2 = x[1];
    if (p->a1 > p->a0 && p->a1 >= a2 && p->n < MAX_PEAKS) {
        double den = p->a0 - 2.0 * p->a1 + a2;
        double d = den != 0.0 ? 0.5 * (p->a0 - a2) / den : 0.0;
        p->a[p->n] = p->a1 - 0.25 * (p->a0 - a2) * d;
        p->t[p->n] = t - DT_OUT + d * DT_OUT;
        ++p->n;
    }
    p->a0 = p->a1;
    p->a1 = a2;
    return 0;
}

static peaks_t pk8, pk10;

static void test_ramp_through_lco(void **state)
{
    const double x0[NX] = {0.0, 0.03, 0.0, 0.0, 0.0, 0.0}, delta = 0.01;
    cond_t c = {4.0, 6.0, LCO_T, 0.0, 0.0};
    aef_cvode_opts_t o;
    aef_cvode_stats_t s8 = {0, 0, 0, 0}, s10 = {0, 0, 0, 0};
    double worst = 0.0;
    unsigned k;
    (void)state;
    aef_test_section(&sec, delta);
    aef_cvode_opts_default(&o);
    o.condition = cond_at;
    o.condition_ctx = &c;
    o.rtol = 1e-8;
    o.atol = 1e-10; /* 1e-2 rtol: the states are ~1e-2 (rad, m) and more */
    memset(&pk8, 0, sizeof pk8);
    assert_int_equal(aef_cvode_sim(&sec.model, 1.0, RHO, x0, LCO_T, &o, peak_out, &pk8, &s8),
                     AEF_OK);
    o.rtol = 1e-10;
    o.atol = 1e-12;
    memset(&pk10, 0, sizeof pk10);
    assert_int_equal(aef_cvode_sim(&sec.model, 1.0, RHO, x0, LCO_T, &o, peak_out, &pk10,
                                   &s10),
                     AEF_OK);
    print_message("ramp U* 4 -> 6 over %.0f s: %u peaks, %ld switches (rtol 1e-8: %u, %ld)\n",
                  LCO_T, pk10.n, s10.roots, pk8.n, s8.roots);
    /* the same cycles: every switch and every peak in both */
    assert_int_equal(s8.roots, s10.roots);
    assert_int_equal(pk8.n, pk10.n);
    assert_true(pk10.n >= 15); /* ~3.5 Hz over 5 s */
    for (k = 0; k < pk10.n; ++k) {
        double d = fabs(pk8.a[k] - pk10.a[k]);
        if (k % 3 == 0 || k + 1 == pk10.n) {
            print_message("  t %.3f s, U* %.3f: envelope %.6f half-gaps, rtol 1e-8 - 1e-10: "
                          "%.1e (%.0f rtol of it), peak time %.1e s\n",
                          pk10.t[k], 4.0 + 2.0 * pk10.t[k] / LCO_T, pk10.a[k] / delta,
                          (pk8.a[k] - pk10.a[k]) / delta, d / (1e-8 * pk10.a[k]),
                          pk8.t[k] - pk10.t[k]);
        }
        worst = fmax(worst, d / pk10.a[k]);
        /* what rtol 1e-8 explains: CVODE's global error on this switching
         * problem is 10 to 1000 rtol relative to the signal (its local
         * control restarts at each of ~70 switches; test_sim allows 1e4
         * rtol at 1e-12 over as many; measured here: up to ~40, printed),
         * and the 1e-10 run's own is 100 times less */
        assert_true(d <= 1e3 * 1e-8 * pk10.a[k]);
        /* peak times to the same (a period of 0.28 s: 1e3 rtol of it) */
        assert_true(fabs(pk8.t[k] - pk10.t[k]) <= 1e3 * 1e-8 * 0.28);
    }
    print_message("  largest envelope difference %.1f rtol (1e-8) of the envelope\n",
                  worst / 1e-8);
    /* the envelope follows the branch up: growing after the start's
     * transient (the first second), to over twice its value at U* 4.4 */
    for (k = 1; k < pk10.n; ++k) {
        if (pk10.t[k - 1] > 1.0) {
            assert_true(pk10.a[k] > pk10.a[k - 1]);
        }
    }
    assert_true(pk10.a[pk10.n - 1] > 2.0 * pk10.a[3]);
}

/* ---- conditions that cannot be built ---- */

typedef struct bad {
    double t_bad; /* s: from here on the condition is bad */
    double U_bad, rho_bad;
} bad_t;

static void cond_bad(double t, double *U, double *rho, void *ctx)
{
    const bad_t *b = ctx;
    *U = speed(4.0 + 0.1 * t);
    if (t >= b->t_bad) {
        *U = b->U_bad;
        *rho = b->rho_bad;
    }
}

static int count_out(double t, const double *x, void *ctx)
{
    (void)t;
    (void)x;
    ++*(unsigned *)ctx;
    return 0;
}

static void test_bad_condition(void **state)
{
    const double x0[NX] = {0.0, 0.03, 0.0, 0.0, 0.0, 0.0};
    static const struct {
        double t_bad, U, rho;
        aef_status_t st;
    } cases[] = {
        {0.5, 0.0, RHO, AEF_ERR_RANGE},       /* U <= 0 mid-run */
        {0.5, 100.0, -1.0, AEF_ERR_RANGE},    /* rho < 0 (the rebuilding path) */
        {0.5, (double)NAN, RHO, AEF_ERR_NONFINITE},   /* a speed change to NaN */
        {0.5, 100.0, HUGE_VAL, AEF_ERR_NONFINITE},
        {0.0, -5.0, RHO, AEF_ERR_RANGE},      /* bad from the start */
    };
    aef_cvode_opts_t o;
    unsigned i;
    (void)state;
    aef_test_section(&sec, 0.01);
    aef_cvode_opts_default(&o);
    o.condition = cond_bad;
    for (i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
        bad_t b;
        unsigned nout = 0;
        b.t_bad = cases[i].t_bad;
        b.U_bad = cases[i].U;
        b.rho_bad = cases[i].rho;
        o.condition_ctx = &b;
        assert_int_equal(aef_cvode_sim(&sec.model, 1.0, RHO, x0, 1.0, &o, count_out, &nout,
                                       NULL),
                         cases[i].st);
        /* stopped where the condition went bad, the outputs before it
         * standing: the failing step began within a step of t_bad, and the
         * steps here are ~1 ms (~1000 per second in the fixed run), so a few
         * outputs short at most; 10 leaves room */
        print_message("bad condition %u: status %d after %u outputs\n", i, (int)cases[i].st, nout);
        assert_true(nout <= (unsigned)(b.t_bad / DT_OUT + 0.5));
        assert_true(nout + 10 >= (unsigned)(b.t_bad / DT_OUT + 0.5));
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_defaults),
        cmocka_unit_test(test_constant_bit_for_bit),
        cmocka_unit_test(test_speed_ramp_linear),
        cmocka_unit_test(test_speed_density_linear),
        cmocka_unit_test(test_ramp_through_lco),
        cmocka_unit_test(test_bad_condition),
    };
    return cmocka_run_group_tests_name("cvode_sim", tests, NULL, NULL);
}
