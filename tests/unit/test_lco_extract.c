/*
 * Classification of time responses (src/sim/lco_extract.c) on signals
 * whose answer is known by construction: a biased limit cycle with a third
 * harmonic, a period-2 cycle, decaying and growing oscillations, a
 * two-frequency quasi-periodic signal and the Lorenz system's chaos.
 */
#include "aef_test.h"

#include <math.h>
#include <stdlib.h>

#include "aefin/sim/lco_extract.h"

#define PI 3.14159265358979323846

enum { N = 40000 };
static double y[N];

static void test_limit_cycle(void **state)
{
    /* 0.3 + 2 sin(w t) + 0.2 sin(3 w t), f = 7.3 Hz, 1 kHz for 40 s */
    const double f = 7.3, w = 2.0 * PI * f, dt = 1e-3;
    aef_extract_opts_t o;
    aef_extract_t r;
    double pc[512];
    size_t np, i;
    (void)state;
    for (i = 0; i < N; ++i) {
        const double t = (double)i * dt;
        y[i] = 0.3 + 2.0 * sin(w * t) + 0.2 * sin(3.0 * w * t);
    }
    aef_extract_opts_default(&o);
    assert_int_equal(aef_lco_extract(y, N, dt, &o, &r, pc, 512, &np), AEF_OK);
    print_message("LCO: %s, period %u, %u cycles, amplitude %.6f, bias %.6f, f %.6f Hz, h3 %.5f\n",
                  aef_motion_name(r.motion), r.period_count, r.cycles, r.amplitude, r.bias,
                  r.frequency, r.harmonics[2]);
    assert_int_equal(r.motion, AEF_MOTION_LCO);
    assert_int_equal(r.period_count, 1);
    /* the extremes of 2 sin x + 0.2 sin 3x: at sin x = +-1 exactly? no:
     * d/dx = 2 cos x + 0.6 cos 3x = 0 -> cos x = 0 -> +-(2 - 0.2) = +-1.8;
     * sampling at 1 kHz places them within (w dt)^2 / 2 * 1.8 */
    aef_assert_close(r.amplitude, 1.8, 0.0, 2e-3);
    aef_assert_close(r.bias, 0.3, 0.0, 2e-3);
    aef_assert_close(r.frequency, f, 1e-6, 0.0);
    aef_assert_close(r.harmonics[2], 0.1, 1e-3, 0.0); /* 0.2 / 2 */
    assert_true(r.harmonics[1] < 1e-3 && r.harmonics[3] < 1e-3);
    assert_true(np == r.cycles && fabs(pc[0] - 2.1) < 0.01);
}

static void test_period_two(void **state)
{
    /* sin(w t) scaled by 1.3 and 0.7 on alternate cycles (continuous: the
     * scale changes where sin is zero) */
    const double w = 2.0 * PI * 5.0, dt = 1e-3;
    aef_extract_opts_t o;
    aef_extract_t r;
    size_t i;
    (void)state;
    for (i = 0; i < N; ++i) {
        const double t = (double)i * dt;
        const long cycle = (long)floor(w * t / (2.0 * PI));
        y[i] = sin(w * t) * (cycle % 2 == 0 ? 1.3 : 0.7);
    }
    aef_extract_opts_default(&o);
    assert_int_equal(aef_lco_extract(y, N, dt, &o, &r, NULL, 0, NULL), AEF_OK);
    assert_int_equal(r.motion, AEF_MOTION_LCO);
    assert_int_equal(r.period_count, 2);
}

static void test_decay_growth(void **state)
{
    const double w = 2.0 * PI * 3.0, dt = 1e-3;
    aef_extract_opts_t o;
    aef_extract_t r;
    size_t i;
    (void)state;
    aef_extract_opts_default(&o);
    for (i = 0; i < N; ++i) {
        const double t = (double)i * dt;
        y[i] = exp(-0.05 * t) * sin(w * t);
    }
    assert_int_equal(aef_lco_extract(y, N, dt, &o, &r, NULL, 0, NULL), AEF_OK);
    assert_int_equal(r.motion, AEF_MOTION_DECAYING);
    /* the decay per cycle: 0.05 / 3 Hz */
    aef_assert_close(r.growth, -0.05 / 3.0, 1e-3, 0.0);
    for (i = 0; i < N; ++i) {
        const double t = (double)i * dt;
        y[i] = exp(0.02 * t) * sin(w * t);
    }
    assert_int_equal(aef_lco_extract(y, N, dt, &o, &r, NULL, 0, NULL), AEF_OK);
    assert_int_equal(r.motion, AEF_MOTION_DIVERGING);
    y[N - 1] = 1e7; /* beyond the bound */
    assert_int_equal(aef_lco_extract(y, N, dt, &o, &r, NULL, 0, NULL), AEF_OK);
    assert_int_equal(r.motion, AEF_MOTION_DIVERGING);
    for (i = 0; i < N; ++i) {
        y[i] = 1e-8 * sin(w * (double)i * dt);
    }
    assert_int_equal(aef_lco_extract(y, N, dt, &o, &r, NULL, 0, NULL), AEF_OK);
    assert_int_equal(r.motion, AEF_MOTION_DECAYING); /* below the floor */
}

static void test_quasi_and_chaos(void **state)
{
    /* two incommensurate frequencies: quasi-periodic; the Lorenz system's
     * x (sigma 10, rho 28, beta 8/3, RK4 at 1 ms, sampled at 10 ms):
     * chaotic */
    aef_extract_opts_t o;
    aef_extract_t r;
    double s[3] = {1.0, 1.0, 1.0};
    const double h = 1e-3;
    size_t i;
    unsigned k;
    (void)state;
    aef_extract_opts_default(&o);
    for (i = 0; i < N; ++i) {
        const double t = (double)i * 1e-3;
        y[i] = sin(2.0 * PI * 5.0 * t) + 0.6 * sin(2.0 * PI * 5.0 * sqrt(2.0) * t);
    }
    assert_int_equal(aef_lco_extract(y, N, 1e-3, &o, &r, NULL, 0, NULL), AEF_OK);
    print_message("two tones: %s\n", aef_motion_name(r.motion));
    assert_int_equal(r.motion, AEF_MOTION_QUASI_PERIODIC);
    for (i = 0; i < N; ++i) {
        for (k = 0; k < 10; ++k) {
            double k1[3], k2[3], k3[3], k4[3], t[3];
            unsigned d;
#define LZ(o_, in_)                                                          \
    o_[0] = 10.0 * (in_[1] - in_[0]);                                        \
    o_[1] = in_[0] * (28.0 - in_[2]) - in_[1];                               \
    o_[2] = in_[0] * in_[1] - 8.0 / 3.0 * in_[2]
            LZ(k1, s);
            for (d = 0; d < 3; ++d) {
                t[d] = s[d] + 0.5 * h * k1[d];
            }
            LZ(k2, t);
            for (d = 0; d < 3; ++d) {
                t[d] = s[d] + 0.5 * h * k2[d];
            }
            LZ(k3, t);
            for (d = 0; d < 3; ++d) {
                t[d] = s[d] + h * k3[d];
            }
            LZ(k4, t);
#undef LZ
            for (d = 0; d < 3; ++d) {
                s[d] += h / 6.0 * (k1[d] + 2.0 * k2[d] + 2.0 * k3[d] + k4[d]);
            }
        }
        y[i] = s[0];
    }
    assert_int_equal(aef_lco_extract(y, N, 1e-2, &o, &r, NULL, 0, NULL), AEF_OK);
    print_message("Lorenz: %s (%u cycles)\n", aef_motion_name(r.motion), r.cycles);
    assert_int_equal(r.motion, AEF_MOTION_CHAOTIC);
}

static void test_errors(void **state)
{
    aef_extract_opts_t o;
    aef_extract_t r;
    size_t i;
    (void)state;
    aef_extract_opts_default(&o);
    for (i = 0; i < 100; ++i) {
        y[i] = sin(0.01 * (double)i);
    }
    assert_int_equal(aef_lco_extract(y, 100, 1e-3, &o, &r, NULL, 0, NULL), AEF_OK);
    assert_int_equal(r.motion, AEF_MOTION_UNSETTLED); /* not one whole cycle */
    assert_int_equal(aef_lco_extract(y, 8, 1e-3, &o, &r, NULL, 0, NULL), AEF_ERR_RANGE);
    o.transient = 0.95;
    assert_int_equal(aef_lco_extract(y, 100, 1e-3, &o, &r, NULL, 0, NULL), AEF_ERR_RANGE);
    aef_extract_opts_default(&o);
    y[50] = (double)NAN;
    assert_int_equal(aef_lco_extract(y, 100, 1e-3, &o, &r, NULL, 0, NULL), AEF_ERR_NONFINITE);
    assert_int_equal(r.motion, AEF_MOTION_DIVERGING);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_limit_cycle),
        cmocka_unit_test(test_period_two),
        cmocka_unit_test(test_decay_growth),
        cmocka_unit_test(test_quasi_and_chaos),
        cmocka_unit_test(test_errors),
    };
    return cmocka_run_group_tests_name("lco_extract", tests, NULL, NULL);
}
