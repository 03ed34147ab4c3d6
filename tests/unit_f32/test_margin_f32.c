/*
 * The runtime's flutter speed (src/rt/margin.c) in the float build: the
 * typical section's float table (with its freeplay joint in contact)
 * against the published flutter point (Lee, Price & Wong 1999: U* =
 * 6.2851, omega / omega_alpha = 0.5282). Float's eigenvalues carry about
 * 1e-6 of the state matrix's norm, and a crossing counts above
 * AEF_MARGIN_GTOL (1e-4 in float), whose shift of U_f is under 1e-4 here:
 * 5e-4 of U* and of the frequency.
 */
#include "aef_test.h"

#include <math.h>

#include "aefin/rt/margin.h"
#include "real_tables.h"

static aef_margin_ws_t ws;

static void test_section_flutter_float(void **state)
{
    aef_real_t U = 0.0f, om = 0.0f;
    (void)state;
    assert_int_equal(aef_flutter_speed(&aef_table_section_fp_f32, 1.225f, 50.0f, 250.0f, 20,
                                       1e-5f, &ws, &U, &om),
                     AEF_OK);
    print_message("float: U* %.6f, omega / omega_alpha %.6f\n", (double)U / 25.0,
                  (double)om / 50.0);
    aef_assert_close((double)U / 25.0, 6.2851, 5e-4, 0.0);
    aef_assert_close((double)om / 50.0, 0.5282, 5e-4, 0.0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_section_flutter_float),
    };
    return cmocka_run_group_tests_name("margin_f32", tests, NULL, NULL);
}
