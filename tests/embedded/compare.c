/*
 * Compare two outputs of a test image (image_main or image_steps, host and
 * target): same lines, same words; numbers agree to a relative tolerance.
 * Trajectory lines (their first word starts with 'x': "x", "xroot", ...)
 * are judged relative to the largest magnitude of their column among the
 * lines of the same first word (so values crossing zero are judged on the
 * scale of their signal); other numbers relative to themselves. Lines
 * starting with '#' are skipped.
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
#define MAXTRAJ 16 /* distinct trajectory keys */

typedef struct table {
    int n;
    char key[MAXLINES][16];
    int nw[MAXLINES];
    double v[MAXLINES][MAXWORDS];
} table_t;

static table_t ref, oth;

static int is_traj(const char *key)
{
    return key[0] == 'x';
}

/* index of key among the trajectory keys seen so far (added if new) */
static int traj_index(char keys[MAXTRAJ][16], int *n, const char *key)
{
    int i;
    for (i = 0; i < *n; ++i) {
        if (strcmp(keys[i], key) == 0) {
            return i;
        }
    }
    if (*n == MAXTRAJ) {
        return -1;
    }
    snprintf(keys[*n], sizeof keys[0], "%s", key);
    return (*n)++;
}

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
    static char tkeys[MAXTRAJ][16];
    double rtol, worst = 0.0, colmax[MAXTRAJ][MAXWORDS];
    int i, w, k, ntraj = 0, bad = 0, checked = 0;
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
    for (k = 0; k < MAXTRAJ; ++k) {
        for (w = 0; w < MAXWORDS; ++w) {
            colmax[k][w] = 0.0;
        }
    }
    for (i = 0; i < ref.n; ++i) {
        if (is_traj(ref.key[i])) {
            k = traj_index(tkeys, &ntraj, ref.key[i]);
            if (k < 0) {
                printf("%s: more than %d trajectory keys\n%s: 0 passed, 1 failed\n", argv[4],
                       MAXTRAJ, argv[4]);
                return 1;
            }
            for (w = 0; w < ref.nw[i]; ++w) {
                colmax[k][w] = fmax(colmax[k][w], fabs(ref.v[i][w]));
            }
        }
    }
    for (i = 0; i < ref.n; ++i) {
        k = is_traj(ref.key[i]) ? traj_index(tkeys, &ntraj, ref.key[i]) : -1;
        if (strcmp(ref.key[i], oth.key[i]) != 0 || ref.nw[i] != oth.nw[i]) {
            printf("%s: line %d differs in form\n", argv[4], i + 1);
            ++bad;
            continue;
        }
        for (w = 0; w < ref.nw[i]; ++w) {
            double a = ref.v[i][w], b = oth.v[i][w];
            double scale = k >= 0 ? colmax[k][w] : fabs(a);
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
