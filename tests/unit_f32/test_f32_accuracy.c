/*
 * The float runtime (libaefin_rt_f32.a, -DAEF_REAL_FLOAT) against the
 * double one, on the cases of tests/gen/accuracy.h: the typical section
 * with pitch freeplay at U* = 5.099 and the bundled fin's root-spring and
 * actuator tables in their limit cycles, each from the double build's
 * start. The double build's figures come from the double runtime: the
 * build-time reference of tests/gen/gen_accuracy_ref.c (its path the
 * program's argument), measured by the same code (accuracy.c) as here.
 *
 * Checks: the limit cycle's amplitude and frequency within 0.5 % of the
 * double build's (the requirement); the double reference of the
 * section within 0.2 % of the published cycle (test_sim's requirement:
 * the reference is the published cycle). Prints how the float trajectory
 * departs from the double one with time: at each checkpoint, the largest
 * difference of the joint's deflection over about one cycle, relative to
 * the double cycle's amplitude, and the phase drift (the float run's
 * upward zero crossing nearest to the double's first one at or after the
 * checkpoint, later by that many degrees of the cycle); beside them the
 * same for the double runtime on the table rounded to float (the
 * reference's NAME/rounded: what the table's rounding does alone) and
 * from the start rounded to float (NAME/start: how much the dynamics
 * themselves amplify a perturbation of float's size).
 *
 * Also: the float C table of the section equals its float blob (the
 * second argument), as test_model checks the double ones.
 *
 * Built in the float type only: it links no offline code (libaefin.a holds
 * the double runtime's names too), only the float runtime, the float tables
 * and the test support's closeness check.
 */
#include "aef_test.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "accuracy.h"
#include "real_tables.h"

#ifndef AEF_REAL_FLOAT
#error "test_f32_accuracy is the float runtime's test: build it with -DAEF_REAL_FLOAT"
#endif

/* The requirement: the float build's LCO amplitude and frequency
 * within 0.5 % of the double build's. */
#define F32_RTOL 5e-3
/* test_sim.c's requirement on the double runtime against the published
 * section LCO (an 8th-order integrator with exact events). */
#define PUB_RTOL 2e-3

static FILE *ref;
static const char *blob_path;
static aef_sim_t sim;
/* double; double on the table rounded to float, and from the start
 * rounded to float; float */
static acc_result_t dbl, rnd, rst, flt;

static void test_float_build(void **state)
{
    (void)state;
    assert_int_equal(sizeof(aef_real_t), 4);
    assert_int_equal(AEF_REAL_ID, 4u);
    print_message("real %s, sizeof(aef_sim_t) %lu B\n", AEF_REAL_NAME,
                  (unsigned long)sizeof(aef_sim_t));
}

/* The float C table of the section equals the float blob written with it
 * (gen_tables.c), viewed by the float runtime: same crc, same sections. */
static void test_float_table(void **state)
{
    FILE *fp = fopen(blob_path, "rb");
    unsigned char *file;
    size_t len;
    aef_model_t view;
    unsigned sec;
    (void)state;
    assert_non_null(fp);
    fseek(fp, 0, SEEK_END);
    len = (size_t)ftell(fp);
    fseek(fp, 0, SEEK_SET);
    file = malloc(len); /* no declared type: readable as float (model.h) */
    assert_non_null(file);
    assert_int_equal(fread(file, 1, len, fp), len);
    fclose(fp);
    assert_int_equal(aef_model_check(&aef_table_section_fp_f32), AEF_OK);
    assert_int_equal(aef_model_from_blob(file, len, &view), AEF_OK);
    assert_int_equal(view.crc, aef_table_section_fp_f32.crc);
    for (sec = 0; sec < AEF_BLOB_NSECTIONS; ++sec) {
        const size_t n = aef_model_section_count(&view, (aef_blob_section_t)sec);
        assert_int_equal(n, aef_model_section_count(&aef_table_section_fp_f32,
                                                    (aef_blob_section_t)sec));
        if (n > 0) {
            assert_memory_equal(
                aef_model_section(&view, (aef_blob_section_t)sec),
                aef_model_section(&aef_table_section_fp_f32, (aef_blob_section_t)sec),
                n * sizeof(aef_real_t));
        }
    }
    free(file);
}

static void test_case(void **state)
{
    const acc_case_t *c = &acc_cases[*(const unsigned *)*state];
    char key[80];
    unsigned i;
    assert_non_null(ref);
    assert_int_equal(acc_read(ref, c->name, &dbl), 0);
    snprintf(key, sizeof key, "%s/rounded", c->name);
    assert_int_equal(acc_read(ref, key, &rnd), 0);
    snprintf(key, sizeof key, "%s/start", c->name);
    assert_int_equal(acc_read(ref, key, &rst), 0);
    flt.nx = dbl.nx;
    memcpy(flt.x0, dbl.x0, sizeof flt.x0);
    assert_int_equal(acc_run(&sim, c, &flt), AEF_OK);
    acc_compare(&dbl, &flt);
    print_message("%s: nx %u at %g m/s, %g kg/m^3, h %g s, from %g half-gaps; window %g s "
                  "after %g s\n",
                  c->name, flt.nx, c->U, c->rho, c->h, ACC_START_HALF_GAPS, c->t_window,
                  c->t_settle);
    print_message("%s: amplitude double %.7f, float %.7f half-gaps (%+.2e; the table's "
                  "rounding alone %+.2e)\n",
                  c->name, dbl.amp, flt.amp, flt.amp / dbl.amp - 1.0, rnd.amp / dbl.amp - 1.0);
    print_message("%s: frequency double %.7f, float %.7f Hz (%+.2e; the table's rounding alone "
                  "%+.2e)\n",
                  c->name, dbl.freq, flt.freq, flt.freq / dbl.freq - 1.0,
                  rnd.freq / dbl.freq - 1.0);
    print_message("%s: steps with a switch: double %lu, float %lu of %lu\n", c->name,
                  dbl.slow_steps, flt.slow_steps, flt.steps);
    if (c->pub_amp > 0.0) {
        print_message("%s: published %.4f half-gaps at %.5f Hz: double %+.2e, %+.2e; float "
                      "%+.2e, %+.2e\n",
                      c->name, c->pub_amp, c->pub_freq, dbl.amp / c->pub_amp - 1.0,
                      dbl.freq / c->pub_freq - 1.0, flt.amp / c->pub_amp - 1.0,
                      flt.freq / c->pub_freq - 1.0);
        aef_assert_close(dbl.amp, c->pub_amp, PUB_RTOL, 0.0);
        aef_assert_close(dbl.freq, c->pub_freq, PUB_RTOL, 0.0);
    }
    print_message("%s: float - double with time: the joint's deflection (largest difference "
                  "over about a cycle / the amplitude) and the phase drift (deg, wrapped to "
                  "+-180); in brackets the double runtime on the table rounded to float, and "
                  "from the start rounded to float\n",
                  c->name);
    for (i = 0; i < flt.ncheck; ++i) {
        print_message("%s: t %7.2f s (%6.1f cycles): deflection %.2e (%.2e, %.2e), phase "
                      "%+8.4f (%+8.4f, %+8.4f)%s\n",
                      c->name, dbl.t_check[i], dbl.t_check[i] * dbl.freq, flt.dev[i],
                      rnd.dev[i], rst.dev[i], flt.drift[i], rnd.drift[i], rst.drift[i],
                      flt.dev[i] > 0.5 ? ": parted" : "");
    }
    aef_assert_close(flt.amp, dbl.amp, F32_RTOL, 0.0);
    aef_assert_close(flt.freq, dbl.freq, F32_RTOL, 0.0);
}

int main(int argc, char **argv)
{
    static unsigned index[8]; /* the cases' indices: each test's state */
    struct CMUnitTest tests[2 + 8];
    unsigned i, n = 0;
    int rc;
    if (argc != 3) {
        fprintf(stderr, "usage: test_f32_accuracy REFERENCE BLOB (gen_accuracy_ref's file, "
                        "section_fp_f32.blob)\n");
        return 2;
    }
    blob_path = argv[2];
    ref = fopen(argv[1], "r");
    if (ref == NULL) {
        fprintf(stderr, "test_f32_accuracy: cannot read %s\n", argv[1]);
    }
    tests[n++] = (struct CMUnitTest)cmocka_unit_test(test_float_build);
    tests[n++] = (struct CMUnitTest)cmocka_unit_test(test_float_table);
    for (i = 0; i < acc_ncases && i < sizeof index / sizeof index[0]; ++i) {
        const struct CMUnitTest t = {acc_cases[i].name, test_case, NULL, NULL, &index[i]};
        index[i] = i;
        tests[n++] = t;
    }
    rc = _cmocka_run_group_tests("test_f32_accuracy", tests, n, NULL, NULL);
    if (ref != NULL) {
        fclose(ref);
    }
    return rc;
}
