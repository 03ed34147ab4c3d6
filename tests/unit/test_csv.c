/* Tests of the CSV writer and reader (src/io/csv.c): format, exact round
 * trip, determinism, rejection of malformed names and rows. */
#include "aef_test.h"

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "aefin/io/csv.h"
#include "aefin/rt/version.h"

static const char *const names[] = {"x", "y", "z"};
static const char *const units[] = {"m", "-", "N m/rad"};

static const double values[][3] = {
    {0.1, 1.0 / 3.0, -2.5e-300},
    {DBL_MAX, DBL_MIN, 5e-324},
    {3.141592653589793, -0.0, 123456789012345678.0},
};

static void write_file(const char *path)
{
    aef_csv_t csv;
    size_t i;
    assert_int_equal(aef_csv_open(&csv, path, "a test", 3, names, units),
                     AEF_OK);
    assert_int_equal(aef_csv_comment(&csv, "three rows"), AEF_OK);
    for (i = 0; i < 3; ++i) {
        assert_int_equal(aef_csv_row(&csv, values[i]), AEF_OK);
    }
    assert_int_equal(aef_csv_close(&csv), AEF_OK);
}

static void test_format_and_round_trip(void **state)
{
    char path[] = "/tmp/aef_csv_XXXXXX";
    char line[512];
    FILE *fp;
    int fd = mkstemp(path), row = 0;
    (void)state;
    assert_true(fd >= 0);
    close(fd);
    write_file(path);
    fp = fopen(path, "r");
    assert_non_null(fp);
    assert_non_null(fgets(line, sizeof line, fp));
    assert_string_equal(line, "# aefin " AEF_VERSION_STRING ": a test\n");
    assert_non_null(fgets(line, sizeof line, fp));
    assert_string_equal(line, "# units: m,-,N m/rad\n");
    assert_non_null(fgets(line, sizeof line, fp));
    assert_string_equal(line, "x,y,z\n");
    assert_non_null(fgets(line, sizeof line, fp));
    assert_string_equal(line, "# three rows\n");
    while (fgets(line, sizeof line, fp) != NULL) {
        double v[3];
        char *p = line, *end;
        int c;
        for (c = 0; c < 3; ++c) {
            v[c] = strtod(p, &end);
            assert_true(end != p);
            p = end + 1;
        }
        /* exact: the same bits back, sign of zero included */
        for (c = 0; c < 3; ++c) {
            assert_memory_equal(&v[c], &values[row][c], sizeof(double));
        }
        ++row;
    }
    fclose(fp);
    assert_int_equal(row, 3);
    unlink(path);
}

static void test_deterministic(void **state)
{
    char a[] = "/tmp/aef_csv_a_XXXXXX", b[] = "/tmp/aef_csv_b_XXXXXX";
    char cmd[128];
    int fa = mkstemp(a), fb = mkstemp(b);
    (void)state;
    assert_true(fa >= 0 && fb >= 0);
    close(fa);
    close(fb);
    write_file(a);
    write_file(b);
    snprintf(cmd, sizeof cmd, "cmp -s %s %s", a, b);
    assert_int_equal(system(cmd), 0);
    unlink(a);
    unlink(b);
}

static void test_rejects_bad_cells(void **state)
{
    static const char *const bad_names[] = {"x", "y,z", "w"};
    static const char *const empty[] = {"x", "", "w"};
    aef_csv_t csv;
    (void)state;
    assert_int_equal(aef_csv_open(&csv, "/tmp/never", NULL, 3, bad_names, units),
                     AEF_ERR_RANGE);
    assert_int_equal(aef_csv_open(&csv, "/tmp/never", NULL, 3, empty, units),
                     AEF_ERR_RANGE);
    assert_int_equal(aef_csv_open(&csv, "/tmp/never", NULL, 0, names, units),
                     AEF_ERR_RANGE);
    assert_int_equal(aef_csv_open(&csv, "/tmp/never", "two\nlines", 3, names,
                                  units),
                     AEF_ERR_RANGE);
    assert_int_equal(aef_csv_open(NULL, "/tmp/never", NULL, 3, names, units),
                     AEF_ERR_NULL);
    assert_int_equal(access("/tmp/never", F_OK), -1);
}

static void test_reader(void **state)
{
    char path[] = "/tmp/aef_csv_XXXXXX", err[256];
    aef_csv_table_t t;
    FILE *fp;
    size_t i;
    int fd = mkstemp(path);
    (void)state;
    assert_true(fd >= 0);
    close(fd);
    write_file(path);
    assert_int_equal(aef_csv_read(path, &t, err, sizeof err), AEF_OK);
    assert_int_equal(t.ncol, 3);
    assert_int_equal(t.nrow, 3);
    assert_int_equal(aef_csv_column(&t, "z"), 2);
    assert_int_equal(aef_csv_column(&t, "w"), -1);
    for (i = 0; i < 3; ++i) { /* what the writer wrote, bit for bit */
        assert_memory_equal(t.v + 3 * i, values[i], sizeof values[i]);
    }
    aef_csv_table_free(&t);
    /* a short row, a word, no header */
    fp = fopen(path, "a");
    assert_non_null(fp);
    fputs("1,2\n", fp);
    fclose(fp);
    assert_int_equal(aef_csv_read(path, &t, err, sizeof err), AEF_ERR_PARSE);
    assert_non_null(strstr(err, ":8: want 3 numbers"));
    fp = fopen(path, "w");
    assert_non_null(fp);
    fputs("a,b\n1,x\n", fp);
    fclose(fp);
    assert_int_equal(aef_csv_read(path, &t, err, sizeof err), AEF_ERR_PARSE);
    assert_non_null(strstr(err, ":2:"));
    fp = fopen(path, "w");
    assert_non_null(fp);
    fputs("# only a comment\n", fp);
    fclose(fp);
    assert_int_equal(aef_csv_read(path, &t, err, sizeof err), AEF_ERR_PARSE);
    assert_non_null(strstr(err, "no header"));
    unlink(path);
    assert_int_equal(aef_csv_read(path, &t, err, sizeof err), AEF_ERR_IO);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_format_and_round_trip),
        cmocka_unit_test(test_deterministic),
        cmocka_unit_test(test_rejects_bad_cells),
        cmocka_unit_test(test_reader),
    };
    return cmocka_run_group_tests_name("csv", tests, NULL, NULL);
}
