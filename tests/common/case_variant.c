/* Test helper: the bundled case with lines changed (case_variant.h). */
#include "case_variant.h"

#include "aef_test.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

void aef_test_case_edit(const aef_test_edit_t *edits, unsigned n, const char *path)
{
    FILE *in = fopen("data/fin/fin.ini", "r"), *out = fopen(path, "w");
    char line[512];
    unsigned i;
    assert_non_null(in);
    assert_non_null(out);
    while (fgets(line, sizeof line, in) != NULL) {
        for (i = 0; i < n; ++i) {
            if (edits[i].from != NULL && strncmp(line, edits[i].from, strlen(edits[i].from)) == 0) {
                break;
            }
        }
        if (i == n) {
            fputs(line, out);
        } else if (edits[i].to != NULL) {
            fprintf(out, "%s\n", edits[i].to);
        }
    }
    for (i = 0; i < n; ++i) {
        if (edits[i].from == NULL && edits[i].to != NULL) {
            fprintf(out, "%s\n", edits[i].to);
        }
    }
    fclose(in);
    assert_int_equal(fclose(out), 0);
}

const char *aef_test_case_variant(const char *from, const char *to, char *path)
{
    const aef_test_edit_t e = {from, to};
    int fd;
    strcpy(path, "/tmp/aef_case_XXXXXX");
    fd = mkstemp(path);
    assert_true(fd >= 0);
    close(fd);
    aef_test_case_edit(&e, 1, path);
    return path;
}
