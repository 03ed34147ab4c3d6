/*
 * Test of the firmware example (examples/firmware_loop.c, the README's
 * runtime section): built here against the bundled fin's emitted C table
 * (the fin held by its actuator), it runs, every call returning AEF_OK; the
 * limit cycle it reports at 380 m/s is the one CVODE finds (aefin sim
 * --integrator cvode, the same pulse as an input series, a different
 * integrator with rootfinding on the gap); below the flutter speed's range
 * of limit cycles the pulse dies out; a bad condition's status comes back.
 * Arguments (test_example_firmware.args): the built aefin, the table's
 * folder.
 */
#include "aef_test.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define AEF_EXAMPLE_NO_MAIN
#include "../../examples/firmware_loop.c"

#include "csv_cell.h"

static const char *aefin, *tab;

static void test_limit_cycle_against_cvode(void **state)
{
    char dir[] = "/tmp/aef_fw_XXXXXX", p[128], args[512], out[8192];
    double amp = 0.0, a_cv;
    FILE *fp;
    (void)state;
    assert_int_equal(fin_watch(380.0, 1.206, 2.0, 0.05, &amp), AEF_OK);
    assert_non_null(mkdtemp(dir));
    /* the example's pulse (0.05 N m over steps 0..49, held at the step's
     * midpoint) as a series; its edge is 0.1 ms wide for CVODE */
    snprintf(p, sizeof p, "%s/pulse.csv", dir);
    fp = fopen(p, "w");
    assert_non_null(fp);
    fputs("t,u0,u1\n0,0.05,0\n0.00495,0.05,0\n0.00505,0,0\n2,0,0\n", fp);
    fclose(fp);
    snprintf(args, sizeof args,
             "--quiet sim %s/model.blob --speed 380 --density 1.206 --time 2 --dt 1e-4 "
             "--joint 0 --input %s --integrator cvode -o %s/sim",
             tab, p, dir);
    assert_int_equal(aef_test_run(aefin, args, out, sizeof out), 0);
    snprintf(p, sizeof p, "%s/sim/summary.csv", dir);
    assert_true(aef_test_csv_cell(p, "motion", 0) == 1.0); /* a limit cycle */
    a_cv = aef_test_csv_cell(p, "amplitude", 0);
    print_message("firmware example at 380 m/s: %.6f half-gaps; CVODE %.6f (%+.1e)\n", amp, a_cv,
                  amp / a_cv - 1.0);
    /* the monitor's sampled extremes fall short by at most
     * 1 - cos(pi f h) = 3.6e-4 at f = 86 Hz, h = 0.1 ms */
    aef_assert_close(amp, a_cv, 4e-4, 0.0);
    snprintf(args, sizeof args, "rm -r %s", dir);
    assert_int_equal(system(args), 0);
}

/* The monitoring part: from the accelerometers and the encoder alone,
 * the watch finds the limit cycle, with the joint amplitude of the fin's
 * own (the plant's windowed extremes) within the 5 %. */
static void test_monitor(void **state)
{
    double amp = 0.0, true_amp = 0.0;
    int motion = -1;
    (void)state;
    assert_int_equal(fin_monitor(380.0, 1.206, 2.0, 0.05, &motion, &amp, &true_amp), AEF_OK);
    print_message("firmware monitor at 380 m/s: %s, %.5f half-gaps from the sensors, the fin's "
                  "%.5f (%+.2e)\n",
                  aef_watch_class_name((aef_watch_class_t)motion), amp, true_amp,
                  amp / true_amp - 1.0);
    assert_int_equal(motion, AEF_WATCH_LCO);
    aef_assert_close(amp, true_amp, 0.05, 0.0);
    assert_int_equal(fin_monitor(-1.0, 1.206, 1.0, 0.05, &motion, &amp, &true_amp),
                     AEF_ERR_RANGE);
}

static void test_decay_and_errors(void **state)
{
    double amp = 1.0;
    (void)state;
    /* at 200 m/s the fin held by its actuator has no limit cycle: the
     * pulse's response dies out in 2 s */
    assert_int_equal(fin_watch(200.0, 1.206, 2.0, 0.05, &amp), AEF_OK);
    assert_true(amp < 1e-6);
    /* the runtime's statuses come back to the caller */
    assert_int_equal(fin_watch(-1.0, 1.206, 1.0, 0.05, &amp), AEF_ERR_RANGE);
    assert_int_equal(fin_watch(380.0, 1.206, 0.01, 0.05, &amp), AEF_ERR_RANGE); /* no window */
}

int main(int argc, char **argv)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_limit_cycle_against_cvode),
        cmocka_unit_test(test_monitor),
        cmocka_unit_test(test_decay_and_errors),
    };
    if (argc != 3) {
        fprintf(stderr, "usage: %s PATH-TO-AEFIN TABLE-DIR\n", argv[0]);
        return 2;
    }
    aefin = argv[1];
    tab = argv[2];
    return cmocka_run_group_tests_name("example_firmware", tests, NULL, NULL);
}
