/*
 * Tests of the `aefin actuator` command (tools/cmd_actuator.c) run as a
 * user would, on the bundled case shortened to two 4 s tests: its files,
 * the measured-record path reproducing the simulated one, and errors.
 * Argument (test_cmd_actuator.args): the built aefin.
 */
#include "aef_test.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "aefin/csv.h"

static const char *aefin;
static char dir[64];

/* dir/short.ini: the bundled case with two short tests */
static void short_case(void)
{
    FILE *in = fopen("data/fin/fin.ini", "r"), *out;
    char line[512], p[128];
    snprintf(p, sizeof p, "%s/short.ini", dir);
    out = fopen(p, "w");
    assert_non_null(in);
    assert_non_null(out);
    while (fgets(line, sizeof line, in) != NULL) {
        if (strncmp(line, "tests = ", 8) == 0) {
            fputs("tests = 5-250 Hz 23 kgf, 5-250 Hz 42 kgf\n", out);
        } else if (strncmp(line, "duration = ", 11) == 0) {
            fputs("duration = 4 s\n", out);
        } else {
            fputs(line, out);
        }
    }
    fclose(in);
    fclose(out);
}

static aef_csv_table_t table(const char *sub, const char *file)
{
    aef_csv_table_t t;
    char p[160], err[256];
    snprintf(p, sizeof p, "%s/%s/%s", dir, sub, file);
    assert_int_equal(aef_csv_read(p, &t, err, sizeof err), AEF_OK);
    return t;
}

static void test_simulated_then_measured(void **state)
{
    static const char *const files[] = {"test_1.csv", "test_2.csv", "dynamic_stiffness.csv",
                                        "tests_stiffness.csv", "spectra.csv", "identified.csv",
                                        "model_stiffness.csv"};
    char args[512], out[16384], p[160];
    aef_csv_table_t a, b;
    size_t i;
    (void)state;
    strcpy(dir, "/tmp/aef_cmd_act_XXXXXX");
    assert_non_null(mkdtemp(dir));
    short_case();
    snprintf(args, sizeof args, "actuator %s/short.ini -o %s/sim", dir, dir);
    assert_int_equal(aef_test_run(aefin, args, out, sizeof out), 0);
    assert_non_null(strstr(out, "test 2/2: 5-250 Hz"));
    assert_non_null(strstr(out, "identified"));
    for (i = 0; i < sizeof files / sizeof files[0]; ++i) {
        snprintf(p, sizeof p, "%s/sim/%s", dir, files[i]);
        assert_int_equal(access(p, R_OK), 0);
    }
    a = table("sim", "identified.csv");
    assert_int_equal(a.nrow, 6); /* the case's six unknowns */
    aef_csv_table_free(&a);
    /* the written records, read back as measured data: the same stiffness */
    snprintf(args, sizeof args,
             "actuator %s/short.ini -o %s/meas --measured %s/sim/test_1.csv,%s/sim/test_2.csv", dir,
             dir, dir, dir);
    assert_int_equal(aef_test_run(aefin, args, out, sizeof out), 0);
    a = table("sim", "dynamic_stiffness.csv");
    b = table("meas", "dynamic_stiffness.csv");
    assert_int_equal(a.nrow, b.nrow);
    for (i = 0; i < a.nrow * a.ncol; ++i) {
        /* fs from the time column, (n - 1)/(t_n - t_0), rounds differently */
        aef_assert_close(b.v[i], a.v[i], 1e-9, 1e-12);
    }
    aef_csv_table_free(&a);
    aef_csv_table_free(&b);
}

static void test_errors(void **state)
{
    char out[4096], args[256];
    (void)state;
    assert_int_equal(aef_test_run(aefin, "actuator", out, sizeof out), 2);
    snprintf(args, sizeof args, "actuator %s/short.ini -o %s/x --measured %s/short.ini", dir, dir,
             dir);
    assert_int_equal(aef_test_run(aefin, args, out, sizeof out), 1);
    snprintf(args, sizeof args, "rm -r %s", dir);
    assert_int_equal(system(args), 0);
}

int main(int argc, char **argv)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_simulated_then_measured),
        cmocka_unit_test(test_errors),
    };
    if (argc != 2) {
        fprintf(stderr, "usage: %s PATH-TO-AEFIN\n", argv[0]);
        return 2;
    }
    aefin = argv[1];
    return cmocka_run_group_tests_name("cmd_actuator", tests, NULL, NULL);
}
