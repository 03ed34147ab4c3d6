/*
 * Worst-case stack of each runtime entry point from GCC's call-graph files
 * (-fcallgraph-info=su): each function's static frame plus the deepest
 * chain of callees. The runtime has no recursion and no indirect calls, so
 * the graph is a DAG and the figure is a bound for the code analysed.
 * Calls leaving the runtime (libm, compiler helpers) have no frame size in
 * these files; they are listed per entry point.
 *
 *   stack_usage LIMIT FILE.ci ...
 * prints a table, "stack: N passed, N failed" (entry points over LIMIT
 * bytes fail), and exits non-zero on a failure.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAXN 512
#define MAXE 4096

static char name[MAXN][96];
static long frame[MAXN]; /* -1: external */
static int nnodes;
static int esrc[MAXE], edst[MAXE], nedges;
static long memo[MAXN];
static int state_[MAXN]; /* 0 new, 1 visiting, 2 done */

static int node_index(const char *n)
{
    int i;
    for (i = 0; i < nnodes; ++i) {
        if (strcmp(name[i], n) == 0) {
            return i;
        }
    }
    if (nnodes == MAXN) {
        fprintf(stderr, "stack_usage: too many functions\n");
        exit(2);
    }
    snprintf(name[nnodes], sizeof name[0], "%s", n);
    frame[nnodes] = -1;
    return nnodes++;
}

/* the quoted string after key in line, into out */
static int quoted(const char *line, const char *key, char *out, size_t cap)
{
    const char *p = strstr(line, key), *q;
    size_t n;
    if (p == NULL) {
        return 0;
    }
    p = strchr(p + strlen(key), '"');
    if (p == NULL) {
        return 0;
    }
    q = strchr(p + 1, '"');
    if (q == NULL) {
        return 0;
    }
    n = (size_t)(q - p - 1);
    if (n >= cap) {
        n = cap - 1;
    }
    memcpy(out, p + 1, n);
    out[n] = '\0';
    return 1;
}

static void load(const char *path)
{
    char line[2048], a[256], b[256];
    FILE *fp = fopen(path, "r");
    if (fp == NULL) {
        fprintf(stderr, "stack_usage: cannot read %s\n", path);
        exit(2);
    }
    while (fgets(line, sizeof line, fp) != NULL) {
        if (strncmp(line, "node:", 5) == 0 && quoted(line, "title:", a, sizeof a)) {
            int i = node_index(a);
            const char *bytes = strstr(line, " bytes (");
            if (bytes != NULL) {
                const char *p = bytes;
                while (p > line && p[-1] >= '0' && p[-1] <= '9') {
                    --p;
                }
                frame[i] = strtol(p, NULL, 10);
            }
        } else if (strncmp(line, "edge:", 5) == 0 &&
                   quoted(line, "sourcename:", a, sizeof a) &&
                   quoted(line, "targetname:", b, sizeof b)) {
            if (nedges == MAXE) {
                fprintf(stderr, "stack_usage: too many calls\n");
                exit(2);
            }
            esrc[nedges] = node_index(a);
            edst[nedges] = node_index(b);
            ++nedges;
        }
    }
    fclose(fp);
}

static long worst(int i)
{
    long best = 0;
    int e;
    if (state_[i] == 2) {
        return memo[i];
    }
    if (state_[i] == 1) {
        fprintf(stderr, "stack_usage: recursion through %s\n", name[i]);
        exit(2);
    }
    state_[i] = 1;
    for (e = 0; e < nedges; ++e) {
        if (esrc[e] == i) {
            long w = worst(edst[e]);
            best = w > best ? w : best;
        }
    }
    state_[i] = 2;
    memo[i] = (frame[i] > 0 ? frame[i] : 0) + best;
    return memo[i];
}

static void externals(int i, char *seen)
{
    int e;
    for (e = 0; e < nedges; ++e) {
        if (esrc[e] == i) {
            int d = edst[e];
            if (frame[d] < 0) {
                seen[d] = 1;
            } else {
                externals(d, seen);
            }
        }
    }
}

int main(int argc, char **argv)
{
    long limit;
    int i, k, passed = 0, failed = 0;
    if (argc < 3) {
        fprintf(stderr, "usage: stack_usage LIMIT FILE.ci ...\n");
        return 2;
    }
    limit = strtol(argv[1], NULL, 10);
    for (k = 2; k < argc; ++k) {
        load(argv[k]);
    }
    printf("%-28s %8s  %s\n", "entry point", "stack B", "calls outside the runtime");
    for (i = 0; i < nnodes; ++i) {
        char seen[MAXN] = {0};
        int j, first = 1;
        long w;
        if (strncmp(name[i], "aef_", 4) != 0 || frame[i] < 0) {
            continue;
        }
        w = worst(i);
        externals(i, seen);
        printf("%-28s %8ld  ", name[i], w);
        for (j = 0; j < nnodes; ++j) {
            if (seen[j]) {
                printf("%s%s", first ? "" : " ", name[j]);
                first = 0;
            }
        }
        printf("%s\n", first ? "-" : "");
        if (w <= limit) {
            ++passed;
        } else {
            ++failed;
        }
    }
    printf("stack: %d passed, %d failed (limit %ld B, own code)\n", passed, failed,
           limit);
    return failed == 0 && passed > 0 ? 0 : 1;
}
