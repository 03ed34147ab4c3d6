/*
 * Tests of the sweep simulation and H1 identification (src/actuator/
 * sweep.c, h1.c): the H1 dynamic stiffness of a simulated linear drive
 * train against its analytic frequency response (aefin/actuator/drive_train.h),
 * the coherence there, and the freeplay's signature: lower forces see a
 * softer actuator.
 */
#include "aef_test.h"

#include <complex.h>
#include <math.h>
#include <stdlib.h>

#include "aefin/actuator/h1.h"
#include "train_case.h"
#include "aefin/actuator/sweep.h"

static const double pi = 3.14159265358979323846;
static const double kgf = 9.80665;

/* Run a sweep and add it to h (h initialised here when ntests is 0). */
static void sweep_into(const aef_drive_train_t *p, const aef_sweep_spec_t *s, aef_h1_t *h)
{
    aef_sweep_record_t r;
    double *tq;
    size_t i;
    assert_int_equal(aef_sweep_run(p, s, &r), AEF_OK);
    tq = malloc(r.n * sizeof *tq);
    assert_non_null(tq);
    for (i = 0; i < r.n; ++i) {
        tq[i] = r.force[i] * s->arm;
    }
    if (h->ntests == 0 && h->stt == NULL) {
        assert_int_equal(aef_h1_init(h, s->fs, aef_h1_default_nseg(s->fs, s->duration), 0.5), AEF_OK);
    }
    assert_int_equal(aef_h1_add(h, tq, r.angle, r.n), AEF_OK);
    free(tq);
    aef_sweep_record_free(&r);
}

/* The worst H1 error against the analytic response over the swept band
 * where the coherence exceeds 0.99 (linear train, no noise). */
static void h1_against_analytic(int log_sweep)
{
    /* the 0.5 % and 0.5 degree where the coherence exceeds 0.99,
     * and the coherence 1 to 1e-3 there */
    const aef_drive_train_t p = aef_test_train(0.0);
    const aef_sweep_spec_t s = {5.0, 500.0, 10.0, log_sweep, 23.0 * kgf, 0.1, 2048.0, 0.0, 0.0, 1};
    aef_h1_t h = {0};
    double wm = 0.0, wp = 0.0, wc = 0.0;
    size_t k, used = 0;
    sweep_into(&p, &s, &h);
    for (k = 1; k < h.nf; ++k) {
        double f, coh;
        double complex K, Ka;
        aef_h1_at(&h, k, &f, &K, &coh);
        if (f < s.f0 || f > s.f1 || coh <= 0.99) {
            continue;
        }
        assert_int_equal(aef_drive_train_stiffness(&p, 2.0 * pi * f, p.k, &Ka), AEF_OK);
        wm = fmax(wm, fabs(cabs(K) / cabs(Ka) - 1.0));
        wp = fmax(wp, fabs(carg(K / Ka)) * 180.0 / pi);
        wc = fmax(wc, 1.0 - coh);
        ++used;
    }
    print_message("%s sweep: H1 vs analytic over %zu bins in 5-500 Hz (segments %zu): worst "
                  "%.2e in magnitude, %.3f deg, coherence >= 1 - %.1e\n",
                  log_sweep ? "log" : "linear", used, h.nseg, wm, wp, wc);
    assert_true(used > 0.95 * (495.0 * (double)h.nseg / s.fs));
    assert_true(wm < 5e-3);
    assert_true(wp < 0.5);
    assert_true(wc < 1e-3);
    aef_h1_free(&h);
}

static void test_linear_h1_is_the_frequency_response(void **state)
{
    (void)state;
    h1_against_analytic(0);
    h1_against_analytic(1);
}

static void test_freeplay_softer_at_low_force(void **state)
{
    /* the paper's 14, 23 and 42 kgf: with freeplay the mean stiffness over
     * 10-40 Hz (below the train's zero) grows with the force, and stays
     * under the linear train's */
    static const double forces[3] = {14.0, 23.0, 42.0};
    const aef_drive_train_t p = aef_test_train(5e-4);
    double mean[3], lin = 0.0;
    unsigned t;
    (void)state;
    for (t = 0; t < 3; ++t) {
        const aef_sweep_spec_t s = {5.0, 250.0, 5.0, 0, forces[t] * kgf, 0.1, 2048.0, 0.0, 0.0,
                                    t + 1};
        aef_h1_t h = {0};
        size_t k, cnt = 0;
        sweep_into(&p, &s, &h);
        mean[t] = 0.0;
        lin = 0.0;
        for (k = 1; k < h.nf; ++k) {
            double f, coh;
            double complex K, Ka;
            aef_h1_at(&h, k, &f, &K, &coh);
            if (f >= 10.0 && f <= 40.0) {
                assert_int_equal(aef_drive_train_stiffness(&p, 2.0 * pi * f, p.k, &Ka), AEF_OK);
                mean[t] += cabs(K);
                lin += cabs(Ka);
                ++cnt;
            }
        }
        mean[t] /= (double)cnt;
        lin /= (double)cnt;
        aef_h1_free(&h);
    }
    print_message("freeplay: mean |K| over 10-40 Hz at 14, 23, 42 kgf: %.0f %.0f %.0f N m/rad "
                  "(linear train %.0f)\n",
                  mean[0], mean[1], mean[2], lin);
    assert_true(mean[0] < mean[1] && mean[1] < mean[2] && mean[2] < lin);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_linear_h1_is_the_frequency_response),
        cmocka_unit_test(test_freeplay_softer_at_low_force),
    };
    return cmocka_run_group_tests_name("h1", tests, NULL, NULL);
}
