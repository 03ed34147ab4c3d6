/*
 * Compare two outputs of image_main (host and target): same lines, same
 * words; numbers agree to a relative tolerance, relative to the largest
 * magnitude of their column (so values crossing zero are judged on the
 * scale of their signal). Lines starting with '#' are skipped.
 *
 *   compare REFERENCE OTHER RTOL NAME
 * prints the worst relative difference and "NAME: N passed, N failed".
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAXLINES 4096
#define MAXWORDS 16

typedef struct table {
    int n;
    char key[MAXLINES][16];
    int nw[MAXLINES];
    double v[MAXLINES][MAXWORDS];
} table_t;

static table_t ref, oth;

static int load(const char *path, table_t *t)
{
    char line[1024];
    FILE *fp = fopen(path, "r");
    if (fp == NULL) {
        return -1;
    }
    t->n = 0;
    while (fgets(line, sizeof line, fp) != NULL && t->n < MAXLINES) {
        char *tok, *save = NULL;
        int w = 0;
        if (line[0] == '#' || line[0] == '\n') {
            continue;
        }
        tok = strtok_r(line, " \n", &save);
        if (tok == NULL) {
            continue;
        }
        snprintf(t->key[t->n], sizeof t->key[0], "%s", tok);
        while ((tok = strtok_r(NULL, " \n", &save)) != NULL && w < MAXWORDS) {
            t->v[t->n][w++] = strtod(tok, NULL);
        }
        t->nw[t->n] = w;
        ++t->n;
    }
    fclose(fp);
    return 0;
}

int main(int argc, char **argv)
{
    double rtol, worst = 0.0, colmax[MAXWORDS];
    int i, w, bad = 0, checked = 0;
    if (argc != 5) {
        fprintf(stderr, "usage: compare REFERENCE OTHER RTOL NAME\n");
        return 2;
    }
    rtol = strtod(argv[3], NULL);
    if (load(argv[1], &ref) != 0 || load(argv[2], &oth) != 0) {
        fprintf(stderr, "compare: cannot read %s or %s\n", argv[1], argv[2]);
        printf("%s: 0 passed, 1 failed\n", argv[4]);
        return 1;
    }
    if (ref.n != oth.n || ref.n == 0) {
        printf("%s: %d lines against %d\n%s: 0 passed, 1 failed\n", argv[4],
               oth.n, ref.n, argv[4]);
        return 1;
    }
    for (w = 0; w < MAXWORDS; ++w) {
        colmax[w] = 0.0;
    }
    for (i = 0; i < ref.n; ++i) {
        if (strcmp(ref.key[i], "x") == 0) {
            for (w = 0; w < ref.nw[i]; ++w) {
                colmax[w] = fmax(colmax[w], fabs(ref.v[i][w]));
            }
        }
    }
    for (i = 0; i < ref.n; ++i) {
        int is_traj = strcmp(ref.key[i], "x") == 0;
        if (strcmp(ref.key[i], oth.key[i]) != 0 || ref.nw[i] != oth.nw[i]) {
            printf("%s: line %d differs in form\n", argv[4], i + 1);
            ++bad;
            continue;
        }
        for (w = 0; w < ref.nw[i]; ++w) {
            double a = ref.v[i][w], b = oth.v[i][w];
            double scale = is_traj ? colmax[w] : fabs(a);
            double d = scale > 0.0 ? fabs(a - b) / scale : fabs(a - b);
            ++checked;
            if (d > worst) {
                worst = d;
            }
            if (!(d <= rtol)) {
                if (bad < 10) {
                    printf("%s: line %d word %d: %.17g vs %.17g (%.2e)\n",
                           argv[4], i + 1, w + 1, a, b, d);
                }
                ++bad;
            }
        }
    }
    printf("%s: %d numbers, worst relative difference %.2e (tolerance %.0e)\n",
           argv[4], checked, worst, rtol);
    printf("%s: %d passed, %d failed\n", argv[4], bad == 0 ? 1 : 0, bad == 0 ? 0 : 1);
    return bad == 0 ? 0 : 1;
}
