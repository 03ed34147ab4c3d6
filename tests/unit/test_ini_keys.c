/*
 * Tests of the INI list helpers (src/io/ini_keys.c): comma-separated items
 * (trimmed, empty items kept, a too-long item refused) and rising number
 * lists.
 */
#include "aef_test.h"

#include <string.h>

#include "aefin/io/ini_keys.h"

static void test_items(void **state)
{
    const char *p = " a.csv ,b.csv,, c d  ";
    char item[8];
    (void)state;
    assert_int_equal(aef_ini_item(&p, item, sizeof item), 1);
    assert_string_equal(item, "a.csv");
    assert_int_equal(aef_ini_item(&p, item, sizeof item), 1);
    assert_string_equal(item, "b.csv");
    assert_int_equal(aef_ini_item(&p, item, sizeof item), 1);
    assert_string_equal(item, ""); /* the caller decides about empty items */
    assert_int_equal(aef_ini_item(&p, item, sizeof item), 1);
    assert_string_equal(item, "c d");
    assert_int_equal(aef_ini_item(&p, item, sizeof item), 0); /* trailing spaces: the end */
    p = "toolongitem, x";
    assert_int_equal(aef_ini_item(&p, item, sizeof item), -1);
    assert_string_equal(p, "toolongitem, x"); /* not moved */
    p = "";
    assert_int_equal(aef_ini_item(&p, item, sizeof item), 0);
}

static void test_list(void **state)
{
    double v[4];
    unsigned n;
    char why[64];
    (void)state;
    assert_int_equal(aef_ini_list("0, 1.5,2", 4, v, &n, why, sizeof why), 1);
    assert_int_equal(n, 3);
    assert_true(v[0] == 0.0 && v[1] == 1.5 && v[2] == 2.0);
    assert_int_equal(aef_ini_list("2, 1", 4, v, &n, why, sizeof why), 0);
    assert_non_null(strstr(why, "rising"));
    assert_int_equal(aef_ini_list("1,2,3,4,5", 4, v, &n, why, sizeof why), 0);
    assert_non_null(strstr(why, "more than 4"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_items),
        cmocka_unit_test(test_list),
    };
    return cmocka_run_group_tests_name("ini_keys", tests, NULL, NULL);
}
