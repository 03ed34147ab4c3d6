/* Tests of atomic output files and mkdirs (src/io/afile.c). */
#include "aef_test.h"

#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "aefin/io/afile.h"

static char dir[256];

static int setup(void **state)
{
    (void)state;
    strcpy(dir, "/tmp/aef_afile_XXXXXX");
    return mkdtemp(dir) == NULL ? -1 : 0;
}

static int teardown(void **state)
{
    char cmd[300];
    (void)state;
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    return system(cmd) == 0 ? 0 : -1;
}

static size_t count_entries(const char *path)
{
    DIR *d = opendir(path);
    struct dirent *e;
    size_t n = 0;
    assert_non_null(d);
    while ((e = readdir(d)) != NULL) {
        if (strcmp(e->d_name, ".") != 0 && strcmp(e->d_name, "..") != 0) {
            ++n;
        }
    }
    closedir(d);
    return n;
}

static void read_all(const char *path, char *buf, size_t cap)
{
    FILE *fp = fopen(path, "r");
    size_t n;
    assert_non_null(fp);
    n = fread(buf, 1, cap - 1, fp);
    buf[n] = '\0';
    fclose(fp);
}

static void test_commit_replaces_and_abort_leaves_nothing(void **state)
{
    char path[300], buf[64];
    aef_afile_t f;
    (void)state;
    snprintf(path, sizeof path, "%s/out.txt", dir);
    assert_int_equal(aef_afile_open(&f, path), AEF_OK);
    fputs("first\n", f.fp);
    /* nothing at the final path until commit */
    assert_int_equal(access(path, F_OK), -1);
    assert_int_equal(aef_afile_commit(&f), AEF_OK);
    read_all(path, buf, sizeof buf);
    assert_string_equal(buf, "first\n");

    /* an aborted rewrite leaves the old file and no temporary behind */
    assert_int_equal(aef_afile_open(&f, path), AEF_OK);
    fputs("second, half written", f.fp);
    aef_afile_abort(&f);
    read_all(path, buf, sizeof buf);
    assert_string_equal(buf, "first\n");
    assert_int_equal(count_entries(dir), 1);
    aef_afile_abort(&f); /* twice is harmless */

    /* a committed rewrite replaces it */
    assert_int_equal(aef_afile_open(&f, path), AEF_OK);
    fputs("second\n", f.fp);
    assert_int_equal(aef_afile_commit(&f), AEF_OK);
    read_all(path, buf, sizeof buf);
    assert_string_equal(buf, "second\n");
    assert_int_equal(count_entries(dir), 1);
}

static void test_errors(void **state)
{
    char path[300];
    aef_afile_t f;
    (void)state;
    snprintf(path, sizeof path, "%s/no/such/dir/out.txt", dir);
    assert_int_equal(aef_afile_open(&f, path), AEF_ERR_IO);
    assert_int_equal(aef_afile_open(NULL, path), AEF_ERR_NULL);
    assert_int_equal(aef_afile_open(&f, NULL), AEF_ERR_NULL);
    assert_int_equal(aef_mkdirs(""), AEF_ERR_RANGE);
    assert_int_equal(aef_mkdirs(NULL), AEF_ERR_NULL);
}

static void test_mkdirs(void **state)
{
    char path[300], file[320];
    struct stat st;
    FILE *fp;
    (void)state;
    snprintf(path, sizeof path, "%s/a/b/c", dir);
    assert_int_equal(aef_mkdirs(path), AEF_OK);
    assert_int_equal(stat(path, &st), 0);
    assert_true(S_ISDIR(st.st_mode));
    assert_int_equal(aef_mkdirs(path), AEF_OK); /* exists: fine */
    /* a plain file in the way is an error */
    snprintf(file, sizeof file, "%s/a/file", dir);
    fp = fopen(file, "w");
    assert_non_null(fp);
    fclose(fp);
    snprintf(path, sizeof path, "%s/a/file/d", dir);
    assert_int_equal(aef_mkdirs(path), AEF_ERR_IO);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup_teardown(
            test_commit_replaces_and_abort_leaves_nothing, setup, teardown),
        cmocka_unit_test_setup_teardown(test_errors, setup, teardown),
        cmocka_unit_test_setup_teardown(test_mkdirs, setup, teardown),
    };
    return cmocka_run_group_tests_name("afile", tests, NULL, NULL);
}
