/*
 * Tests of the `aefin df` command (tools/cmd_df.c) run as a user would:
 * exit codes, error messages, the files it writes and their content.
 * Argument (from test_cmd_df.args): the path of the built aefin.
 */
#include "aef_test.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

static const char *aefin;
static char dir[64];

static int run(const char *args, char *out, size_t cap)
{
    return aef_test_run(aefin, args, out, cap);
}

static int setup(void **state)
{
    (void)state;
    strcpy(dir, "/tmp/aef_cmd_df_XXXXXX");
    return mkdtemp(dir) == NULL ? -1 : 0;
}

static int teardown(void **state)
{
    char cmd[128];
    (void)state;
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    return system(cmd) == 0 ? 0 : -1;
}

static void test_writes_curves(void **state)
{
    char args[256], out[8192], path[128], line[512];
    FILE *fp;
    int rows = 0, found2 = 0;
    (void)state;
    snprintf(args, sizeof args, "df -o %s/sub -n 11 --amax 5", dir);
    assert_int_equal(run(args, out, sizeof out), 0);
    assert_non_null(strstr(out, "step 1/3"));     /* progress */
    assert_non_null(strstr(out, "0.391002"));     /* the table */
    snprintf(path, sizeof path, "%s/sub/df_single.csv", dir);
    fp = fopen(path, "r");
    assert_non_null(fp);
    while (fgets(line, sizeof line, fp) != NULL) {
        double a, g;
        if (line[0] == '#' || line[0] == 'a') {
            continue;
        }
        assert_int_equal(sscanf(line, "%lf,%lf", &a, &g), 2);
        if (a == 2.0) {
            /* Eq. 12 at A/delta = 2, computed here */
            double d = 0.5;
            aef_assert_close(g, 1.0 - 2.0 / 3.141592653589793 *
                                          (asin(d) + d * sqrt(1 - d * d)),
                             1e-14, 0.0);
            found2 = 1;
        }
        ++rows;
    }
    fclose(fp);
    assert_int_equal(rows, 11);
    assert_true(found2);
    snprintf(path, sizeof path, "%s/sub/df_bias.csv", dir);
    assert_int_equal(access(path, R_OK), 0);
}

static void test_quiet(void **state)
{
    char args[256], out[8192];
    (void)state;
    snprintf(args, sizeof args, "--quiet df -o %s -n 3", dir);
    assert_int_equal(run(args, out, sizeof out), 0);
    assert_null(strstr(out, "step"));
}

static void test_bad_usage(void **state)
{
    char out[8192];
    (void)state;
    assert_int_equal(run("df -n 1", out, sizeof out), 2);
    assert_non_null(strstr(out, "-n: 1 is outside [2, 100000]"));
    assert_int_equal(run("df --amax nan", out, sizeof out), 2);
    assert_non_null(strstr(out, "not a finite number"));
    assert_int_equal(run("df --bogus", out, sizeof out), 2);
    assert_non_null(strstr(out, "unknown option '--bogus'"));
    assert_int_equal(run("nosuchcommand", out, sizeof out), 2);
    assert_int_equal(run("df -o /proc/forbidden/x", out, sizeof out), 1);
    assert_non_null(strstr(out, "cannot create directory"));
    assert_int_equal(run("--version", out, sizeof out), 0);
    assert_true(strncmp(out, "aefin ", 6) == 0);
}

int main(int argc, char **argv)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup_teardown(test_writes_curves, setup, teardown),
        cmocka_unit_test_setup_teardown(test_quiet, setup, teardown),
        cmocka_unit_test(test_bad_usage),
    };
    if (argc != 2) {
        fprintf(stderr, "usage: %s PATH-TO-AEFIN\n", argv[0]);
        return 2;
    }
    aefin = argv[1];
    return cmocka_run_group_tests_name("cmd_df", tests, NULL, NULL);
}
