/*
 * Round trip of the actuator identification (src/actuator/fit.c): sweep
 * tests simulated from known parameters (no freeplay, small sensor
 * noise), their H1 dynamic stiffness, and the bounded least-squares fit
 * from a start 30 % off. With the gears known (reductions, inertias, mesh)
 * and the load links' static support stiffness KL (measured statically),
 * the motor, the transmission and the load links' inertia and damping are
 * identifiable: each within the 2 %, and the dynamic stiffness
 * within 1 % over 5-500 Hz. With KL and the mesh stiffness unknown too the
 * data cannot separate them from the transmission and the motor (the
 * springs act in series and the load links' own resonance lies above the
 * band): the fit says so, and still matches the stiffness.
 */
#include "aef_test.h"

#include <complex.h>
#include <math.h>
#include <stdlib.h>

#include "aefin/actuator/actuator_fit.h"
#include "aefin/actuator/h1.h"
#include "aefin/actuator/sweep.h"
#include "train_case.h"

static const double pi = 3.14159265358979323846;

static aef_h1_t measured(void)
{
    const aef_drive_train_t p = aef_test_train(0.0);
    /* two tests of the paper's kind, 0.1 % rms noise on both sensors */
    const aef_sweep_spec_t s[2] = {{5.0, 500.0, 10.0, 0, 23.0 * 9.80665, 0.1, 2048.0, 0.2, 5e-6, 1},
                                   {5.0, 500.0, 10.0, 0, 42.0 * 9.80665, 0.1, 2048.0, 0.4, 1e-5, 2}};
    aef_h1_t h = {0};
    unsigned t;
    assert_int_equal(aef_h1_init(&h, 2048.0, aef_h1_default_nseg(2048.0, 10.0), 0.5), AEF_OK);
    for (t = 0; t < 2; ++t) {
        aef_sweep_record_t r;
        double *tq;
        size_t i;
        assert_int_equal(aef_sweep_run(&p, &s[t], &r), AEF_OK);
        tq = malloc(r.n * sizeof *tq);
        assert_non_null(tq);
        for (i = 0; i < r.n; ++i) {
            tq[i] = r.force[i] * s[t].arm;
        }
        assert_int_equal(aef_h1_add(&h, tq, r.angle, r.n), AEF_OK);
        free(tq);
        aef_sweep_record_free(&r);
    }
    return h;
}

/* Fit the unknowns (field numbers) from 30 % off; returns the worst
 * relative error of the fitted dynamic stiffness over 5-500 Hz and the
 * fit in *fit. */
static double fit_from(const aef_h1_t *h, const unsigned *unknowns, unsigned nu,
                       aef_actuator_fit_t *fit)
{
    const aef_drive_train_t p = aef_test_train(0.0);
    double lo[AEF_DT_NPARAM], hi[AEF_DT_NPARAM], f[160], coh[160], worst_k = 0.0;
    double complex K[160];
    aef_drive_train_t start = p;
    unsigned j, mask = 0, m = 0;
    /* 160 log-spaced bins over 5-500 Hz */
    for (j = 0; j < 160; ++j) {
        const double fj = 5.0 * pow(100.0, j / 159.0);
        const size_t k = (size_t)(fj * (double)h->nseg / h->fs + 0.5);
        aef_h1_at(h, k, &f[m], &K[m], &coh[m]);
        ++m;
    }
    for (j = 0; j < AEF_DT_NPARAM; ++j) {
        lo[j] = 1e-3 * aef_dt_param(&p, j);
        hi[j] = 1e3 * aef_dt_param(&p, j);
    }
    for (j = 0; j < nu; ++j) {
        const unsigned i = unknowns[j];
        mask |= 1u << i;
        aef_dt_param_set(&start, i, aef_dt_param(&p, i) * (j % 2 ? 1.3 : 0.7));
    }
    assert_int_equal(aef_actuator_fit(&start, mask, lo, hi, m, f, K, coh, fit), AEF_OK);
    print_message("fit: rms %.2e after %u iterations from %u starts\n", fit->rms,
                  fit->iterations, fit->starts);
    for (j = 0; j < fit->nfree; ++j) {
        const unsigned i = fit->index[j];
        const double got = aef_dt_param(&fit->p, i), want = aef_dt_param(&p, i);
        print_message("  %-3s %.5g (true %.5g, %+.2f %%), std error %.2g %%%s\n",
                      aef_dt_param_name(i), got, want, 100.0 * (got / want - 1.0),
                      100.0 * fit->rel_se[j], fit->identifiable[j] ? "" : "  not identifiable");
    }
    for (j = 0; j < 100; ++j) {
        const double fj = 5.0 * pow(100.0, j / 99.0);
        double complex a, b;
        assert_int_equal(aef_drive_train_stiffness(&fit->p, 2.0 * pi * fj, fit->p.k, &a),
                         AEF_OK);
        assert_int_equal(aef_drive_train_stiffness(&p, 2.0 * pi * fj, p.k, &b), AEF_OK);
        worst_k = fmax(worst_k, cabs(a / b - 1.0));
    }
    print_message("fitted vs true dynamic stiffness, 5-500 Hz: worst %.2e\n", worst_k);
    return worst_k;
}

static void test_round_trip(void **state)
{
    /* the motor, the transmission and the load links' JL, CL */
    static const unsigned unknowns[6] = {0, 1, 2, 9, 11, 12};
    const aef_drive_train_t p = aef_test_train(0.0);
    aef_h1_t h = measured();
    aef_actuator_fit_t fit;
    unsigned j;
    (void)state;
    assert_true(fit_from(&h, unknowns, 6, &fit) < 0.01);
    for (j = 0; j < fit.nfree; ++j) {
        const unsigned i = fit.index[j];
        assert_true(fit.identifiable[j]);
        aef_assert_close(aef_dt_param(&fit.p, i), aef_dt_param(&p, i), 0.02, 0.0);
    }
    aef_h1_free(&h);
}

static void test_unidentifiable_flagged(void **state)
{
    /* the mesh stiffness too: in series with the transmission and the
     * motor, it is not fixed by the data, and the fit says so */
    static const unsigned unknowns[8] = {0, 1, 2, 5, 9, 11, 12, 13};
    aef_h1_t h = measured();
    aef_actuator_fit_t fit;
    unsigned j, flagged = 0;
    (void)state;
    assert_true(fit_from(&h, unknowns, 8, &fit) < 0.01);
    for (j = 0; j < fit.nfree; ++j) {
        if (fit.index[j] == 5) {
            assert_false(fit.identifiable[j]);
        }
        flagged += !fit.identifiable[j];
    }
    assert_true(flagged >= 1);
    aef_h1_free(&h);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_round_trip),
        cmocka_unit_test(test_unidentifiable_flagged),
    };
    return cmocka_run_group_tests_name("actuator_fit", tests, NULL, NULL);
}
