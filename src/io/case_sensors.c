/* aefin offline: the [sensors] section (aefin/io/case_sensors.h). */
#include "aefin/io/case_sensors.h"

#include <ctype.h>
#include <stdio.h>
#include <string.h>

#include "aefin/io/ini_keys.h"
#include "aefin/io/ini_lines.h"
#include "aefin/io/units.h"

typedef struct ctx {
    aef_case_sensors_t *out;
    unsigned char given[3]; /* encoder, motor, joint */
    char msg[256];
} ctx_t;

static int valid_name(const char *s)
{
    size_t i, n = strlen(s);
    if (n == 0 || n >= AEF_CASE_SENSOR_NAME) {
        return 0;
    }
    for (i = 0; i < n; ++i) {
        if (!isalnum((unsigned char)s[i]) && s[i] != '_') {
            return 0;
        }
    }
    return 1;
}

/* accel.NAME = x, y[, up|down] */
static int accel(ctx_t *c, const char *name, const char *value)
{
    static const char *const sides[2] = {"up", "down"};
    aef_case_sensors_t *o = c->out;
    const char *p = value;
    char item[64], why[160];
    unsigned k, n = 0;
    double xy[2] = {0.0, 0.0};
    int r, side = 0;
    if (!valid_name(name)) {
        snprintf(c->msg, sizeof c->msg,
                 "[sensors] accel.%s: the name wants 1 to %d letters, digits or '_'", name,
                 AEF_CASE_SENSOR_NAME - 1);
        return 0;
    }
    for (k = 0; k < o->n_accel; ++k) {
        if (strcmp(o->accel_name[k], name) == 0) {
            snprintf(c->msg, sizeof c->msg, "[sensors] accel.%s: given twice", name);
            return 0;
        }
    }
    if (o->n_accel == AEF_CASE_MAX_ACCEL) {
        snprintf(c->msg, sizeof c->msg, "[sensors] accel.%s: at most %d accelerometers", name,
                 AEF_CASE_MAX_ACCEL);
        return 0;
    }
    while ((r = aef_ini_item(&p, item, sizeof item)) != 0) {
        if (r < 0 || n == 3) {
            snprintf(c->msg, sizeof c->msg, "[sensors] accel.%s: want x, y[, up|down]", name);
            return 0;
        }
        if (n == 2) {
            side = aef_ini_word(item, sides, 2);
            if (side < 0) {
                snprintf(c->msg, sizeof c->msg,
                         "[sensors] accel.%s: '%s' is not up or down (the axis: +z or -z)",
                         name, item);
                return 0;
            }
        } else if (aef_unit_parse(item, AEF_UNIT_LENGTH, &xy[n], why, sizeof why) != AEF_OK) {
            snprintf(c->msg, sizeof c->msg, "[sensors] accel.%s: '%s': %s", name, item, why);
            return 0;
        }
        ++n;
    }
    if (n < 2) {
        snprintf(c->msg, sizeof c->msg, "[sensors] accel.%s: want x, y[, up|down]", name);
        return 0;
    }
    snprintf(o->accel_name[o->n_accel], AEF_CASE_SENSOR_NAME, "%s", name);
    o->accel_xy[o->n_accel][0] = xy[0];
    o->accel_xy[o->n_accel][1] = xy[1];
    o->accel_sign[o->n_accel] = side == 1 ? -1.0 : 1.0;
    ++o->n_accel;
    return 1;
}

static int handler(void *user, const char *section, const char *name, const char *value)
{
    static const char *const flags[3] = {"encoder", "motor", "joint"};
    static const char *const yes_no[2] = {"no", "yes"};
    ctx_t *c = user;
    int f, v;
    if (strcmp(section, "sensors") != 0) {
        return 1; /* another reader's */
    }
    if (strncmp(name, "accel.", 6) == 0) {
        return accel(c, name + 6, value);
    }
    f = aef_ini_word(name, flags, 3);
    if (f < 0) {
        snprintf(c->msg, sizeof c->msg,
                 "[sensors] %s: unknown key (accel.NAME, encoder, motor, joint)", name);
        return 0;
    }
    if (c->given[f]) {
        snprintf(c->msg, sizeof c->msg, "[sensors] %s: given twice", name);
        return 0;
    }
    v = aef_ini_word(value, yes_no, 2);
    if (v < 0) {
        snprintf(c->msg, sizeof c->msg, "[sensors] %s: '%s' is not yes or no", name, value);
        return 0;
    }
    c->given[f] = 1;
    *(f == 0 ? &c->out->encoder : f == 1 ? &c->out->motor : &c->out->joint) = v;
    return 1;
}

aef_status_t aef_case_sensors_load(const char *path, aef_case_sensors_t *o, char *err,
                                   size_t err_len)
{
    ctx_t c;
    if (path == NULL || o == NULL || err == NULL) {
        return AEF_ERR_NULL;
    }
    memset(&c, 0, sizeof c);
    memset(o, 0, sizeof *o);
    c.out = o;
    return aef_ini_outcome(path, aef_ini_parse(path, handler, &c, c.msg, sizeof c.msg), c.msg,
                           err, err_len);
}
