/* aefin offline: the actuator sections of a case file (aefin/io/case_actuator.h). */
#include "aefin/io/case_actuator.h"

#include <ini.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "aefin/actuator/actuator_fit.h"
#include "aefin/io/ini_keys.h"
#include "aefin/io/ini_lines.h"
#include "aefin/io/units.h"

/* The numeric keys: [actuator] by drive-train field (aefin/actuator/actuator_fit.h
 * numbering), then [sweep]. */
typedef aef_ini_key_t num_key_t;

#define NTRAIN AEF_DT_NPARAM
static const num_key_t keys[] = {
    {"actuator", "Jm", AEF_UNIT_INERTIA, 1, 1, 0.0},
    {"actuator", "Cm", AEF_UNIT_ROT_DAMP, 0, 0, 0.0},
    {"actuator", "Km", AEF_UNIT_ROT_STIFF, 0, 0, 0.0},
    {"actuator", "J1", AEF_UNIT_INERTIA, 0, 0, 0.0},
    {"actuator", "N1", AEF_UNIT_NONE, 1, 1, 0.0},
    {"actuator", "k1", AEF_UNIT_ROT_STIFF, 1, 1, 0.0},
    {"actuator", "c1", AEF_UNIT_ROT_DAMP, 0, 0, 0.0},
    {"actuator", "J2", AEF_UNIT_INERTIA, 0, 0, 0.0},
    {"actuator", "N2", AEF_UNIT_NONE, 1, 1, 0.0},
    {"actuator", "k", AEF_UNIT_ROT_STIFF, 1, 1, 0.0},
    {"actuator", "freeplay", AEF_UNIT_ANGLE, 0, 0, 0.0},
    {"actuator", "JL", AEF_UNIT_INERTIA, 1, 1, 0.0},
    {"actuator", "CL", AEF_UNIT_ROT_DAMP, 0, 0, 0.0},
    {"actuator", "KL", AEF_UNIT_ROT_STIFF, 0, 0, 0.0},
    /* the tests */
    {"sweep", "lever_arm", AEF_UNIT_LENGTH, 1, 1, 0.0},
    {"sweep", "duration", AEF_UNIT_TIME, 0, 1, 10.0},
    {"sweep", "fs", AEF_UNIT_FREQ, 0, 1, 2048.0},
    {"sweep", "noise_force", AEF_UNIT_FORCE, 0, 0, 0.2},
    {"sweep", "noise_angle", AEF_UNIT_ANGLE, 0, 0, 5e-6},
    {"sweep", "seed", AEF_UNIT_NONE, 0, 0, 1.0},
    {"identify", "bounds", AEF_UNIT_NONE, 0, 1, 100.0},
};
#define NKEYS (sizeof keys / sizeof keys[0])

typedef struct ctx {
    double v[NKEYS];
    unsigned char given[NKEYS];
    int have_actuator, have_tests, have_unknowns, log;
    aef_case_actuator_t *out;
    char dir[AEF_CASE_PATH_MAX]; /* the case file's folder with its '/', or "" */
    size_t dir_len;
    char msg[256];
} ctx_t;

/* "F0-F1 Hz FORCE, ..." */
static int parse_tests(ctx_t *c, const char *value)
{
    const char *p = value;
    aef_case_actuator_t *o = c->out;
    char item[128];
    int r;
    o->ntests = 0;
    while ((r = aef_ini_item(&p, item, sizeof item)) != 0) {
        char fu[32], why[160];
        double f0, f1, force;
        int used = 0;
        if (r < 0 || o->ntests == AEF_CASE_MAX_TESTS) {
            snprintf(c->msg, sizeof c->msg, "[sweep] tests: too long a list (at most %d tests)",
                     AEF_CASE_MAX_TESTS);
            return 0;
        }
        if (sscanf(item, " %lf - %lf %31s %n", &f0, &f1, fu, &used) != 3 || strcmp(fu, "Hz") != 0 ||
            !(f0 > 0.0) || !(f1 > f0) ||
            aef_unit_parse(item + used, AEF_UNIT_FORCE, &force, why, sizeof why) != AEF_OK ||
            !(force > 0.0)) {
            snprintf(c->msg, sizeof c->msg,
                     "[sweep] tests: '%s' is not 'F0-F1 Hz FORCE' (0 < F0 < F1, FORCE > 0, e.g. "
                     "5-500 Hz 23 kgf)",
                     item);
            return 0;
        }
        o->f0[o->ntests] = f0;
        o->f1[o->ntests] = f1;
        o->force[o->ntests] = force;
        ++o->ntests;
    }
    c->have_tests = o->ntests > 0;
    return 1;
}

/* "a.csv, b.csv" -> records, relative to the case file's folder. */
static int parse_records(ctx_t *c, const char *value)
{
    aef_case_actuator_t *o = c->out;
    const char *p = value;
    char item[AEF_CASE_PATH_MAX];
    int r;
    o->nrecords = 0;
    while ((r = aef_ini_item(&p, item, sizeof item)) != 0) {
        const size_t len = r > 0 ? strlen(item) : 0;
        const size_t at = r > 0 && item[0] == '/' ? 0 : c->dir_len;
        if (r > 0 && len == 0) {
            snprintf(c->msg, sizeof c->msg, "[sweep] records: an empty name in the list");
            return 0;
        }
        if (r < 0 || o->nrecords == AEF_CASE_MAX_TESTS || at + len >= AEF_CASE_PATH_MAX) {
            snprintf(c->msg, sizeof c->msg,
                     "[sweep] records: too many or too long names (at most %d, of %d bytes "
                     "with the case's folder)",
                     AEF_CASE_MAX_TESTS, AEF_CASE_PATH_MAX - 1);
            return 0;
        }
        memcpy(o->records[o->nrecords], c->dir, at);
        memcpy(o->records[o->nrecords] + at, item, len + 1);
        ++o->nrecords;
    }
    return 1;
}

/* "Jm Cm ..." -> mask */
static int parse_unknowns(ctx_t *c, const char *value)
{
    char buf[256], *tok, *save = NULL;
    unsigned mask = 0;
    if (strlen(value) >= sizeof buf) {
        snprintf(c->msg, sizeof c->msg, "[identify] unknowns: too long");
        return 0;
    }
    strcpy(buf, value);
    for (tok = strtok_r(buf, " \t", &save); tok != NULL; tok = strtok_r(NULL, " \t", &save)) {
        unsigned i;
        for (i = 0; i < NTRAIN && strcmp(keys[i].name, tok) != 0; ++i) {
        }
        if (i == NTRAIN) {
            snprintf(c->msg, sizeof c->msg, "[identify] unknowns: '%s' is not an [actuator] key",
                     tok);
            return 0;
        }
        mask |= 1u << i;
    }
    c->out->fit_mask = mask;
    c->have_unknowns = 1;
    return mask != 0 || (snprintf(c->msg, sizeof c->msg, "[identify] unknowns: empty"), 0);
}

static int handler(void *user, const char *section, const char *name, const char *value)
{
    ctx_t *c = user;
    if (strcmp(section, "actuator") != 0 && strcmp(section, "sweep") != 0 &&
        strcmp(section, "identify") != 0) {
        return 1; /* another reader's */
    }
    c->have_actuator |= strcmp(section, "actuator") == 0;
    if (strcmp(section, "sweep") == 0 && strcmp(name, "tests") == 0) {
        return parse_tests(c, value);
    }
    if (strcmp(section, "sweep") == 0 && strcmp(name, "records") == 0) {
        return parse_records(c, value);
    }
    if (strcmp(section, "sweep") == 0 && strcmp(name, "sweep") == 0) {
        if (strcmp(value, "linear") != 0 && strcmp(value, "log") != 0) {
            snprintf(c->msg, sizeof c->msg, "[sweep] sweep: '%s' is not linear or log", value);
            return 0;
        }
        c->log = strcmp(value, "log") == 0;
        return 1;
    }
    if (strcmp(section, "identify") == 0 && strcmp(name, "unknowns") == 0) {
        return parse_unknowns(c, value);
    }
    return aef_ini_key_set(keys, NKEYS, section, name, value, c->v, c->given, c->msg,
                           sizeof c->msg) == 1;
}

aef_status_t aef_case_actuator_load(const char *path, aef_case_actuator_t *out, char *err,
                                    size_t err_len)
{
    ctx_t *c;
    size_t i;
    int rc;
    aef_status_t st = AEF_OK;
    if (path == NULL || out == NULL || err == NULL) {
        return AEF_ERR_NULL;
    }
    c = calloc(1, sizeof *c);
    if (c == NULL) {
        return AEF_ERR_NOMEM;
    }
    memset(out, 0, sizeof *out);
    c->out = out;
    {
        const char *slash = strrchr(path, '/');
        c->dir_len = slash != NULL ? (size_t)(slash - path) + 1 : 0;
        if (c->dir_len < sizeof c->dir) {
            memcpy(c->dir, path, c->dir_len);
        } else {
            c->dir_len = sizeof c->dir; /* a relative record cannot fit: parse_records says so */
        }
    }
    rc = aef_ini_parse(path, handler, c, c->msg, sizeof c->msg);
    st = aef_ini_outcome(path, rc, c->msg, err, err_len);
    if (st != AEF_OK) {
        free(c);
        return st;
    }
    if (!c->have_actuator) {
        snprintf(err, err_len, "%s: no [actuator] section", path);
        free(c);
        return AEF_ERR_RANGE;
    }
    i = aef_ini_keys_finish(keys, NKEYS, c->v, c->given);
    if (i > 0) {
        aef_ini_missing(path, keys[i - 1].section, keys[i - 1].name,
                        aef_unit_si(keys[i - 1].kind), err, err_len);
        free(c);
        return AEF_ERR_PARSE;
    }
    for (i = 0; i < NTRAIN; ++i) {
        aef_dt_param_set(&out->train, (unsigned)i, c->v[i]);
    }
    if (!c->have_tests) {
        snprintf(err, err_len, "%s: [sweep] tests: missing (e.g. 5-500 Hz 23 kgf, ...)", path);
        free(c);
        return AEF_ERR_PARSE;
    }
    out->arm = c->v[NTRAIN];
    out->duration = c->v[NTRAIN + 1];
    out->fs = c->v[NTRAIN + 2];
    out->noise_force = c->v[NTRAIN + 3];
    out->noise_angle = c->v[NTRAIN + 4];
    out->seed = (unsigned long)c->v[NTRAIN + 5];
    out->bound_factor = c->v[NTRAIN + 6];
    out->log = c->log;
    if (!c->have_unknowns) {
        out->fit_mask = (1u << 0) | (1u << 1) | (1u << 2) | (1u << 9) | (1u << 11) | (1u << 12);
    }
    for (i = 0; i < out->ntests && st == AEF_OK; ++i) {
        if (!(out->fs > 2.0 * out->f1[i])) {
            snprintf(err, err_len, "%s:%d: [sweep] fs: must exceed twice the highest sweep "
                                   "frequency (%g Hz)",
                     path, aef_ini_line_of(path, "sweep", "fs"), out->f1[i]);
            st = AEF_ERR_PARSE;
        }
    }
    if (st == AEF_OK && out->nrecords != 0 && out->nrecords != out->ntests) {
        snprintf(err, err_len, "%s:%d: [sweep] records: %u files for %u tests (one per test)",
                 path, aef_ini_line_of(path, "sweep", "records"), out->nrecords, out->ntests);
        st = AEF_ERR_PARSE;
    }
    if (st == AEF_OK && !(out->bound_factor > 1.0)) {
        snprintf(err, err_len, "%s:%d: [identify] bounds: must be > 1", path,
                 aef_ini_line_of(path, "identify", "bounds"));
        st = AEF_ERR_PARSE;
    }
    free(c);
    return st;
}
