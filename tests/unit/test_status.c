/* Tests of the status codes (src/rt/status.c). */
#include "aef_test.h"

#include <string.h>

#include "aefin/rt/status.h"

static void test_values_and_messages(void **state)
{
    static const aef_status_t all[] = {
#define AEF_TEST_LIST_(name, value, msg) name,
        AEF_STATUS_LIST(AEF_TEST_LIST_)
#undef AEF_TEST_LIST_
    };
    static const int values[] = {
#define AEF_TEST_VAL_(name, value, msg) value,
        AEF_STATUS_LIST(AEF_TEST_VAL_)
#undef AEF_TEST_VAL_
    };
    size_t i, j, n = sizeof all / sizeof all[0];
    (void)state;
    assert_int_equal(AEF_OK, 0);
    assert_true(n >= 10);
    for (i = 0; i < n; ++i) {
        const char *m = aef_status_str(all[i]);
        assert_non_null(m);
        assert_true(strlen(m) > 3);
        assert_string_not_equal(m, "unknown status");
        assert_int_equal((int)all[i], values[i]);
        /* success is 0, every error negative */
        if (i > 0) {
            assert_true(all[i] < 0);
        }
        for (j = 0; j < i; ++j) {
            assert_true(all[i] != all[j]);                     /* distinct codes */
            assert_string_not_equal(m, aef_status_str(all[j])); /* and messages */
        }
    }
}

static void test_unknown(void **state)
{
    (void)state;
    assert_string_equal(aef_status_str((aef_status_t)12345), "unknown status");
    assert_string_equal(aef_status_str((aef_status_t)-999), "unknown status");
    assert_string_equal(aef_status_str(AEF_OK), "success");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_values_and_messages),
        cmocka_unit_test(test_unknown),
    };
    return cmocka_run_group_tests_name("status", tests, NULL, NULL);
}
