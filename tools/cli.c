/* Helpers shared by the `aefin` subcommands (see cli.h). */
#include "cli.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

int aef_cli_quiet = 0;
double aef_cli_max_memory = AEF_CLI_MAX_MEMORY_GB * 1073741824.0;

int aef_cli_budget(const char *cmd, const char *what, double bytes)
{
    if (!(bytes > aef_cli_max_memory)) {
        return 0;
    }
    aef_cli_error(cmd, "%s: needs about %.3g GiB, above the limit of %.3g GiB (aefin "
                       "--max-memory GB raises it)",
                  what, bytes / 1073741824.0, aef_cli_max_memory / 1073741824.0);
    return 1;
}

/* The folder a command writes into and the one its messages name
 * (aef_cli_shown_dir). */
static const char *working_dir, *shown_dir;

void aef_cli_shown_dir(const char *working, const char *shown)
{
    working_dir = working;
    shown_dir = shown;
}

/* "aefin CMD: " PREFIX and the message on stderr, with the working folder
 * named as the shown one. */
static void say(const char *cmd, const char *prefix, const char *fmt, va_list ap)
{
    char buf[4096];
    const int len = vsnprintf(buf, sizeof buf, fmt, ap);
    const char *at = buf, *hit;
    fprintf(stderr, "aefin %s: %s", cmd, prefix);
    if (len >= 0 && working_dir != NULL && shown_dir != NULL && working_dir[0] != '\0') {
        const size_t wn = strlen(working_dir);
        while ((hit = strstr(at, working_dir)) != NULL) {
            fwrite(at, 1, (size_t)(hit - at), stderr);
            fputs(shown_dir, stderr);
            at = hit + wn;
        }
    }
    fputs(at, stderr);
    if (len >= (int)sizeof buf) {
        fputs("...", stderr);
    }
    fputc('\n', stderr);
}

void aef_cli_progress(const char *cmd, const char *fmt, ...)
{
    va_list ap;
    if (aef_cli_quiet) {
        return;
    }
    va_start(ap, fmt);
    say(cmd, "", fmt, ap);
    va_end(ap);
}

void aef_cli_error(const char *cmd, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    say(cmd, "error: ", fmt, ap);
    va_end(ap);
}

/* Is text an option ("-o", "--time") rather than a value ("-5", "-.5")? */
static int is_option(const char *text)
{
    return text[0] == '-' && text[1] != '\0' && !isdigit((unsigned char)text[1]) &&
           text[1] != '.';
}

/* "NAME: missing value" (before the option that followed it). */
static void missing(const char *cmd, const char *name, const char *text)
{
    if (text != NULL) {
        aef_cli_error(cmd, "%s: missing value (the next argument is the option '%s')", name,
                      text);
    } else {
        aef_cli_error(cmd, "%s: missing value", name);
    }
}

int aef_cli_double(const char *cmd, const char *name, const char *text,
                   double lo, double hi, double *value)
{
    char *end;
    double v;
    if (text == NULL || is_option(text)) {
        missing(cmd, name, text);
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
    *n = 0;
    if (text == NULL || is_option(text)) {
        missing(cmd, name, text);
        return 1;
    }
    if (strlen(text) >= sizeof buf) {
        aef_cli_error(cmd, "%s: a list longer than %u characters", name,
                      (unsigned)sizeof buf - 1);
        return 1;
    }
    snprintf(buf, sizeof buf, "%s", text);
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

void aef_cli_file_error(const char *cmd, const char *path, aef_status_t st, const char *why,
                        const char *maker)
{
    if (st == AEF_ERR_IO) {
        aef_cli_error(cmd, "%s: cannot read it (run aefin %s first)", path, maker);
    } else if (st == AEF_ERR_PARSE && why != NULL && why[0] != '\0') {
        aef_cli_error(cmd, "%s", why); /* a text form's message names the file and the line */
    } else if (st == AEF_ERR_RANGE && why != NULL && why[0] != '\0') {
        aef_cli_error(cmd, "%s: %s (impossible contents: not a file aefin %s wrote, or "
                           "changed since)",
                      path, why, maker);
    } else {
        aef_cli_error(cmd, "%s: %s (regenerate it with aefin %s)", path, aef_status_str(st),
                      maker);
    }
}

int aef_cli_int(const char *cmd, const char *name, const char *text, long lo,
                long hi, long *value)
{
    char *end;
    long v;
    if (text == NULL || is_option(text)) {
        missing(cmd, name, text);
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

unsigned aef_cli_largest(const unsigned *v, unsigned n)
{
    unsigned i, b = 0;
    for (i = 1; i < n; ++i) {
        b = v[i] > v[b] ? i : b;
    }
    return b;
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
