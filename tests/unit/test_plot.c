/* Tests of the gnuplot wrapper (src/io/plot.c). */
#include "aef_test.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "aefin/io/plot.h"

static void test_png_is_made(void **state)
{
    static const unsigned char magic[8] = {0x89, 'P', 'N', 'G',
                                           '\r', '\n', 0x1a, '\n'};
    char path[] = "/tmp/aef_plot_XXXXXX";
    unsigned char head[8];
    FILE *fp;
    int fd;
    (void)state;
    if (!aef_plot_available()) {
        print_message("gnuplot not found: skipped\n");
        skip();
    }
    fd = mkstemp(path);
    assert_true(fd >= 0);
    close(fd);
    assert_int_equal(aef_plot_png(path, 320, 200, "plot sin(x)"), AEF_OK);
    fp = fopen(path, "rb");
    assert_non_null(fp);
    assert_int_equal(fread(head, 1, 8, fp), 8);
    fclose(fp);
    assert_memory_equal(head, magic, 8);
    unlink(path);
}

static void test_errors(void **state)
{
    (void)state;
    assert_int_equal(aef_plot_png("/tmp/it's.png", 320, 200, "plot x"),
                     AEF_ERR_RANGE);
    assert_int_equal(aef_plot_png("/tmp/x.png", 2, 200, "plot x"),
                     AEF_ERR_RANGE);
    assert_int_equal(aef_plot_png(NULL, 320, 200, "plot x"), AEF_ERR_NULL);
    if (aef_plot_available()) {
        /* a gnuplot error is reported and leaves no file */
        assert_int_equal(aef_plot_png("/tmp/aef_plot_bad.png", 320, 200,
                                      "plot nosuchfunction(x)"),
                         AEF_ERR_IO);
        assert_int_equal(access("/tmp/aef_plot_bad.png", F_OK), -1);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_png_is_made),
        cmocka_unit_test(test_errors),
    };
    return cmocka_run_group_tests_name("plot", tests, NULL, NULL);
}
