/*
 * Tests of the configuration signature and the init functions' check of it
 * (include/aefin/rt/config.h, src/rt/config.c): a library and an
 * application built with different compile-time maxima. config_other.c is
 * built with AEF_MAX_MODES=4 (the library with the defaults) and calls
 * aef_ssm_build, aef_monitor_init and aef_model_from_blob as such an
 * application would: each must return AEF_ERR_CONFIG and leave every byte
 * of the object, and of guard bytes either side of it, untouched. The
 * object and its guards are one heap block of exactly that extent, so a
 * write past it is also an AddressSanitizer error under make sanitize.
 */
#include "aef_test.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "aefin/rt/config.h"
#include "aefin/rt/monitor.h"
#include "aefin/rt/sim.h"
#include "aefin/rt/ssm.h"
#include "aefin/io/table.h"
#include "config_other.h"
#include "section_case.h"

#define GUARD 64
#define FILL 0xA5

/* The maxima of this build, in the order of AEF_CONFIG_SIGNATURE_OF. */
#define NVALUES 15
static const unsigned long values[NVALUES] = {
    AEF_MAX_MODES, AEF_MAX_EXTRA_DOFS, AEF_MAX_LAGS, AEF_MAX_JOINTS,
    AEF_MAX_INPUTS, AEF_MAX_SWITCHES_PER_STEP, AEF_MAX_LCO_POINTS,
    AEF_SIM_MAX_GRID, AEF_SIM_MAX_TERMS, AEF_SIM_BANKS, AEF_REAL_ID,
    AEF_MAX_MACH, AEF_MAX_SENSORS, AEF_MAX_AR_ORDER, AEF_MAX_CORR_LAGS};

static unsigned long signature_of(const unsigned long *v)
{
    return AEF_CONFIG_SIGNATURE_OF(v[0], v[1], v[2], v[3], v[4], v[5], v[6],
                                   v[7], v[8], v[9], v[10], v[11], v[12], v[13],
                                   v[14]);
}

static void test_signature(void **state)
{
    uint32_t h = 2166136261u;
    unsigned long v[NVALUES];
    unsigned k, d;
    (void)state;
    /* the documented definition, 32-bit FNV-1a over whole values */
    for (k = 0; k < NVALUES; ++k) {
        h = (uint32_t)((h ^ (uint32_t)values[k]) * 16777619u);
    }
    assert_int_equal(AEF_CONFIG_SIGNATURE, h);
    assert_true(AEF_CONFIG_SIGNATURE <= 0xFFFFFFFFul);
    memcpy(v, values, sizeof v);
    assert_int_equal(signature_of(v), AEF_CONFIG_SIGNATURE);
    /* any one value changed changes it (one-to-one steps) */
    for (k = 0; k < NVALUES; ++k) {
        static const unsigned long delta[] = {1, 2, 1000};
        for (d = 0; d < sizeof delta / sizeof delta[0]; ++d) {
            v[k] = values[k] + delta[d];
            assert_true(signature_of(v) != AEF_CONFIG_SIGNATURE);
            if (values[k] >= delta[d]) {
                v[k] = values[k] - delta[d];
                assert_true(signature_of(v) != AEF_CONFIG_SIGNATURE);
            }
            v[k] = values[k];
        }
    }
    /* the other build's is the same function of its maxima */
    v[0] = 4;
    assert_int_equal(aef_other_signature(), signature_of(v));
    assert_true(aef_other_signature() != AEF_CONFIG_SIGNATURE);
}

static void test_check(void **state)
{
    (void)state;
    assert_int_equal(aef_config_check(AEF_CONFIG_SIGNATURE, 8, 8), AEF_OK);
    assert_int_equal(aef_config_check(AEF_CONFIG_SIGNATURE ^ 1ul, 8, 8),
                     AEF_ERR_CONFIG);
    assert_int_equal(aef_config_check(AEF_CONFIG_SIGNATURE, 8, 16), AEF_ERR_CONFIG);
    assert_int_equal(aef_config_check(AEF_CONFIG_SIGNATURE, 16, 8), AEF_ERR_CONFIG);
    assert_non_null(strstr(aef_status_str(AEF_ERR_CONFIG), "compile-time maxima"));
}

/* A heap block of GUARD + size + GUARD bytes, all FILL; the object is at
 * GUARD (malloc's alignment plus 64 keeps doubles aligned). */
static unsigned char *guarded(size_t size)
{
    unsigned char *p = malloc(size + 2 * GUARD);
    assert_non_null(p);
    memset(p, FILL, size + 2 * GUARD);
    return p;
}

static void assert_untouched(const unsigned char *p, size_t size)
{
    size_t i;
    for (i = 0; i < size + 2 * GUARD; ++i) {
        if (p[i] != FILL) {
            print_error("byte %ld from the object's start was written\n",
                        (long)i - GUARD);
            fail();
        }
    }
}

static void test_other_build_refused(void **state)
{
    static aef_section_t sec;
    const size_t ssm_size = aef_other_ssm_size();
    const size_t mon_size = aef_other_monitor_size();
    const size_t model_size = aef_other_model_size();
    unsigned char *obj, *blob;
    size_t len;
    (void)state;
    aef_test_section(&sec, 0.01); /* 2 modes: fits either build */
    /* the state space: the library's is larger, as in the case this guards */
    assert_true(ssm_size < sizeof(aef_ssm_t));
    obj = guarded(ssm_size);
    assert_int_equal(aef_other_ssm_build(obj + GUARD, &sec.model, 50.0, 1.225),
                     AEF_ERR_CONFIG);
    assert_untouched(obj, ssm_size);
    /* checked before anything else, the null object too */
    assert_int_equal(aef_other_ssm_build(NULL, &sec.model, 50.0, 1.225),
                     AEF_ERR_CONFIG);
    free(obj);
    /* the integrator: the object the defect report was about */
    assert_true(aef_other_sim_size() < sizeof(aef_sim_t));
    obj = guarded(aef_other_sim_size());
    assert_int_equal(aef_other_sim_init(obj + GUARD, &sec.model, 50.0, 1.225, 1e-3),
                     AEF_ERR_CONFIG);
    assert_untouched(obj, aef_other_sim_size());
    free(obj);
    /* the monitor: the same size in both builds, refused by the signature */
    assert_int_equal(mon_size, sizeof(aef_monitor_t));
    obj = guarded(mon_size);
    assert_int_equal(aef_other_monitor_init(obj + GUARD, 0.05), AEF_ERR_CONFIG);
    assert_untouched(obj, mon_size);
    free(obj);
    /* a blob view: refused before the blob is read */
    assert_int_equal(aef_table_blob(&sec.model, (void **)&blob, &len), AEF_OK);
    obj = guarded(model_size);
    assert_int_equal(aef_other_model_from_blob(blob, len, obj + GUARD),
                     AEF_ERR_CONFIG);
    assert_untouched(obj, model_size);
    free(obj);
    free(blob);
}

/* The same calls from this translation unit (the library's maxima) work,
 * and a caller whose object type has another size, same signature, is
 * refused (a header of another version, say). */
static void test_same_build_accepted(void **state)
{
    static aef_section_t sec;
    static aef_ssm_t ssm;
    aef_monitor_t mon;
    aef_model_t view;
    unsigned char *obj;
    void *blob;
    size_t len;
    (void)state;
    aef_test_section(&sec, 0.01);
    assert_int_equal(aef_ssm_build(&ssm, &sec.model, 50.0, 1.225), AEF_OK);
    assert_int_equal(aef_monitor_init(&mon, 0.05), AEF_OK);
    assert_int_equal(aef_table_blob(&sec.model, &blob, &len), AEF_OK);
    assert_int_equal(aef_model_from_blob(blob, len, &view), AEF_OK);
    free(blob);
    obj = guarded(sizeof(aef_ssm_t) - 8);
    assert_int_equal(aef_ssm_build_cfg(AEF_CONFIG_SIGNATURE, sizeof(aef_ssm_t) - 8,
                                       (aef_ssm_t *)(void *)(obj + GUARD),
                                       &sec.model, 50.0, 1.225),
                     AEF_ERR_CONFIG);
    assert_untouched(obj, sizeof(aef_ssm_t) - 8);
    free(obj);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_signature),
        cmocka_unit_test(test_check),
        cmocka_unit_test(test_other_build_refused),
        cmocka_unit_test(test_same_build_accepted),
    };
    return cmocka_run_group_tests_name("config", tests, NULL, NULL);
}
