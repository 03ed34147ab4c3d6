/* aefin offline: the [rfa] section (aefin/io/case_rfa.h). */
#include "aefin/io/case_rfa.h"

#include <ini.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "aefin/io/ini_keys.h"
#include "aefin/io/ini_lines.h"
#include "aefin/rt/config.h"

enum { K_MAXL, K_LAGS, K_TARGET, K_OPT, K_KEX, K_WK, NKEYS };

static const aef_ini_key_t keys[NKEYS] = {
    {"rfa", "max_lags", AEF_UNIT_NONE, 0, 1, (double)AEF_MAX_LAGS},
    {"rfa", "lags", AEF_UNIT_NONE, 0, 0, 0.0},
    {"rfa", "target", AEF_UNIT_NONE, 0, 1, 0.01},
    {"rfa", "optimize", AEF_UNIT_NONE, 0, 0, 1.0},
    {"rfa", "exact_k", AEF_UNIT_NONE, 0, 0, 0.0},
    {"rfa", "weight_k", AEF_UNIT_NONE, 0, 0, 0.0},
};

static const char *const kinds[2] = {"roger", "minstate"};
static const char *const a2s[3] = {"free", "zero", "apparent"};

typedef struct ctx {
    double v[NKEYS];
    unsigned char given[NKEYS];
    int kind, a2;
    char msg[256];
} ctx_t;

static int handler(void *user, const char *section, const char *name, const char *value)
{
    ctx_t *c = user;
    if (strcmp(section, "rfa") == 0 && strcmp(name, "method") == 0) {
        c->kind = aef_ini_word(value, kinds, 2);
        if (c->kind < 0) {
            snprintf(c->msg, sizeof c->msg, "[rfa] method: '%s' is not minstate or roger", value);
            return 0;
        }
        return 1;
    }
    if (strcmp(section, "rfa") == 0 && strcmp(name, "a2") == 0) {
        c->a2 = aef_ini_word(value, a2s, 3);
        if (c->a2 < 0) {
            snprintf(c->msg, sizeof c->msg, "[rfa] a2: '%s' is not free, zero or apparent", value);
            return 0;
        }
        return 1;
    }
    return aef_ini_key_set(keys, NKEYS, section, name, value, c->v, c->given, c->msg,
                           sizeof c->msg) != 0;
}

aef_status_t aef_case_rfa_load(const char *path, aef_case_rfa_t *o, char *err, size_t err_len)
{
    ctx_t c;
    unsigned i;
    aef_status_t st;
    if (path == NULL || o == NULL || err == NULL) {
        return AEF_ERR_NULL;
    }
    memset(&c, 0, sizeof c);
    c.kind = 1;
    st = aef_ini_outcome(path, aef_ini_parse(path, handler, &c, c.msg, sizeof c.msg), c.msg, err, err_len);
    if (st != AEF_OK) {
        return st;
    }
    (void)aef_ini_keys_finish(keys, NKEYS, c.v, c.given);
    for (i = 0; i < NKEYS; ++i) {
        const int flag = i == K_OPT || i == K_WK;
        const int whole = flag || i == K_MAXL || i == K_LAGS;
        const double hi = flag ? 1.0 : (double)AEF_RFA_MAX_LAGS;
        if (whole && (c.v[i] != floor(c.v[i]) || c.v[i] > hi)) {
            snprintf(err, err_len, "%s:%d: [rfa] %s: must be a whole number 0..%g", path,
                     aef_ini_line_of(path, "rfa", keys[i].name), keys[i].name, hi);
            return AEF_ERR_PARSE;
        }
    }
    o->kind = (aef_rfa_kind_t)c.kind;
    o->max_lags = (unsigned)c.v[K_MAXL];
    o->lags = (unsigned)c.v[K_LAGS];
    o->target = c.v[K_TARGET];
    o->optimize = (int)c.v[K_OPT];
    o->exact_k = c.v[K_KEX];
    o->a2 = c.a2;
    o->weight_k = (int)c.v[K_WK];
    return AEF_OK;
}
