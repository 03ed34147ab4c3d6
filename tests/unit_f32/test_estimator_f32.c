/*
 * The state estimator (src/rt/estimator.c) in the float build: the
 * freeplay tracking scenario (tests/gen/est_track.h) on the section's
 * float table, as the double test runs it on the double section. The
 * gains' doubling converges to AEF_EST_TOL (1e-5) in float, and the filter
 * corrects its own rounding as it corrects noise: the bound stays the
 * double test's 3 % of the amplitude, and the truth stays on its limit
 * cycle.
 */
#include "aef_test.h"

#include <math.h>

#include "est_track.h"
#include "real_tables.h"

static aef_sim_t truth, fsim;
static aef_est_t est;
static aef_est_ws_t ws;

static void test_freeplay_tracking_float(void **state)
{
    est_track_t res;
    (void)state;
    assert_int_equal(est_track_run(&aef_table_section_fp_f32, &truth, &fsim, &est, &ws, &res),
                     AEF_OK);
    print_message("float joint: amplitude %.3f half-gaps, estimate's rms error %.4f of it "
                  "(filter's own rms %.4f); doubling steps %u, %u\n",
                  res.amp / EST_TRACK_DELTA, res.rms_err / res.amp, res.rms_sd / res.amp,
                  est.iters[0], est.iters[1]);
    assert_true(res.amp > 4.0 * EST_TRACK_DELTA && res.amp < 5.0 * EST_TRACK_DELTA);
    assert_true(res.rms_err < 0.03 * res.amp);
    assert_int_equal(res.bad_status, 0u);
    assert_int_equal(est.skipped, res.fed_bad);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_freeplay_tracking_float),
    };
    return cmocka_run_group_tests_name("estimator_f32", tests, NULL, NULL);
}
