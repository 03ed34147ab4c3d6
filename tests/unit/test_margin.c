/*
 * Tests of the runtime's flutter speed (src/rt/margin.c): the typical
 * section's published flutter point (Lee, Price & Wong 1999: U* = 6.2851,
 * omega / omega_alpha = 0.5282 with Jones' Wagner approximation), the same
 * from the freeplay section with its joint in contact, and the arguments.
 * On the bundled fin it is the tables' own flutter point, which
 * test_cmd_rfa checks against p-k (README: -0.01 %).
 */
#include "aef_test.h"

#include <math.h>

#include "aefin/rt/margin.h"
#include "aefin/aero/typical_section.h"
#include "section_case.h"

static aef_section_t sec;
static aef_margin_ws_t ws;

static void test_section_flutter(void **state)
{
    double U = 0.0, om = 0.0;
    unsigned k;
    (void)state;
    for (k = 0; k < 2; ++k) { /* linear, then with freeplay (joint in contact) */
        aef_test_section(&sec, k == 0 ? -1.0 : 0.01);
        /* b omega_alpha = 25 m/s; the scan from U* 2 to 10 */
        assert_int_equal(aef_flutter_speed(&sec.model, 1.225, 50.0, 250.0, 20, 1e-9, &ws, &U, &om),
                         AEF_OK);
        print_message("U* %.6f, omega / omega_alpha %.6f\n", U / 25.0, om / 50.0);
        /* published to 5 and 4 significant digits: half a unit of the last */
        aef_assert_close(U / 25.0, 6.2851, 0.0, 5e-5);
        aef_assert_close(om / 50.0, 0.5282, 0.0, 5e-5);
    }
}

/* The search a piece at a time: the same bits as at once, one evaluation
 * a call (20 of the scan to the crossing's bracket, about 30 of
 * bisection to 1e-9, one at the end); without a crossing AEF_ERR_NOCONV
 * when the scan ends. */
static void test_search_in_pieces(void **state)
{
    aef_margin_search_t s;
    double U = 0.0, om = 0.0;
    int done = 0;
    unsigned calls = 0;
    (void)state;
    aef_test_section(&sec, 0.01);
    assert_int_equal(aef_flutter_speed(&sec.model, 1.225, 50.0, 250.0, 20, 1e-9, &ws, &U, &om),
                     AEF_OK);
    assert_int_equal(aef_margin_begin(&s, &sec.model, 1.225, 50.0, 250.0, 20, 1e-9), AEF_OK);
    while (!done) {
        assert_int_equal(aef_margin_run(&s, &ws, &done), AEF_OK);
        ++calls;
    }
    print_message("in pieces: %u evaluations, U* %.9f\n", calls, s.U / 25.0);
    assert_true(s.U == U && s.omega == om);
    assert_int_equal(s.evals, calls);
    assert_true(calls > 20 && calls < 60);
    assert_int_equal(aef_margin_run(&s, &ws, &done), AEF_ERR_RANGE); /* it is over */
    assert_int_equal(aef_margin_begin(&s, &sec.model, 1.225, 50.0, 150.0, 5, 1e-9), AEF_OK);
    for (done = 0, calls = 0; !done; ++calls) {
        const aef_status_t st = aef_margin_run(&s, &ws, &done);
        assert_int_equal(st, done ? AEF_ERR_NOCONV : AEF_OK);
    }
    assert_int_equal(calls, 5u);
    assert_int_equal(aef_margin_begin(&s, &sec.model, 1.225, 150.0, 50.0, 5, 1e-9), AEF_ERR_RANGE);
    assert_int_equal(aef_margin_begin(NULL, &sec.model, 1.225, 50.0, 150.0, 5, 1e-9), AEF_ERR_NULL);
    assert_int_equal(aef_margin_run(&s, NULL, &done), AEF_ERR_NULL);
}

static void test_arguments(void **state)
{
    double U = 0.0, om = 0.0;
    (void)state;
    aef_test_section(&sec, -1.0);
    /* below the flutter speed: nothing crosses */
    assert_int_equal(aef_flutter_speed(&sec.model, 1.225, 50.0, 150.0, 20, 1e-9, &ws, &U, &om),
                     AEF_ERR_NOCONV);
    assert_int_equal(aef_flutter_speed(&sec.model, 1.225, 150.0, 50.0, 20, 1e-9, &ws, &U, &om),
                     AEF_ERR_RANGE);
    assert_int_equal(aef_flutter_speed(&sec.model, 1.225, 50.0, 250.0, 1, 1e-9, &ws, &U, &om),
                     AEF_ERR_RANGE);
    assert_int_equal(aef_flutter_speed(&sec.model, -1.0, 50.0, 250.0, 20, 1e-9, &ws, &U, &om),
                     AEF_ERR_RANGE);
    assert_int_equal(aef_flutter_speed(&sec.model, 1.225, 50.0, 250.0, 20, 0.0, &ws, &U, &om),
                     AEF_ERR_RANGE);
    assert_int_equal(aef_flutter_speed(NULL, 1.225, 50.0, 250.0, 20, 1e-9, &ws, &U, &om),
                     AEF_ERR_NULL);
    assert_int_equal(aef_flutter_speed(&sec.model, 1.225, 50.0, 250.0, 20, 1e-9, NULL, &U, &om),
                     AEF_ERR_NULL);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_section_flutter),
        cmocka_unit_test(test_search_in_pieces),
        cmocka_unit_test(test_arguments),
    };
    return cmocka_run_group_tests_name("margin", tests, NULL, NULL);
}
