/*
 * Tests of the windowed amplitude monitor (src/rt/monitor.c) against exact
 * answers: a sampled sinusoid's extremes (bounded by the sampling phase),
 * a ramp's (exact in binary fractions), window bookkeeping and errors.
 */
#include "aef_test.h"

#include <math.h>

#include "aefin/rt/monitor.h"

static const double pi = 3.14159265358979323846;

static void test_sinusoid(void **state)
{
    /* A sin(2 pi f t) + B sampled every h: the samples' extremes lie
     * within A (1 - cos(pi f h)) of the true ones (the nearest sample is
     * at most h/2 from a peak) */
    const double A = 1.7, B = -0.3, f = 37.0, h = 1e-4;
    const double slack = A * (1.0 - cos(pi * f * h));
    aef_monitor_t m;
    double amp = -1.0, bias = -1.0;
    unsigned k;
    (void)state;
    assert_int_equal(aef_monitor_init(&m, 0.05), AEF_OK);
    assert_int_equal(aef_monitor_amplitude(&m, &amp, &bias), AEF_ERR_RANGE);
    assert_true(amp == -1.0 && bias == -1.0); /* untouched */
    for (k = 0; k < 20000; ++k) {
        const double t = k * h;
        assert_int_equal(aef_monitor_update(&m, t, A * sin(2.0 * pi * f * t) + B), AEF_OK);
    }
    assert_int_equal(aef_monitor_amplitude(&m, &amp, &bias), AEF_OK);
    assert_true(m.windows == 39 || m.windows == 40); /* 2 s in 0.05 s windows */
    /* 1e-15: the rounding of sin() and of the sums, a few ulps of 1.7 */
    assert_true(amp <= A + 1e-15 && amp >= A - slack - 1e-15);
    assert_true(fabs(bias - B) <= slack + 1e-15);
    print_message("sinusoid: amplitude %.9f (exact %.3f, sampling bound %.2e), bias %.2e off\n",
                  amp, A, slack, bias - B);
}

static void test_ramp_and_gap(void **state)
{
    /* x = t sampled at 1/64 s in windows of 1/4 s (exact binary
     * fractions): the first window holds t = 0 .. 15/64 */
    aef_monitor_t m;
    double amp, bias;
    unsigned k;
    (void)state;
    assert_int_equal(aef_monitor_init(&m, 0.25), AEF_OK);
    for (k = 0; k <= 16; ++k) {
        assert_int_equal(aef_monitor_update(&m, k / 64.0, k / 64.0), AEF_OK);
    }
    assert_int_equal(aef_monitor_amplitude(&m, &amp, &bias), AEF_OK);
    assert_true(amp == 7.5 / 64.0 && bias == 7.5 / 64.0);
    assert_int_equal((int)m.windows, 1);
    /* a sample before the window being filled */
    assert_int_equal(aef_monitor_update(&m, 0.1, 0.0), AEF_ERR_RANGE);
    /* a gap of several windows: the one being filled (t = 16/64 alone)
     * closes with amplitude 0, the next starts at the new sample */
    assert_int_equal(aef_monitor_update(&m, 3.0, 5.0), AEF_OK);
    assert_int_equal(aef_monitor_amplitude(&m, &amp, NULL), AEF_OK);
    assert_true(amp == 0.0);
    assert_true(m.t_end == 3.25);
}

static void test_errors(void **state)
{
    aef_monitor_t m;
    (void)state;
    assert_int_equal(aef_monitor_init(NULL, 1.0), AEF_ERR_NULL);
    assert_int_equal(aef_monitor_init(&m, 0.0), AEF_ERR_RANGE);
    assert_int_equal(aef_monitor_init(&m, (double)NAN), AEF_ERR_RANGE);
    assert_int_equal(aef_monitor_init(&m, HUGE_VAL), AEF_ERR_RANGE);
    assert_int_equal(aef_monitor_init(&m, 0.1), AEF_OK);
    assert_int_equal(aef_monitor_update(&m, 0.0, (double)NAN), AEF_ERR_NONFINITE);
    assert_int_equal(aef_monitor_update(&m, HUGE_VAL, 1.0), AEF_ERR_NONFINITE);
    assert_int_equal(m.started, 0); /* nothing changed */
    assert_int_equal(aef_monitor_update(NULL, 0.0, 0.0), AEF_ERR_NULL);
    assert_int_equal(aef_monitor_amplitude(NULL, NULL, NULL), AEF_ERR_NULL);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_sinusoid),
        cmocka_unit_test(test_ramp_and_gap),
        cmocka_unit_test(test_errors),
    };
    return cmocka_run_group_tests_name("monitor", tests, NULL, NULL);
}
