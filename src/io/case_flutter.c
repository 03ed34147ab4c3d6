/* aefin offline: the [flutter] and [lco] sections (aefin/io/case_flutter.h). */
#include "aefin/io/case_flutter.h"

#include <ini.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "aefin/flutter/atmosphere.h"
#include "aefin/io/ini_keys.h"
#include "aefin/io/ini_lines.h"

enum {
    K_RHO, K_ALT, K_UMIN, K_UMAX, K_NU, K_NK, K_G, K_KROOT, K_TOL, K_ITER, K_SWMAX, K_SWN,
    K_MATCHED, K_ALTMAX, K_AMAX, K_NA, NKEYS
};

static const aef_ini_key_t keys[NKEYS] = {
    {"flutter", "density", AEF_UNIT_DENSITY, 0, 1, 1.225},
    {"flutter", "altitude", AEF_UNIT_LENGTH, 0, 0, -1.0},
    {"flutter", "speed_min", AEF_UNIT_VELOCITY, 0, 0, 0.0},
    {"flutter", "speed_max", AEF_UNIT_VELOCITY, 0, 0, 0.0},
    {"flutter", "speed_count", AEF_UNIT_NONE, 0, 1, 200.0},
    {"flutter", "k_count", AEF_UNIT_NONE, 0, 1, 150.0},
    {"flutter", "g_struct", AEF_UNIT_NONE, 0, 0, 0.0},
    {"flutter", "root_stiffness", AEF_UNIT_ROT_STIFF, 0, 0, -1.0},
    {"flutter", "tol", AEF_UNIT_NONE, 0, 1, 0.01},
    {"flutter", "max_iter", AEF_UNIT_NONE, 0, 1, 30.0},
    {"flutter", "sweep_max", AEF_UNIT_NONE, 0, 1, 3.0},
    {"flutter", "sweep_count", AEF_UNIT_NONE, 0, 1, 31.0},
    {"flutter", "matched", AEF_UNIT_NONE, 0, 0, 0.0},
    {"flutter", "altitude_max", AEF_UNIT_LENGTH, 0, 1, 20000.0},
    {"lco", "amplitude_max", AEF_UNIT_NONE, 0, 1, 20.0},
    {"lco", "amplitude_count", AEF_UNIT_NONE, 0, 1, 100.0},
};

typedef struct ctx {
    double v[NKEYS];
    unsigned char given[NKEYS];
    char msg[256];
} ctx_t;

static int handler(void *user, const char *section, const char *name, const char *value)
{
    ctx_t *c = user;
    const int r = aef_ini_key_set(keys, NKEYS, section, name, value, c->v, c->given, c->msg,
                                  sizeof c->msg);
    return r != 0; /* -1: another reader's section */
}

aef_status_t aef_case_flutter_load(const char *path, aef_case_flutter_t *o, char *err,
                                   size_t err_len)
{
    ctx_t c;
    int rc;
    aef_status_t st;
    if (path == NULL || o == NULL || err == NULL) {
        return AEF_ERR_NULL;
    }
    memset(&c, 0, sizeof c);
    rc = aef_ini_parse(path, handler, &c, c.msg, sizeof c.msg);
    st = aef_ini_outcome(path, rc, c.msg, err, err_len);
    if (st != AEF_OK) {
        return st;
    }
    (void)aef_ini_keys_finish(keys, NKEYS, c.v, c.given); /* nothing is required */
    if (c.given[K_RHO] && c.given[K_ALT]) {
        snprintf(err, err_len, "%s:%d: [flutter] altitude: density is given too (one or the other)",
                 path, aef_ini_line_of(path, "flutter", "altitude"));
        return AEF_ERR_PARSE;
    }
    /* speeds: each solves the p-k of every mode; past 20000 a sweep takes
     * minutes and writes tens of MB (a finer sweep: a narrower range) */
    if (aef_ini_whole(path, keys, c.v, K_NU, 2, 20000, err, err_len) ||
        aef_ini_whole(path, keys, c.v, K_NK, 10, 100000, err, err_len) ||
        aef_ini_whole(path, keys, c.v, K_ITER, 1, 63, err, err_len) ||
        aef_ini_whole(path, keys, c.v, K_SWN, 2, 10000, err, err_len) ||
        aef_ini_whole(path, keys, c.v, K_MATCHED, 0, 1, err, err_len) ||
        aef_ini_whole(path, keys, c.v, K_NA, 2, 4096, err, err_len)) {
        return AEF_ERR_PARSE;
    }
    if (c.given[K_UMAX] && !(c.v[K_UMAX] > c.v[K_UMIN])) {
        snprintf(err, err_len, "%s:%d: [flutter] speed_max: must exceed speed_min", path,
                 aef_ini_line_of(path, "flutter", "speed_max"));
        return AEF_ERR_PARSE;
    }
    if (!(c.v[K_AMAX] > 1.0)) {
        snprintf(err, err_len, "%s:%d: [lco] amplitude_max: must be > 1", path,
                 aef_ini_line_of(path, "lco", "amplitude_max"));
        return AEF_ERR_PARSE;
    }
    o->rho = c.v[K_RHO];
    o->altitude = c.given[K_ALT] ? c.v[K_ALT] : -1.0;
    if (c.given[K_ALT]) {
        aef_atmosphere_t at;
        if (aef_atmosphere(c.v[K_ALT], &at) != AEF_OK) {
            snprintf(err, err_len, "%s:%d: [flutter] altitude: must be 0..32000 m", path,
                     aef_ini_line_of(path, "flutter", "altitude"));
            return AEF_ERR_PARSE;
        }
        o->rho = at.rho;
    }
    o->speed_min = c.v[K_UMIN];
    o->speed_max = c.v[K_UMAX];
    o->speed_count = (unsigned)c.v[K_NU];
    o->k_count = (unsigned)c.v[K_NK];
    o->g_struct = c.v[K_G];
    o->root_stiffness = c.given[K_KROOT] ? c.v[K_KROOT] : -1.0;
    o->tol = c.v[K_TOL];
    o->max_iter = (unsigned)c.v[K_ITER];
    o->sweep_max = c.v[K_SWMAX];
    o->sweep_count = (unsigned)c.v[K_SWN];
    o->matched = (int)c.v[K_MATCHED];
    o->altitude_max = c.v[K_ALTMAX];
    o->amplitude_max = c.v[K_AMAX];
    o->amplitude_count = (unsigned)c.v[K_NA];
    if (o->matched && !(o->altitude_max <= 32000.0)) {
        snprintf(err, err_len, "%s:%d: [flutter] altitude_max: must be <= 32000 m", path,
                 aef_ini_line_of(path, "flutter", "altitude_max"));
        return AEF_ERR_PARSE;
    }
    return AEF_OK;
}
