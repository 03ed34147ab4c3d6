/*
 * Tests of the limit-cycle and flutter-margin watch (src/rt/lco_watch.c):
 * - signals of known amplitude, growth and frequency: the classes, the
 *   growth per cycle and the frequency against their exact values;
 * - the describing-function branch's prediction on a branch written for
 *   the test (stable and unstable segments): interpolated amplitude and
 *   frequency, the ratio, and DIVERGING against GROWING;
 * - the alarms' thresholds and hysteresis, stuck and missing sensors;
 * - the typical section's freeplay limit cycle from the integrator against
 *   its published amplitude and frequency (Lee, Price & Wong's case at U*
 *   5.099: 4.5530 half-gaps, omega / omega_alpha 0.4432; tests/unit/
 *   test_sim.c).
 */
#include "aef_test.h"

#include <math.h>
#include <string.h>

#include "aefin/rt/lco_watch.h"
#include "aefin/rt/sim.h"
#include "section_case.h"

static const double pi = 3.14159265358979323846;
static aef_section_t sec;
static aef_watch_t w;
static aef_sim_t sim;

/* A branch for the test: amplitudes 1.2 to 8 half-gaps; U / U_f falls
 * from 0.9 to 0.75 between 1.2 and 1.6 (unstable), then rises to 0.97 at
 * 8 (stable); f / f_f from 0.6 to 0.95. */
static const double br_amp[5] = {1.2, 1.6, 3.0, 5.0, 8.0};
static const double br_spd[5] = {0.90, 0.75, 0.85, 0.92, 0.97};
static const double br_frq[5] = {0.60, 0.65, 0.80, 0.90, 0.95};

static void section_with_branch(void)
{
    aef_test_section(&sec, 0.01);
    sec.model.n_lco = 5;
    sec.model.lco_amp = br_amp;
    sec.model.lco_speed = br_spd;
    sec.model.lco_freq = br_frq;
    assert_int_equal(aef_model_seal(&sec.model), AEF_OK);
}

/* Feed s(t) = a0 exp(g f t) sin(2 pi f t) half-gaps (growth g per cycle)
 * at h for t in [t0, t1); y: the accelerometer (output 0) at acc m/s^2
 * amplitude, in phase; the others 0. Returns the time reached. */
static double feed(double t0, double t1, double h, double a0, double g, double f, double acc)
{
    double t = t0, y[3] = {0.0, 0.0, 0.0};
    for (; t < t1; t += h) {
        const double s = a0 * exp(g * f * t) * sin(2.0 * pi * f * t);
        y[0] = acc * sin(2.0 * pi * f * t) + 1e-9 * t; /* never exactly repeated */
        y[1] = 0.1 * s * 0.01 + 1e-12 * t;
        assert_int_equal(aef_watch_update(&w, t, s * 0.01, y), AEF_OK);
    }
    return t;
}

/* Steady, decaying, growing and diverging cycles of 10 Hz sampled at 2
 * kHz: the growth per cycle is the mean of exact log-ratios of sampled
 * peaks (each low by at most A (1 - cos(pi f h)) = 1.2e-4 A); the
 * frequency from interpolated crossings (error O((f h)^2) = 2.5e-5). */
static void test_classes(void **state)
{
    double t;
    (void)state;
    section_with_branch();
    assert_int_equal(aef_watch_init(&w, &sec.model, 0, NULL), AEF_OK);
    assert_int_equal(aef_watch_set_condition(&w, 100.0, 120.0, 8.0), AEF_OK); /* sigma 0.833 */
    t = feed(0.0, 0.5, 5e-4, 4.0, 0.0, 10.0, 20.0); /* 4 cycles: no class yet */
    assert_int_equal(w.motion, AEF_WATCH_QUIET);
    t = feed(t, 1.0, 5e-4, 4.0, 0.0, 10.0, 20.0);
    print_message("steady: %s, amplitude %.5f, %.6f Hz, growth %.2e, accel %.5f g\n",
                  aef_watch_class_name(w.motion), w.amplitude, w.frequency, w.growth, w.acc_g[0]);
    assert_int_equal(w.motion, AEF_WATCH_LCO);
    aef_assert_close(w.amplitude, 4.0, 2e-4, 0.0);
    aef_assert_close(w.frequency, 10.0, 1e-4, 0.0);
    aef_assert_close(w.growth, 0.0, 0.0, 1e-4);
    aef_assert_close(w.acc_g[0], 20.0 / 9.80665, 2e-4, 0.0);
    assert_true(w.acc_g[1] == 0.0); /* not an accelerometer */
    assert_true(w.alarms & AEF_ALARM_LCO);
    /* the branch at sigma 0.833: the stable segment 1.6..3 gives 2.767
     * half-gaps (f 0.775 f_f); the unstable 1.2..1.6 one (0.9 to 0.75)
     * spans it too, and is not a prediction */
    aef_assert_close(w.predicted, 1.6 + (100.0 / 120.0 - 0.75) / 0.10 * 1.4, 1e-12, 0.0);
    aef_assert_close(w.pred_freq, 8.0 * (0.65 + (100.0 / 120.0 - 0.75) / 0.10 * 0.15), 1e-12, 0.0);
    aef_assert_close(w.ratio, 4.0 / (1.6 + (100.0 / 120.0 - 0.75) / 0.10 * 1.4), 2e-4, 0.0);
    aef_assert_close(w.margin, 20.0, 1e-12, 0.0);
    /* decaying: 0.1 per cycle, judged from the 6th cycle (0.7 s) on */
    assert_int_equal(aef_watch_init(&w, &sec.model, 0, NULL), AEF_OK);
    assert_int_equal(aef_watch_set_condition(&w, 100.0, 120.0, 8.0), AEF_OK);
    (void)feed(0.0, 1.0, 5e-4, 6.0, -0.1, 10.0, 20.0);
    print_message("decaying: %s, growth %.5f\n", aef_watch_class_name(w.motion), w.growth);
    assert_int_equal(w.motion, AEF_WATCH_DECAYING);
    aef_assert_close(w.growth, -0.1, 0.0, 1e-3);
    assert_false(w.alarms & AEF_ALARM_LCO);
    /* growing at 0.1 per cycle below the flutter speed: growing, past the
     * stable cycle predicted (2.77 half-gaps) too: it cannot diverge */
    assert_int_equal(aef_watch_init(&w, &sec.model, 0, NULL), AEF_OK);
    assert_int_equal(aef_watch_set_condition(&w, 100.0, 120.0, 8.0), AEF_OK);
    t = feed(0.0, 1.0, 5e-4, 1.2, 0.1, 10.0, 20.0);
    print_message("growing: %s at %.3f, growth %.5f\n", aef_watch_class_name(w.motion),
                  w.amplitude, w.growth);
    assert_int_equal(w.motion, AEF_WATCH_GROWING);
    aef_assert_close(w.growth, 0.1, 0.0, 1e-3);
    assert_true(w.alarms & AEF_ALARM_LCO);
    t = feed(t, 1.5, 5e-4, 1.2, 0.1, 10.0, 20.0);
    assert_true(w.amplitude > 2.8);
    assert_int_equal(w.motion, AEF_WATCH_GROWING);
    assert_false(w.alarms & AEF_ALARM_DIVERGING);
    /* above the flutter speed, no stable branch point above: diverging */
    assert_int_equal(aef_watch_init(&w, &sec.model, 0, NULL), AEF_OK);
    assert_int_equal(aef_watch_set_condition(&w, 130.0, 120.0, 8.0), AEF_OK);
    (void)feed(0.0, 1.0, 5e-4, 1.2, 0.1, 10.0, 20.0);
    assert_int_equal(w.motion, AEF_WATCH_DIVERGING);
    assert_true(w.alarms & AEF_ALARM_DIVERGING);
    assert_true(isnan(w.predicted)); /* no branch point at sigma 1.08 */
    /* inside the gap: quiet; and a motion that stops is quiet after t_quiet */
    assert_int_equal(aef_watch_init(&w, &sec.model, 0, NULL), AEF_OK);
    t = feed(0.0, 1.0, 5e-4, 0.5, 0.0, 10.0, 1.0);
    assert_int_equal(w.motion, AEF_WATCH_QUIET);
    t = feed(t, 2.0, 5e-4, 4.0, 0.0, 10.0, 1.0);
    assert_int_equal(w.motion, AEF_WATCH_LCO);
    t = feed(t, 3.5, 5e-4, 0.0, 0.0, 10.0, 0.0);
    assert_int_equal(w.motion, AEF_WATCH_QUIET);
    assert_false(w.alarms & AEF_ALARM_LCO);
}

/* The alarms: amplitude 5 +- 0.5 half-gaps, acceleration 3 +- 0.5 g,
 * margin 10 + 5 m/s. */
static void test_alarms(void **state)
{
    aef_watch_params_t p;
    double t, y[3] = {1.0, 0.0, 0.0};
    unsigned k;
    (void)state;
    section_with_branch();
    aef_watch_params_default(&p);
    p.amp_limit = 5.0;
    p.amp_hyst = 0.5;
    p.acc_limit = 3.0;
    p.acc_hyst = 0.5;
    p.margin_limit = 10.0;
    p.margin_hyst = 5.0;
    assert_int_equal(aef_watch_init(&w, &sec.model, 0, &p), AEF_OK);
    assert_int_equal(aef_watch_set_condition(&w, 100.0, 120.0, 8.0), AEF_OK);
    assert_false(w.alarms & AEF_ALARM_MARGIN);
    assert_int_equal(aef_watch_set_condition(&w, 111.0, 120.0, 8.0), AEF_OK);
    assert_true(w.alarms & AEF_ALARM_MARGIN); /* 9 < 10 */
    assert_int_equal(aef_watch_set_condition(&w, 108.0, 120.0, 8.0), AEF_OK);
    assert_true(w.alarms & AEF_ALARM_MARGIN); /* 12: inside the hysteresis */
    assert_int_equal(aef_watch_set_condition(&w, 104.0, 120.0, 8.0), AEF_OK);
    assert_false(w.alarms & AEF_ALARM_MARGIN); /* 16 > 15 */
    /* the prediction against the amplitude limit: at 0.95 U_f the branch's
     * stable cycle is 5.0 + 3 (0.95 - 0.92) / 0.05 = 6.8 half-gaps, past 5;
     * at 0.9, 4.43, under 5 - 0.5; above U_f with no branch point, past */
    assert_int_equal(aef_watch_set_condition(&w, 114.0, 120.0, 8.0), AEF_OK);
    aef_assert_close(w.predicted, 6.8, 1e-12, 0.0);
    assert_true(w.alarms & AEF_ALARM_PREDICTED);
    assert_int_equal(aef_watch_set_condition(&w, 108.0, 120.0, 8.0), AEF_OK);
    assert_false(w.alarms & AEF_ALARM_PREDICTED);
    assert_int_equal(aef_watch_set_condition(&w, 130.0, 120.0, 8.0), AEF_OK);
    assert_true(w.alarms & AEF_ALARM_PREDICTED);
    assert_int_equal(aef_watch_set_condition(&w, 104.0, 120.0, 8.0), AEF_OK);
    assert_false(w.alarms & AEF_ALARM_PREDICTED);
    t = feed(0.0, 1.0, 5e-4, 5.2, 0.0, 10.0, 3.2 * 9.80665);
    assert_true(w.alarms & AEF_ALARM_AMPLITUDE);
    assert_true(w.alarms & AEF_ALARM_ACCEL);
    t = feed(t, 2.0, 5e-4, 4.7, 0.0, 10.0, 2.7 * 9.80665); /* inside both hystereses */
    assert_true(w.alarms & AEF_ALARM_AMPLITUDE);
    assert_true(w.alarms & AEF_ALARM_ACCEL);
    t = feed(t, 3.0, 5e-4, 4.4, 0.0, 10.0, 2.4 * 9.80665);
    assert_false(w.alarms & AEF_ALARM_AMPLITUDE);
    assert_false(w.alarms & AEF_ALARM_ACCEL);
    /* the accelerometer stuck at 1 m/s^2 for 200 samples (the encoder,
     * output 1, still moving): a fault; then NaN; then working again */
    for (k = 0; k < 199; ++k) {
        t += 5e-4;
        y[1] = 1e-6 * k;
        assert_int_equal(aef_watch_update(&w, t, 0.0, y), AEF_OK);
    }
    assert_false(w.alarms & AEF_ALARM_FAULT);
    t += 5e-4;
    y[1] = 1.0;
    assert_int_equal(aef_watch_update(&w, t, 0.0, y), AEF_OK);
    assert_true(w.alarms & AEF_ALARM_FAULT);
    assert_int_equal(w.faults, 1u);
    y[0] = (double)NAN;
    for (k = 0; k < 300; ++k) {
        t += 5e-4;
        y[1] = 1e-6 * k;
        assert_int_equal(aef_watch_update(&w, t, 0.0, y), AEF_OK);
    }
    assert_int_equal(w.faults, 1u);
    y[0] = 0.5;
    y[1] = 0.5;
    t += 5e-4;
    assert_int_equal(aef_watch_update(&w, t, 0.0, y), AEF_OK);
    y[0] = 0.6;
    y[1] = 0.6;
    t += 5e-4;
    assert_int_equal(aef_watch_update(&w, t, 0.0, y), AEF_OK);
    assert_int_equal(w.faults, 0u);
    assert_false(w.alarms & AEF_ALARM_FAULT);
}

/* The section's freeplay limit cycle, started on it and flown 100 s at h
 * = 2 ms: the watch's class, amplitude and frequency against the
 * published cycle. The amplitude is a sampled peak, low by at most A (1 -
 * cos(pi f h)) = 6e-5 A at 3.53 Hz, and the reference holds to 2e-3 in
 * test_sim.c: 2e-3 here; the frequency from interpolated crossings, 2e-3
 * likewise. */
static void test_section_lco(void **state)
{
    double x0[6] = {0.0, 0.045, 0.0, 0.0, 0.0, 0.0};
    unsigned k;
    (void)state;
    aef_test_section(&sec, 0.01);
    assert_int_equal(aef_watch_init(&w, &sec.model, 0, NULL), AEF_OK);
    assert_int_equal(aef_sim_init(&sim, &sec.model, 5.099 * 25.0, 1.225, 2e-3), AEF_OK);
    assert_int_equal(aef_sim_set_state(&sim, x0, 0.0), AEF_OK);
    for (k = 0; k < 50000u; ++k) {
        double eps;
        assert_int_equal(aef_sim_step(&sim, NULL), AEF_OK);
        assert_int_equal(aef_sim_joint(&sim, 0, &eps), AEF_OK);
        assert_int_equal(aef_watch_update(&w, sim.t, eps, NULL), AEF_OK);
    }
    print_message("section at U* 5.099: %s, %.5f half-gaps, omega / omega_alpha %.5f, growth "
                  "%.1e per cycle, %lu cycles\n",
                  aef_watch_class_name(w.motion), w.amplitude, 2.0 * pi * w.frequency / 50.0,
                  w.growth, w.cycles);
    assert_int_equal(w.motion, AEF_WATCH_LCO);
    aef_assert_close(w.amplitude, 4.5530, 2e-3, 0.0);
    aef_assert_close(2.0 * pi * w.frequency / 50.0, 0.4432, 2e-3, 0.0);
}

static void test_bad_arguments(void **state)
{
    aef_watch_params_t p;
    (void)state;
    aef_test_section(&sec, 0.01);
    assert_int_equal(aef_watch_init(NULL, &sec.model, 0, NULL), AEF_ERR_NULL);
    assert_int_equal(aef_watch_init(&w, NULL, 0, NULL), AEF_ERR_NULL);
    assert_int_equal(aef_watch_init(&w, &sec.model, 1, NULL), AEF_ERR_RANGE);
    aef_watch_params_default(&p);
    p.n_cycles = 2;
    assert_int_equal(aef_watch_init(&w, &sec.model, 0, &p), AEF_ERR_RANGE);
    aef_watch_params_default(&p);
    p.band = 0.0;
    assert_int_equal(aef_watch_init(&w, &sec.model, 0, &p), AEF_ERR_RANGE);
    aef_watch_params_default(&p);
    p.amp_limit = (double)NAN;
    assert_int_equal(aef_watch_init(&w, &sec.model, 0, &p), AEF_ERR_RANGE);
    assert_int_equal(aef_watch_init(&w, &sec.model, 0, NULL), AEF_OK);
    assert_int_equal(aef_watch_set_condition(&w, 0.0, 100.0, 5.0), AEF_ERR_RANGE);
    assert_int_equal(aef_watch_set_condition(&w, 50.0, -1.0, 5.0), AEF_ERR_RANGE);
    assert_int_equal(aef_watch_set_condition(&w, 50.0, 100.0, 0.0), AEF_ERR_RANGE);
    assert_int_equal(aef_watch_set_condition(&w, 50.0, (double)NAN, 0.0), AEF_OK);
    assert_true(isnan(w.margin));
    assert_int_equal(aef_watch_set_condition(NULL, 50.0, 100.0, 5.0), AEF_ERR_NULL);
    assert_int_equal(aef_watch_update(&w, 0.0, (double)NAN, NULL), AEF_ERR_NONFINITE);
    assert_int_equal(aef_watch_update(&w, 0.0, 0.0, NULL), AEF_OK);
    assert_int_equal(aef_watch_update(&w, 0.0, 0.0, NULL), AEF_ERR_RANGE);
    assert_int_equal(aef_watch_update(NULL, 1.0, 0.0, NULL), AEF_ERR_NULL);
    assert_string_equal(aef_watch_class_name(AEF_WATCH_LCO), "lco");
    assert_string_equal(aef_watch_class_name((aef_watch_class_t)9), "?");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_classes),
        cmocka_unit_test(test_alarms),
        cmocka_unit_test(test_section_lco),
        cmocka_unit_test(test_bad_arguments),
    };
    return cmocka_run_group_tests_name("lco_watch", tests, NULL, NULL);
}
