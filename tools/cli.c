/* Helpers shared by the `aefin` subcommands (see cli.h). */
#include "cli.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

int aef_cli_quiet = 0;

void aef_cli_progress(const char *cmd, const char *fmt, ...)
{
    va_list ap;
    if (aef_cli_quiet) {
        return;
    }
    fprintf(stderr, "aefin %s: ", cmd);
    va_start(ap, fmt);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fputc('\n', stderr);
}

void aef_cli_error(const char *cmd, const char *fmt, ...)
{
    va_list ap;
    fprintf(stderr, "aefin %s: error: ", cmd);
    va_start(ap, fmt);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fputc('\n', stderr);
}

int aef_cli_double(const char *cmd, const char *name, const char *text,
                   double lo, double hi, double *value)
{
    char *end;
    double v;
    if (text == NULL) {
        aef_cli_error(cmd, "%s: missing value", name);
        return 1;
    }
    errno = 0;
    v = strtod(text, &end);
    if (end == text || *end != '\0' || errno != 0 || !isfinite(v)) {
        aef_cli_error(cmd, "%s: '%s' is not a finite number", name, text);
        return 1;
    }
    if (v < lo || v > hi) {
        aef_cli_error(cmd, "%s: %g is outside [%g, %g]", name, v, lo, hi);
        return 1;
    }
    *value = v;
    return 0;
}

int aef_cli_list(const char *cmd, const char *name, const char *text, double lo,
                 double hi, unsigned max, double *out, unsigned *n)
{
    char buf[1024], *tok, *save = NULL;
    snprintf(buf, sizeof buf, "%s", text);
    *n = 0;
    for (tok = strtok_r(buf, ",", &save); tok != NULL; tok = strtok_r(NULL, ",", &save)) {
        if (*n == max) {
            aef_cli_error(cmd, "%s: more than %u values", name, max);
            return 1;
        }
        if (aef_cli_double(cmd, name, tok, lo, hi, &out[*n])) {
            return 1;
        }
        ++*n;
    }
    if (*n == 0) {
        aef_cli_error(cmd, "%s: no value", name);
        return 1;
    }
    return 0;
}

int aef_cli_int(const char *cmd, const char *name, const char *text, long lo,
                long hi, long *value)
{
    char *end;
    long v;
    if (text == NULL) {
        aef_cli_error(cmd, "%s: missing value", name);
        return 1;
    }
    errno = 0;
    v = strtol(text, &end, 10);
    if (end == text || *end != '\0' || errno != 0) {
        aef_cli_error(cmd, "%s: '%s' is not an integer", name, text);
        return 1;
    }
    if (v < lo || v > hi) {
        aef_cli_error(cmd, "%s: %ld is outside [%ld, %ld]", name, v, lo, hi);
        return 1;
    }
    *value = v;
    return 0;
}

char *aef_cli_join(const char *dir, const char *name)
{
    size_t n = strlen(dir) + strlen(name) + 2;
    char *p = malloc(n);
    if (p != NULL) {
        snprintf(p, n, "%s/%s", dir, name);
    }
    return p;
}

double aef_cli_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int aef_cli_integrator(const char *cmd, const char *text, int run[2])
{
    run[0] = strcmp(text, "runtime") == 0 || strcmp(text, "both") == 0;
    run[1] = strcmp(text, "cvode") == 0 || strcmp(text, "both") == 0;
    if (!run[0] && !run[1]) {
        aef_cli_error(cmd, "--integrator: runtime, cvode or both, not '%s'", text);
        return 1;
    }
    return 0;
}
