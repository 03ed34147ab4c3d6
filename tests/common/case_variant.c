/* Test helper: the bundled case with one line changed (case_variant.h). */
#include "case_variant.h"

#include "aef_test.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

const char *aef_test_case_variant(const char *from, const char *to, char *path)
{
    FILE *in = fopen("data/fin/fin.ini", "r"), *out;
    char line[512];
    int fd;
    assert_non_null(in);
    strcpy(path, "/tmp/aef_case_XXXXXX");
    fd = mkstemp(path);
    assert_true(fd >= 0);
    out = fdopen(fd, "w");
    assert_non_null(out);
    while (fgets(line, sizeof line, in) != NULL) {
        if (from != NULL && strncmp(line, from, strlen(from)) == 0) {
            if (to != NULL) {
                fprintf(out, "%s\n", to);
            }
        } else {
            fputs(line, out);
        }
    }
    if (from == NULL && to != NULL) {
        fprintf(out, "%s\n", to);
    }
    fclose(in);
    fclose(out);
    return path;
}
