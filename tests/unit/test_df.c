/*
 * Tests of the describing functions (src/rt/df.c).
 *
 * Every describing-function value is checked against a numerical Fourier
 * integration of the force over one period, computed here with adaptive
 * quadrature from this file's own force law, so no closed form is checked
 * against itself; the published 6-digit values of the issue are checked
 * too (to half a unit of their last digit).
 */
#include "aef_test.h"

#include <float.h>
#include <math.h>

#include "aefin/rt/df.h"

static const double pi = 3.14159265358979323846;

/* Quadrature tolerance: absolute 1e-13 on integrals of size O(1) gives
 * ratios good to ~1e-12; references are compared at 1e-10 relative (plus
 * 1e-12 absolute for values near zero), a margin of 100 over the
 * quadrature error. */
#define QUAD_TOL 1e-13
#define REF_RTOL 1e-10
#define REF_ATOL 1e-12

/* Published values are given to 6 digits after the point: half a unit. */
#define PUB6 5e-7

/* ---- independent reference: force law and Fourier integrals ---- */

typedef struct ref_case {
    double k, k_gap, delta, offset, preload;
    double a, b;
} ref_case_t;

static double ref_force(const ref_case_t *c, double x)
{
    double y = x - c->offset;
    if (y > c->delta) {
        return c->k_gap * c->delta + c->k * (y - c->delta) + c->preload;
    }
    if (y < -c->delta) {
        return -c->k_gap * c->delta + c->k * (y + c->delta) - c->preload;
    }
    return c->k_gap * y;
}

static double integrand_sin(double th, void *ctx)
{
    const ref_case_t *c = ctx;
    return ref_force(c, c->b + c->a * sin(th)) * sin(th);
}

static double integrand_mean(double th, void *ctx)
{
    const ref_case_t *c = ctx;
    return ref_force(c, c->b + c->a * sin(th));
}

/* K_A / k by quadrature */
static double ref_dynamic(ref_case_t c)
{
    return aef_test_quad(integrand_sin, &c, 0.0, 2.0 * pi, QUAD_TOL) /
           (pi * c.a * c.k);
}

/* mean force by quadrature */
static double ref_mean(ref_case_t c)
{
    return aef_test_quad(integrand_mean, &c, 0.0, 2.0 * pi, QUAD_TOL) /
           (2.0 * pi);
}

static aef_df_spring_t spring_of(const ref_case_t *c)
{
    aef_df_spring_t s;
    s.k = c->k;
    s.k_gap = c->k_gap;
    s.delta = c->delta;
    s.offset = c->offset;
    s.preload = c->preload;
    return s;
}

/* Check every output of aef_df_dual for one case against quadrature. */
static void check_dual_against_quadrature(ref_case_t c)
{
    aef_df_spring_t s = spring_of(&c);
    aef_df_result_t r;
    double mean = ref_mean(c);
    assert_int_equal(aef_df_dual(&s, c.a, c.b, &r), AEF_OK);
    aef_assert_close(r.dynamic_ratio, ref_dynamic(c), REF_RTOL, REF_ATOL);
    aef_assert_close(r.mean_force, mean, REF_RTOL, REF_ATOL * c.k);
    if (c.b != 0.0) {
        aef_assert_close(r.static_ratio, mean / (c.k * c.b), REF_RTOL,
                         REF_ATOL);
    }
}

/* ---- the paper's Eq. 12 ---- */

static void test_freeplay_published_values(void **state)
{
    static const double a_over_d[] = {1.2, 1.4142135623730951, 1.5, 2.0,
                                      3.0, 5.0, 10.0, 100.0};
    static const double published[] = {0.079605, 0.181690, 0.219102,
                                       0.391002, 0.583583, 0.747060,
                                       0.872889, 0.987268};
    size_t i;
    (void)state;
    for (i = 0; i < sizeof published / sizeof published[0]; ++i) {
        const double delta = 0.002; /* rad; the ratio depends on A/delta */
        ref_case_t c = {3.0e5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
        double r, d = 1.0 / a_over_d[i];
        c.delta = delta;
        c.a = a_over_d[i] * delta;
        assert_int_equal(aef_df_freeplay(c.a, delta, &r), AEF_OK);
        aef_assert_close(r, published[i], 0.0, PUB6);
        aef_assert_close(r, ref_dynamic(c), REF_RTOL, REF_ATOL);
        /* and the paper's own form, where it does not cancel (d < 0.9) */
        if (d < 0.9) {
            aef_assert_close(r, 1.0 - 2.0 / pi * (asin(d) + d * sqrt(1 - d * d)),
                             1e-14, 0.0);
        }
    }
}

static void test_freeplay_limits(void **state)
{
    double r, dr;
    (void)state;
    /* A = delta exactly, and below: no contact at all. */
    assert_int_equal(aef_df_freeplay(1.0, 1.0, &r), AEF_OK);
    assert_true(r == 0.0);
    assert_int_equal(aef_df_freeplay(0.3, 1.0, &r), AEF_OK);
    assert_true(r == 0.0);
    assert_int_equal(aef_df_freeplay(0.0, 1.0, &r), AEF_OK);
    assert_true(r == 0.0);
    /* delta = 0: a linear spring. */
    assert_int_equal(aef_df_freeplay(0.7, 0.0, &r), AEF_OK);
    assert_true(r == 1.0);
    assert_int_equal(aef_df_freeplay(0.0, 0.0, &r), AEF_OK);
    assert_true(r == 1.0);

    /* A just above delta: with t = acos(delta/A), the exact value is
     * (2t - sin 2t)/pi = (4/(3 pi)) t^3 (1 - t^2/5 + ...); for t ~ 1.4e-4
     * the truncated series is good to ~1e-16 relative. The naive formula
     * loses every digit here (1 - 0.99999...): the test is that ours
     * does not. */
    {
        double a = 1.0 + 1e-8, t = acos(1.0 / a);
        double series = 4.0 / (3.0 * pi) * t * t * t * (1.0 - t * t / 5.0);
        assert_int_equal(aef_df_freeplay(a, 1.0, &r), AEF_OK);
        /* The reference's own t = acos(1/a) is only good to ~eps/t^2
         * ~ 1e-8 relative (acos near 1), hence 1e-7; the naive formula
         * would be off by O(1). */
        aef_assert_close(r, series, 1e-7, 0.0);
    }
    {
        /* A/delta = 1.001, against quadrature (value ~4e-5). */
        ref_case_t c = {1.0, 0.0, 1.0, 0.0, 0.0, 1.001, 0.0};
        assert_int_equal(aef_df_freeplay(c.a, 1.0, &r), AEF_OK);
        aef_assert_close(r, ref_dynamic(c), 1e-7, 0.0);
        assert_true(r > 0.0);
    }
    /* A -> infinity: 1 - (4/pi) d + O(d^3), d = delta/A. */
    assert_int_equal(aef_df_freeplay(1e12, 1.0, &r), AEF_OK);
    aef_assert_close(r, 1.0 - 4.0 / pi * 1e-12, 1e-15, 0.0);
    assert_int_equal(aef_df_freeplay(DBL_MAX, 1.0, &r), AEF_OK);
    aef_assert_close(r, 1.0, 2.0 * DBL_EPSILON, 0.0); /* t = pi/2 to ulps */
    /* derivative is continuous (0) at A = delta and positive above */
    assert_int_equal(aef_df_freeplay_dA(1.0, 1.0, &dr), AEF_OK);
    assert_true(dr == 0.0);
    assert_int_equal(aef_df_freeplay_dA(2.0, 1.0, &dr), AEF_OK);
    assert_true(dr > 0.0);
}

static void test_freeplay_monotone(void **state)
{
    /* K_eq/k increases strictly with A above delta: the LCO-stability
     * argument of the flutter stage relies on it. */
    double prev = 0.0, r;
    int i;
    (void)state;
    for (i = 1; i <= 2000; ++i) {
        double a = 1.0 + 0.01 * i * i;
        assert_int_equal(aef_df_freeplay(a, 1.0, &r), AEF_OK);
        assert_true(r > prev);
        assert_true(r < 1.0);
        prev = r;
    }
}

static void test_freeplay_derivative(void **state)
{
    /* against a central difference of the function (step h = 1e-5 A:
     * truncation ~h^2 f''' ~ 1e-10, rounding ~ eps/h ~ 1e-11 relative) */
    static const double a_list[] = {1.05, 1.2, 1.5, 2.0, 3.0, 10.0, 100.0};
    size_t i;
    (void)state;
    for (i = 0; i < sizeof a_list / sizeof a_list[0]; ++i) {
        double a = a_list[i], h = 1e-5 * a, rp, rm, d, closed;
        assert_int_equal(aef_df_freeplay(a + h, 1.0, &rp), AEF_OK);
        assert_int_equal(aef_df_freeplay(a - h, 1.0, &rm), AEF_OK);
        assert_int_equal(aef_df_freeplay_dA(a, 1.0, &d), AEF_OK);
        aef_assert_close(d, (rp - rm) / (2.0 * h), 1e-7, 0.0);
        /* and the documented closed form 4 d sqrt(1-d^2)/(pi A) */
        closed = 4.0 / (pi * a) * (1.0 / a) * sqrt(1.0 - 1.0 / (a * a));
        aef_assert_close(d, closed, 1e-13, 0.0);
    }
}

/* ---- inverse ---- */

static void test_freeplay_inverse(void **state)
{
    static const double ratio[] = {0.1, 0.2, 0.5, 0.8, 0.9};
    static const double published[] = {1.2416, 1.4555, 2.4754, 6.3397,
                                       12.7193};
    size_t i;
    (void)state;
    for (i = 0; i < sizeof ratio / sizeof ratio[0]; ++i) {
        double x, back;
        assert_int_equal(aef_df_freeplay_inverse(ratio[i], &x), AEF_OK);
        aef_assert_close(x, published[i], 0.0, 5e-5); /* 4 decimals */
        assert_int_equal(aef_df_freeplay(x, 1.0, &back), AEF_OK);
        aef_assert_close(back, ratio[i], AEF_DF_INV_RTOL, 0.0);
    }
    /* round trip over the whole open interval, including its ends */
    for (i = 1; i < 1000; ++i) {
        double r = (double)i / 1000.0, x, back;
        assert_int_equal(aef_df_freeplay_inverse(r, &x), AEF_OK);
        assert_int_equal(aef_df_freeplay(x, 1.0, &back), AEF_OK);
        aef_assert_close(back, r, AEF_DF_INV_RTOL, 0.0);
    }
    {
        static const double ends[] = {1e-12, 1e-6, 1.0 - 1e-6, 1.0 - 1e-12};
        for (i = 0; i < 4; ++i) {
            double x, back, cond;
            assert_int_equal(aef_df_freeplay_inverse(ends[i], &x), AEF_OK);
            assert_int_equal(aef_df_freeplay(x, 1.0, &back), AEF_OK);
            /* Near ratio 0, Gamma ~ (4/(3 pi)) (2 (x - 1))^(3/2): merely
             * rounding x = A/delta to a double changes Gamma by the
             * condition number 1.5 x/(x - 1) times eps. That, not the
             * solver, bounds the round trip there. */
            cond = 1.5 * x / (x - 1.0);
            aef_assert_close(back, ends[i], AEF_DF_INV_RTOL + 2.0 * cond * DBL_EPSILON,
                             0.0);
        }
    }
}

static void test_spring_inverse(void **state)
{
    aef_df_spring_t s = {2.0e4, 5.0e3, 0.01, 0.0, 0.0};
    aef_df_spring_t hard = {2.0e4, 6.0e4, 0.01, 0.0, 0.0};
    double a, back;
    (void)state;
    assert_int_equal(aef_df_spring_inverse(&s, 0.6, &a), AEF_OK);
    assert_int_equal(aef_df_spring_ratio(&s, a, &back), AEF_OK);
    aef_assert_close(back, 0.6, AEF_DF_INV_RTOL, 0.0);
    /* hardening spring: ratio between 1 and k_gap/k = 3 */
    assert_int_equal(aef_df_spring_inverse(&hard, 2.0, &a), AEF_OK);
    assert_int_equal(aef_df_spring_ratio(&hard, a, &back), AEF_OK);
    aef_assert_close(back, 2.0, AEF_DF_INV_RTOL, 0.0);
    /* outside the interval, or a spring outside the family */
    assert_int_equal(aef_df_spring_inverse(&s, 0.2, &a), AEF_ERR_RANGE);
    assert_int_equal(aef_df_spring_inverse(&s, 1.0, &a), AEF_ERR_RANGE);
    s.preload = 1.0;
    assert_int_equal(aef_df_spring_inverse(&s, 0.6, &a), AEF_ERR_RANGE);
}

/* ---- dual input: bias plus amplitude ---- */

static void test_dual_published_values(void **state)
{
    static const double ab[][4] = {
        /* A, B, dynamic, static (delta = 1) */
        {1.0, 0.5, 0.195501, 0.217996},
        {2.0, 0.5, 0.414666, 0.661231},
        {2.0, 1.5, 0.657481, 0.604413},
        {3.0, 2.0, 0.708209, 0.754245},
    };
    size_t i;
    (void)state;
    for (i = 0; i < sizeof ab / sizeof ab[0]; ++i) {
        ref_case_t c = {1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0};
        aef_df_spring_t s;
        aef_df_result_t r;
        c.a = ab[i][0];
        c.b = ab[i][1];
        s = spring_of(&c);
        assert_int_equal(aef_df_dual(&s, c.a, c.b, &r), AEF_OK);
        aef_assert_close(r.dynamic_ratio, ab[i][2], 0.0, PUB6);
        aef_assert_close(r.static_ratio, ab[i][3], 0.0, PUB6);
        check_dual_against_quadrature(c);
        /* the bias is symmetric: -B gives the same ratios, opposite mean */
        {
            aef_df_result_t m;
            assert_int_equal(aef_df_dual(&s, c.a, -c.b, &m), AEF_OK);
            aef_assert_close(m.dynamic_ratio, r.dynamic_ratio, 1e-14, 0.0);
            aef_assert_close(m.mean_force, -r.mean_force, 1e-14, 0.0);
        }
    }
}

static void test_dual_reduces_to_single(void **state)
{
    aef_df_spring_t s = {1.0, 0.0, 1.0, 0.0, 0.0};
    double a;
    (void)state;
    for (a = 0.5; a < 20.0; a *= 1.3) {
        aef_df_result_t r;
        double single, dsingle, mean_p, mean_m, h = 1e-6;
        assert_int_equal(aef_df_dual(&s, a, 0.0, &r), AEF_OK);
        assert_int_equal(aef_df_freeplay(a, 1.0, &single), AEF_OK);
        aef_assert_close(r.dynamic_ratio, single, 1e-14, 1e-16);
        aef_assert_close(r.mean_force, 0.0, 0.0, 1e-16);
        if (a > 1.0) {
            assert_int_equal(aef_df_freeplay_dA(a, 1.0, &dsingle), AEF_OK);
            aef_assert_close(r.ddynamic_dA, dsingle, 1e-13, 0.0);
            /* B = 0: static ratio is the incremental one, checked against a
             * central difference of the mean force in B, and against its
             * closed form 1 - (2/pi) asin(delta/A). */
            {
                aef_df_result_t p, m;
                assert_int_equal(aef_df_dual(&s, a, h, &p), AEF_OK);
                assert_int_equal(aef_df_dual(&s, a, -h, &m), AEF_OK);
                mean_p = p.mean_force;
                mean_m = m.mean_force;
                aef_assert_close(r.static_ratio, (mean_p - mean_m) / (2 * h),
                                 1e-8, 1e-10);
                aef_assert_close(r.static_ratio, 1.0 - 2.0 / pi * asin(1.0 / a),
                                 1e-13, 1e-15);
            }
        }
    }
}

static void test_dual_derivative_fd(void **state)
{
    /* ddynamic_dA against a central difference, for freeplay with bias,
     * bilinear, and preload springs (all away from a singular touch). */
    static const ref_case_t cases[] = {
        {1.0, 0.0, 1.0, 0.0, 0.0, 2.0, 0.5},
        {1.0, 0.0, 1.0, 0.3, 0.0, 2.5, -0.4},
        {5.0, 1.5, 0.2, 0.0, 0.0, 0.7, 0.1},
        {5.0, 0.0, 0.2, 0.0, 0.3, 0.9, 0.05},
        {5.0, 2.0, 0.0, 0.0, 0.3, 0.9, 0.05},
    };
    size_t i;
    (void)state;
    for (i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
        aef_df_spring_t s = spring_of(&cases[i]);
        aef_df_result_t r, p, m;
        double a = cases[i].a, b = cases[i].b, h = 1e-5 * a;
        assert_int_equal(aef_df_dual(&s, a, b, &r), AEF_OK);
        assert_int_equal(aef_df_dual(&s, a + h, b, &p), AEF_OK);
        assert_int_equal(aef_df_dual(&s, a - h, b, &m), AEF_OK);
        aef_assert_close(r.ddynamic_dA,
                         (p.dynamic_ratio - m.dynamic_ratio) / (2 * h), 1e-6,
                         1e-9);
    }
}

/* ---- other springs, against quadrature and classic closed forms ---- */

static void test_bilinear(void **state)
{
    /* bilinear = k_gap/k + (1 - k_gap/k) Gamma(A/delta) (Breitbach 1977),
     * and against quadrature */
    aef_df_spring_t s = {4.0e3, 1.0e3, 0.05, 0.0, 0.0};
    double a;
    (void)state;
    for (a = 0.01; a < 2.0; a *= 1.7) {
        ref_case_t c = {4.0e3, 1.0e3, 0.05, 0.0, 0.0, 0.0, 0.0};
        double r, g;
        c.a = a;
        assert_int_equal(aef_df_spring_ratio(&s, a, &r), AEF_OK);
        assert_int_equal(aef_df_freeplay(a, 0.05, &g), AEF_OK);
        aef_assert_close(r, 0.25 + 0.75 * g, 1e-14, 1e-15);
        aef_assert_close(r, ref_dynamic(c), REF_RTOL, REF_ATOL);
    }
}

static void test_preload_and_offset(void **state)
{
    /* preloaded spring, no gap: f = k x + p sgn(x); classic DF
     * k + 4 p/(pi A) (linear part plus an ideal relay). */
    aef_df_spring_t pre = {10.0, 0.0, 0.0, 0.0, 2.0};
    static const ref_case_t quad_cases[] = {
        {10.0, 0.0, 0.0, 0.0, 2.0, 0.3, 0.0},
        {10.0, 0.0, 0.1, 0.0, 2.0, 0.3, 0.05},   /* gap + preload + bias */
        {10.0, 0.0, 0.1, 0.04, 0.0, 0.3, 0.0},   /* offset gap */
        {10.0, 0.0, 0.1, 0.04, 0.0, 0.3, -0.12}, /* offset gap and bias */
        {10.0, 3.0, 0.1, -0.02, 1.0, 0.25, 0.2}, /* everything at once */
        {10.0, 0.0, 0.1, 0.0, 0.0, 0.4, 0.35},   /* bias past one side */
        {10.0, 0.0, 0.1, 0.0, 0.0, 0.05, 0.3},   /* always in contact */
        {10.0, 0.0, 0.1, 0.0, 0.0, 0.05, 0.02},  /* never in contact */
    };
    double a;
    size_t i;
    (void)state;
    for (a = 0.1; a < 10.0; a *= 2.0) {
        double r;
        assert_int_equal(aef_df_spring_ratio(&pre, a, &r), AEF_OK);
        aef_assert_close(r, 1.0 + 4.0 * 2.0 / (pi * a * 10.0), 1e-14, 0.0);
    }
    for (i = 0; i < sizeof quad_cases / sizeof quad_cases[0]; ++i) {
        check_dual_against_quadrature(quad_cases[i]);
    }
    /* always in contact: linear, static = (B - delta)/B */
    {
        aef_df_result_t r;
        aef_df_spring_t s = spring_of(&quad_cases[6]);
        assert_int_equal(aef_df_dual(&s, 0.05, 0.3, &r), AEF_OK);
        aef_assert_close(r.dynamic_ratio, 1.0, 1e-15, 0.0);
        aef_assert_close(r.static_ratio, (0.3 - 0.1) / 0.3, 1e-14, 0.0);
        assert_true(r.ddynamic_dA == 0.0);
    }
}

static void test_zero_amplitude(void **state)
{
    aef_df_spring_t s = {10.0, 2.0, 0.1, 0.0, 0.0};
    aef_df_result_t r;
    (void)state;
    assert_int_equal(aef_df_dual(&s, 0.0, 0.05, &r), AEF_OK);
    aef_assert_close(r.dynamic_ratio, 0.2, 1e-15, 0.0);
    aef_assert_close(r.mean_force, 0.1, 1e-15, 0.0);
    assert_int_equal(aef_df_dual(&s, 0.0, 0.3, &r), AEF_OK);
    aef_assert_close(r.dynamic_ratio, 1.0, 1e-15, 0.0);
    aef_assert_close(r.mean_force, 0.2 + 10.0 * 0.2, 1e-15, 0.0);
    s.preload = 1.0;
    s.delta = 0.0;
    assert_int_equal(aef_df_dual(&s, 0.0, 0.0, &r), AEF_ERR_SINGULAR);
    /* touching a preload step exactly: unbounded derivative */
    s.delta = 0.1;
    assert_int_equal(aef_df_dual(&s, 0.1, 0.0, &r), AEF_ERR_SINGULAR);
}

static void test_force_law(void **state)
{
    aef_df_spring_t s = {100.0, 10.0, 0.5, 0.2, 3.0};
    double f;
    (void)state;
    assert_int_equal(aef_df_force(&s, 0.2, &f), AEF_OK);
    assert_true(f == 0.0);
    assert_int_equal(aef_df_force(&s, 0.6, &f), AEF_OK);
    aef_assert_close(f, 10.0 * 0.4, 1e-15, 0.0);
    assert_int_equal(aef_df_force(&s, 1.7, &f), AEF_OK);
    aef_assert_close(f, 10.0 * 0.5 + 100.0 * 1.0 + 3.0, 1e-15, 0.0);
    assert_int_equal(aef_df_force(&s, -1.3, &f), AEF_OK);
    aef_assert_close(f, -10.0 * 0.5 + 100.0 * -1.0 - 3.0, 1e-15, 0.0);
}

/* ---- untrusted inputs ---- */

static void test_bad_inputs(void **state)
{
    const double nan = (double)NAN, inf = (double)INFINITY;
    aef_df_spring_t s = {1.0, 0.0, 1.0, 0.0, 0.0};
    aef_df_result_t r = {-7.0, -7.0, -7.0, -7.0};
    double out = -7.0;
    (void)state;
    assert_int_equal(aef_df_freeplay(nan, 1.0, &out), AEF_ERR_NONFINITE);
    assert_int_equal(aef_df_freeplay(1.0, inf, &out), AEF_ERR_NONFINITE);
    assert_int_equal(aef_df_freeplay(inf, 1.0, &out), AEF_ERR_NONFINITE);
    assert_int_equal(aef_df_freeplay(-1.0, 1.0, &out), AEF_ERR_RANGE);
    assert_int_equal(aef_df_freeplay(1.0, -1.0, &out), AEF_ERR_RANGE);
    assert_int_equal(aef_df_freeplay(1.0, 1.0, NULL), AEF_ERR_NULL);
    assert_int_equal(aef_df_freeplay_dA(0.0, 1.0, &out), AEF_ERR_RANGE);
    assert_int_equal(aef_df_freeplay_dA(nan, 1.0, &out), AEF_ERR_NONFINITE);
    assert_int_equal(aef_df_freeplay_inverse(nan, &out), AEF_ERR_NONFINITE);
    assert_int_equal(aef_df_freeplay_inverse(0.0, &out), AEF_ERR_RANGE);
    assert_int_equal(aef_df_freeplay_inverse(1.0, &out), AEF_ERR_RANGE);
    assert_int_equal(aef_df_freeplay_inverse(-0.5, &out), AEF_ERR_RANGE);
    assert_int_equal(aef_df_freeplay_inverse(0.5, NULL), AEF_ERR_NULL);
    assert_true(out == -7.0); /* untouched by every failing call */

    assert_int_equal(aef_df_dual(&s, nan, 0.0, &r), AEF_ERR_NONFINITE);
    assert_int_equal(aef_df_dual(&s, 1.0, -inf, &r), AEF_ERR_NONFINITE);
    assert_int_equal(aef_df_dual(&s, -1.0, 0.0, &r), AEF_ERR_RANGE);
    assert_int_equal(aef_df_dual(NULL, 1.0, 0.0, &r), AEF_ERR_NULL);
    assert_int_equal(aef_df_dual(&s, 1.0, 0.0, NULL), AEF_ERR_NULL);
    assert_int_equal(aef_df_force(&s, nan, &out), AEF_ERR_NONFINITE);
    s.k = 0.0; /* a zero stiffness is not a spring */
    assert_int_equal(aef_df_dual(&s, 1.0, 0.0, &r), AEF_ERR_RANGE);
    assert_int_equal(aef_df_spring_check(&s), AEF_ERR_RANGE);
    s.k = -1.0;
    assert_int_equal(aef_df_spring_check(&s), AEF_ERR_RANGE);
    s.k = nan;
    assert_int_equal(aef_df_spring_check(&s), AEF_ERR_NONFINITE);
    s.k = 1.0;
    s.delta = -0.1;
    assert_int_equal(aef_df_spring_check(&s), AEF_ERR_RANGE);
    s.delta = 0.1;
    s.preload = -1.0;
    assert_int_equal(aef_df_spring_check(&s), AEF_ERR_RANGE);
    s.preload = 0.0;
    s.offset = inf;
    assert_int_equal(aef_df_spring_check(&s), AEF_ERR_NONFINITE);
    s.offset = 0.0;
    s.k_gap = -1.0;
    assert_int_equal(aef_df_spring_ratio(&s, 1.0, &out), AEF_ERR_RANGE);
    assert_true(r.dynamic_ratio == -7.0 && r.static_ratio == -7.0 &&
                r.mean_force == -7.0 && r.ddynamic_dA == -7.0);
    assert_true(out == -7.0);
}

/* Extreme but legal inputs give finite numbers, never NaN. */
static void test_no_nan_on_extremes(void **state)
{
    static const double vals[] = {0.0, 5e-324, 1e-300, 1e-8, 1.0, 1e8,
                                  1e300, 1.7976931348623157e308};
    size_t i, j, m;
    (void)state;
    for (i = 0; i < 8; ++i) {
        for (j = 0; j < 8; ++j) {
            for (m = 0; m < 8; ++m) {
                aef_df_spring_t s = {1.0, 0.0, 0.0, 0.0, 0.0};
                aef_df_result_t r;
                aef_status_t st;
                s.delta = vals[j];
                st = aef_df_dual(&s, vals[i], vals[m] - vals[j], &r);
                if (st == AEF_OK) {
                    assert_true(isfinite(r.dynamic_ratio));
                    assert_true(r.dynamic_ratio >= 0.0 &&
                                r.dynamic_ratio <= 1.0 + 1e-15);
                    assert_true(!isnan(r.static_ratio));
                    assert_true(!isnan(r.ddynamic_dA));
                } else {
                    assert_true(st < 0);
                }
            }
        }
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_freeplay_published_values),
        cmocka_unit_test(test_freeplay_limits),
        cmocka_unit_test(test_freeplay_monotone),
        cmocka_unit_test(test_freeplay_derivative),
        cmocka_unit_test(test_freeplay_inverse),
        cmocka_unit_test(test_spring_inverse),
        cmocka_unit_test(test_dual_published_values),
        cmocka_unit_test(test_dual_reduces_to_single),
        cmocka_unit_test(test_dual_derivative_fd),
        cmocka_unit_test(test_bilinear),
        cmocka_unit_test(test_preload_and_offset),
        cmocka_unit_test(test_zero_amplitude),
        cmocka_unit_test(test_force_law),
        cmocka_unit_test(test_bad_inputs),
        cmocka_unit_test(test_no_nan_on_extremes),
    };
    return cmocka_run_group_tests_name("df", tests, NULL, NULL);
}
