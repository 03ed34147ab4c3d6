/*
 * The bad-input corpus (tests/bad_inputs/cases.txt): each bad case file
 * run through its command as a careless or hostile user would. Each must
 * end with its expected exit status and message fragment and leave no
 * output behind (no OUT, no OUT.partial). make sanitize runs this under
 * ASan, UBSan and LeakSanitizer (aefin built with them): any report fails
 * the command, so the exit status check catches it too.
 * Argument (test_bad_inputs.args): the built aefin.
 */
#include "aef_test.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "case_variant.h"

static const char *aefin;

/* Field i (0-based) of a '|'-separated line, trimmed, into out. */
static void field(const char *line, unsigned i, char *out, size_t cap)
{
    const char *p = line, *e;
    size_t n;
    while (i-- > 0 && (p = strchr(p, '|')) != NULL) {
        ++p;
    }
    if (p == NULL) {
        out[0] = '\0';
        return;
    }
    e = strchr(p, '|');
    n = e != NULL ? (size_t)(e - p) : strlen(p);
    while (n > 0 && (*p == ' ' || *p == '\t')) {
        ++p;
        --n;
    }
    while (n > 0 && (p[n - 1] == ' ' || p[n - 1] == '\t' || p[n - 1] == '\n')) {
        --n;
    }
    n = n < cap - 1 ? n : cap - 1;
    memcpy(out, p, n);
    out[n] = '\0';
}

/* "\n" in text into new lines, in place. */
static void unescape(char *text)
{
    char *r = text, *w = text;
    while (*r != '\0') {
        if (r[0] == '\\' && r[1] == 'n') {
            *w++ = '\n';
            r += 2;
        } else {
            *w++ = *r++;
        }
    }
    *w = '\0';
}

static void test_corpus(void **state)
{
    char line[1024], cmd[64], from[256], to[512], code[16], want[512], tmp[] =
        "/tmp/aef_bad_XXXXXX";
    FILE *fp = fopen("tests/bad_inputs/cases.txt", "r");
    unsigned n = 0, bad = 0;
    (void)state;
    assert_non_null(fp);
    assert_non_null(mkdtemp(tmp));
    while (fgets(line, sizeof line, fp) != NULL) {
        char casefile[300], out[300], args[1024], text[16384];
        struct stat sb;
        int rc;
        if (line[0] == '#' || line[0] == '\n') {
            continue;
        }
        field(line, 0, cmd, sizeof cmd);
        field(line, 1, from, sizeof from);
        field(line, 2, to, sizeof to);
        field(line, 3, code, sizeof code);
        field(line, 4, want, sizeof want);
        unescape(to);
        if (strncmp(from, "@@", 2) == 0) {
            snprintf(casefile, sizeof casefile, "%s", from + 2);
        } else if (from[0] == '@') {
            snprintf(casefile, sizeof casefile, "tests/bad_inputs/%s", from + 1);
        } else {
            const aef_test_edit_t e = {from[0] != '\0' ? from : NULL, to};
            snprintf(casefile, sizeof casefile, "%s/case_%u.ini", tmp, n);
            aef_test_case_edit(&e, 1, casefile);
        }
        snprintf(out, sizeof out, "%s/out_%u", tmp, n);
        snprintf(args, sizeof args, "%s %s -o %s", cmd, casefile, out);
        rc = aef_test_run(aefin, args, text, sizeof text);
        if (rc != atoi(code) || strstr(text, want) == NULL || stat(out, &sb) == 0) {
            print_error("bad input %u (aefin %s): exit %d (want %s), output:\n%s\nwanted: %s\n",
                        n, args, rc, code, text, want);
            ++bad;
        }
        strcat(out, ".partial");
        if (stat(out, &sb) == 0) {
            print_error("bad input %u left %s\n", n, out);
            ++bad;
        }
        ++n;
    }
    fclose(fp);
    print_message("%u bad inputs: %u as expected\n", n, n - bad);
    assert_true(n >= 10);
    assert_int_equal(bad, 0);
    snprintf(line, sizeof line, "rm -r %s", tmp);
    assert_int_equal(system(line), 0);
}

int main(int argc, char **argv)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_corpus),
    };
    if (argc != 2) {
        fprintf(stderr, "usage: %s PATH-TO-AEFIN\n", argv[0]);
        return 2;
    }
    aefin = argv[1];
    return cmocka_run_group_tests_name("bad_inputs", tests, NULL, NULL);
}
