/*
 * Tests of the [sensors] reader (src/io/case_sensors.c): the bundled case's
 * sensors in SI, a case without the section, and each error naming the
 * file, the line and the key.
 */
#include "aef_test.h"

#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "aefin/io/case_sensors.h"
#include "case_variant.h"

static char path[64];

static void test_bundled(void **state)
{
    aef_case_sensors_t s;
    char err[512];
    (void)state;
    assert_int_equal(aef_case_sensors_load("data/fin/fin.ini", &s, err, sizeof err), AEF_OK);
    assert_int_equal(s.n_accel, 3);
    assert_string_equal(s.accel_name[0], "tip_le");
    assert_string_equal(s.accel_name[2], "lower");
    aef_assert_close(s.accel_xy[1][0], 0.150, 1e-15, 0.0);
    aef_assert_close(s.accel_xy[1][1], 0.220, 1e-15, 0.0);
    assert_true(s.accel_sign[0] == 1.0);
    assert_true(s.encoder == 1 && s.motor == 1 && s.joint == 1);
    /* the axis down; no section at all: no sensor */
    assert_int_equal(aef_case_sensors_load(aef_test_case_variant("accel.tip_te",
                                                                 "accel.tip_te = 15 cm, 22 cm, "
                                                                 "down",
                                                                 path),
                                           &s, err, sizeof err),
                     AEF_OK);
    unlink(path);
    assert_true(s.accel_sign[1] == -1.0);
    {
        aef_test_edit_t e[7] = {{"[sensors]", NULL},    {"accel.", NULL}, {"accel.", NULL},
                                {"accel.", NULL},       {"encoder", NULL}, {"motor", NULL},
                                {"joint", NULL}};
        aef_test_case_edit(e, 7, path);
        assert_int_equal(aef_case_sensors_load(path, &s, err, sizeof err), AEF_OK);
        unlink(path);
        assert_true(s.n_accel == 0 && s.encoder == 0 && s.motor == 0 && s.joint == 0);
    }
}

static void expect_error(const char *from, const char *to, const char *want)
{
    aef_case_sensors_t s;
    char err[512];
    const char *p = aef_test_case_variant(from, to, path);
    assert_int_equal(aef_case_sensors_load(p, &s, err, sizeof err), AEF_ERR_PARSE);
    if (strstr(err, want) == NULL || strncmp(err, p, strlen(p)) != 0) {
        print_error("got '%s', wanted '%s'\n", err, want);
        fail();
    }
    unlink(p);
}

static void test_errors(void **state)
{
    (void)state;
    expect_error("accel.lower", "accel.lower = 180 mm", "[sensors] accel.lower: want x, y");
    expect_error("accel.lower", "accel.lower = 1, 2, up, 4", "want x, y[, up|down]");
    expect_error("accel.lower", "accel.lower = 180 mm, 70 mm, sideways",
                 "'sideways' is not up or down");
    expect_error("accel.lower", "accel.lower = 180 inch, 70 mm", "unknown unit 'inch'");
    expect_error("accel.lower", "accel.tip_le = 180 mm, 70 mm",
                 "[sensors] accel.tip_le: given twice");
    expect_error("accel.lower", "accel.lo-wer = 180 mm, 70 mm", "the name wants 1 to 23");
    expect_error("encoder", "encoder = maybe", "[sensors] encoder: 'maybe' is not yes or no");
    expect_error("joint", "jiont = yes", "[sensors] jiont: unknown key");
    expect_error("joint", "joint = yes\nmotor = no", "[sensors] motor: given twice");
    expect_error("joint", "joint = yes\naccel.a = 1 mm, 1 mm\naccel.b = 1 mm, 1 mm\n"
                          "accel.c = 1 mm, 1 mm\naccel.d = 1 mm, 1 mm",
                 "[sensors] accel.d: at most 6 accelerometers");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_bundled),
        cmocka_unit_test(test_errors),
    };
    return cmocka_run_group_tests_name("case_sensors", tests, NULL, NULL);
}
