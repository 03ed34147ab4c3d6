/*
 * The runtime never allocates, never does stdio and never exits: this test
 * lists the undefined symbols of every built runtime object, host and ARM
 * (with `nm -u`), and fails on any forbidden one. A deliberately bad object
 * is checked first, so the checker is seen to work.
 *
 * Arguments (the Makefile writes them to test_symbols.args):
 *   [--expect-bad] NM OBJECT ...   one NM OBJECT pair per object
 */
#include "aef_test.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *const forbidden[] = {
    /* heap */
    "malloc", "calloc", "realloc", "free", "aligned_alloc", "posix_memalign",
    /* stdio */
    "printf", "fprintf", "sprintf", "snprintf", "vprintf", "vfprintf",
    "vsprintf", "vsnprintf", "puts", "fputs", "putchar", "fputc", "putc",
    "fopen", "fdopen", "fclose", "fread", "fwrite", "fflush", "fseek",
    "ftell", "fgets", "fgetc", "getc", "getchar", "scanf", "fscanf",
    "sscanf", "perror", "popen", "stdin", "stdout", "stderr", "_impure_ptr",
    "__printf_chk", "__fprintf_chk", "__sprintf_chk", "__snprintf_chk",
    "__vfprintf_chk", "__vsnprintf_chk",
    /* process exit (and assert, which prints and aborts) */
    "exit", "_exit", "abort", "atexit", "__assert_fail", "__assert_func",
};

typedef struct entry {
    const char *nm;
    const char *object;
    int expect_bad;
} entry_t;

static entry_t *entries;
static size_t n_entries;

/* Count forbidden undefined symbols of one object; -1 if nm fails. The
 * names found are printed. */
static int count_forbidden(const entry_t *e, int quiet)
{
    char cmd[4096], line[512];
    FILE *p;
    int found = 0, status;
    size_t lines = 0;
    if (snprintf(cmd, sizeof cmd, "%s -u '%s' 2>&1", e->nm, e->object) >=
        (int)sizeof cmd) {
        return -1;
    }
    p = popen(cmd, "r");
    if (p == NULL) {
        return -1;
    }
    while (fgets(line, sizeof line, p) != NULL) {
        char *name = strrchr(line, ' ');
        size_t i;
        ++lines;
        name = name != NULL ? name + 1 : line;
        name[strcspn(name, "\r\n")] = '\0';
        for (i = 0; i < sizeof forbidden / sizeof forbidden[0]; ++i) {
            if (strcmp(name, forbidden[i]) == 0) {
                if (!quiet) {
                    print_error("%s: references %s\n", e->object, name);
                }
                ++found;
            }
        }
    }
    status = pclose(p);
    if (status != 0) {
        print_error("'%s' failed (status %d)\n", cmd, status);
        return -1;
    }
    (void)lines;
    return found;
}

static void test_checker_catches_bad_object(void **state)
{
    size_t i, checked = 0;
    (void)state;
    for (i = 0; i < n_entries; ++i) {
        if (entries[i].expect_bad) {
            /* malloc, free, printf (or puts), exit, abort: at least 4 */
            assert_true(count_forbidden(&entries[i], 1) >= 4);
            ++checked;
        }
    }
    assert_true(checked >= 1);
}

static void test_runtime_objects_clean(void **state)
{
    size_t i, host = 0, cross = 0;
    int bad = 0;
    (void)state;
    for (i = 0; i < n_entries; ++i) {
        int n;
        if (entries[i].expect_bad) {
            continue;
        }
        n = count_forbidden(&entries[i], 0);
        assert_true(n >= 0);
        bad += n;
        if (strstr(entries[i].nm, "arm-none-eabi") != NULL) {
            ++cross;
        } else {
            ++host;
        }
    }
    print_message("checked %zu host and %zu ARM runtime objects\n", host,
                  cross);
    assert_int_equal(bad, 0);
    /* both builds must have been inspected, not just one */
    assert_true(host >= 1);
    assert_true(cross >= 2); /* Cortex-M7 and Cortex-M4F */
}

int main(int argc, char **argv)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_checker_catches_bad_object),
        cmocka_unit_test(test_runtime_objects_clean),
    };
    int i = 1, rc;
    entries = calloc((size_t)argc, sizeof *entries);
    if (entries == NULL) {
        return 2;
    }
    while (i < argc) {
        int bad = 0;
        if (strcmp(argv[i], "--expect-bad") == 0) {
            bad = 1;
            ++i;
        }
        if (i + 1 >= argc) {
            fprintf(stderr, "usage: %s [--expect-bad] NM OBJECT ...\n",
                    argv[0]);
            free(entries);
            return 2;
        }
        entries[n_entries].nm = argv[i];
        entries[n_entries].object = argv[i + 1];
        entries[n_entries].expect_bad = bad;
        ++n_entries;
        i += 2;
    }
    rc = cmocka_run_group_tests_name("rt_symbols", tests, NULL, NULL);
    free(entries);
    return rc;
}
