/* aefin offline: the [run] section (aefin/io/case_run.h). */
#include "aefin/io/case_run.h"

#include <ini.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "aefin/io/ini_keys.h"
#include "aefin/io/ini_lines.h"
#include "aefin/io/units.h"

enum {
    K_FP, K_DT, K_SIMU, K_SIMT, K_SWA, K_SWB, K_SWN, K_SWT, K_CHA, K_CHB, K_CHN, K_CHT, NKEYS
};

static const aef_ini_key_t keys[NKEYS] = {
    {"run", "freeplay", AEF_UNIT_ANGLE, 0, 0, 0.0},
    {"run", "dt", AEF_UNIT_TIME, 0, 1, 1e-4},
    {"run", "sim_speed", AEF_UNIT_VELOCITY, 0, 0, 0.0},
    {"run", "sim_time", AEF_UNIT_TIME, 0, 1, 8.0},
    {"run", "sweep_from", AEF_UNIT_VELOCITY, 0, 0, 0.0},
    {"run", "sweep_to", AEF_UNIT_VELOCITY, 0, 0, 0.0},
    {"run", "sweep_count", AEF_UNIT_NONE, 0, 1, 10.0},
    {"run", "sweep_time", AEF_UNIT_TIME, 0, 1, 8.0},
    {"run", "check_from", AEF_UNIT_VELOCITY, 0, 0, 0.0},
    {"run", "check_to", AEF_UNIT_VELOCITY, 0, 0, 0.0},
    {"run", "check_count", AEF_UNIT_NONE, 0, 1, 4.0},
    {"run", "check_time", AEF_UNIT_TIME, 0, 1, 2.0},
};

typedef struct ctx {
    double v[NKEYS];
    unsigned char given[NKEYS];
    aef_case_run_t *out;
    char msg[256];
} ctx_t;

/* "4.9 kN*m/rad, 8.2 kN*m/rad, ..." */
static int parse_kt(ctx_t *c, const char *value)
{
    const char *p = value;
    aef_case_run_t *o = c->out;
    char item[64], why[160];
    int r;
    o->nkt = 0;
    while ((r = aef_ini_item(&p, item, sizeof item)) != 0) {
        double v = 0.0;
        aef_status_t st;
        if (r < 0 || o->nkt == AEF_RUN_MAX_KT) {
            snprintf(c->msg, sizeof c->msg, "[run] k_theta_table: at most %d values",
                     AEF_RUN_MAX_KT);
            return 0;
        }
        st = aef_unit_parse(item, AEF_UNIT_ROT_STIFF, &v, why, sizeof why);
        if (st != AEF_OK || !(v > 0.0)) {
            snprintf(c->msg, sizeof c->msg, "[run] k_theta_table: '%s': %s", item,
                     st != AEF_OK ? why : "want a stiffness > 0");
            return 0;
        }
        o->k_theta[o->nkt++] = v;
    }
    return 1;
}

static int handler(void *user, const char *section, const char *name, const char *value)
{
    ctx_t *c = user;
    if (strcmp(section, "run") == 0 && strcmp(name, "k_theta_table") == 0) {
        return parse_kt(c, value);
    }
    if (strcmp(section, "run") == 0 && strcmp(name, "sweep_amplitudes") == 0) {
        char why[160];
        if (!aef_ini_list(value, AEF_RUN_MAX_AMP, c->out->amplitudes, &c->out->namp, why,
                          sizeof why) ||
            !(c->out->amplitudes[0] > 0.0)) {
            snprintf(c->msg, sizeof c->msg, "[run] sweep_amplitudes: %s",
                     c->out->namp > 0 ? "want values > 0" : why);
            return 0;
        }
        return 1;
    }
    return aef_ini_key_set(keys, NKEYS, section, name, value, c->v, c->given, c->msg,
                           sizeof c->msg) != 0;
}

aef_status_t aef_case_run_load(const char *path, aef_case_run_t *o, char *err, size_t err_len)
{
    ctx_t c;
    aef_status_t st;
    if (path == NULL || o == NULL || err == NULL) {
        return AEF_ERR_NULL;
    }
    memset(&c, 0, sizeof c);
    memset(o, 0, sizeof *o);
    c.out = o;
    st = aef_ini_outcome(path, aef_ini_parse(path, handler, &c, c.msg, sizeof c.msg), c.msg, err, err_len);
    if (st != AEF_OK) {
        return st;
    }
    (void)aef_ini_keys_finish(keys, NKEYS, c.v, c.given); /* none required */
    if (aef_ini_whole(path, keys, c.v, K_SWN, 2, 200, err, err_len) ||
        aef_ini_whole(path, keys, c.v, K_CHN, 2, 50, err, err_len)) {
        return AEF_ERR_PARSE;
    }
    if ((c.v[K_SWB] > 0.0 && !(c.v[K_SWB] > c.v[K_SWA])) ||
        (c.v[K_CHB] > 0.0 && !(c.v[K_CHB] > c.v[K_CHA]))) {
        const int sw = c.v[K_SWB] > 0.0 && !(c.v[K_SWB] > c.v[K_SWA]);
        snprintf(err, err_len, "%s:%d: [run] %s: must exceed %s", path,
                 aef_ini_line_of(path, "run", sw ? "sweep_to" : "check_to"),
                 sw ? "sweep_to" : "check_to", sw ? "sweep_from" : "check_from");
        return AEF_ERR_PARSE;
    }
    o->freeplay = c.v[K_FP];
    o->dt = c.v[K_DT];
    o->sim_speed = c.v[K_SIMU];
    o->sim_time = c.v[K_SIMT];
    o->sweep_from = c.v[K_SWA];
    o->sweep_to = c.v[K_SWB];
    o->sweep_count = (unsigned)c.v[K_SWN];
    o->sweep_time = c.v[K_SWT];
    o->check_from = c.v[K_CHA];
    o->check_to = c.v[K_CHB];
    o->check_count = (unsigned)c.v[K_CHN];
    o->check_time = c.v[K_CHT];
    if (o->namp == 0) {
        o->namp = 1;
        o->amplitudes[0] = 2.0;
    }
    return AEF_OK;
}
