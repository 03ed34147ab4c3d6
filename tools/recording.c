/* `aefin sim --record`: recordings with noise (recording.h). */
#include "recording.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "aefin/io/csv.h"
#include "aefin/rt/sensors.h"
#include "aefin/rt/ssm.h"

void aef_gauss_seed(aef_gauss_t *g, unsigned long seed)
{
    g->s = 0x9E3779B97F4A7C15ull ^ (unsigned long long)seed;
    if (g->s == 0) {
        g->s = 1;
    }
    g->have = 0;
}

/* uniform in (0, 1) */
static double uniform(aef_gauss_t *g)
{
    unsigned long long x = g->s;
    x ^= x >> 12;
    x ^= x << 25;
    x ^= x >> 27;
    g->s = x;
    return ((double)((x * 0x2545F4914F6CDD1Dull) >> 11) + 0.5) / 9007199254740992.0;
}

double aef_gauss_next(aef_gauss_t *g)
{
    double r, a;
    if (g->have) {
        g->have = 0;
        return g->spare;
    }
    r = sqrt(-2.0 * log(uniform(g)));
    a = 6.283185307179586 * uniform(g);
    g->spare = r * sin(a);
    g->have = 1;
    return r * cos(a);
}

aef_status_t aef_record_noise(aef_input_series_t *in, double T, double dt,
                              const aef_record_opts_t *o)
{
    const double step = o->band > 0.0 && 0.5 / o->band > dt ? 0.5 / o->band : dt;
    const size_t n = (size_t)(T / step) + 2;
    double *t = malloc(n * sizeof *t), *u = malloc(n * AEF_MAX_INPUTS * sizeof *u);
    aef_gauss_t g;
    size_t k;
    if (t == NULL || u == NULL) {
        free(t);
        free(u);
        return AEF_ERR_NOMEM;
    }
    aef_gauss_seed(&g, o->seed);
    for (k = 0; k < n; ++k) {
        t[k] = (double)k * step;
        if (in->n > 0) {
            aef_input_at(t[k], u + k * AEF_MAX_INPUTS, in);
        } else {
            memset(u + k * AEF_MAX_INPUTS, 0, AEF_MAX_INPUTS * sizeof *u);
        }
        u[k * AEF_MAX_INPUTS + 1] += o->moment_sd * aef_gauss_next(&g);
    }
    aef_input_free(in);
    in->n = n;
    in->t = t;
    in->u = u;
    return AEF_OK;
}

aef_status_t aef_record_write(const char *path, const aef_model_t *m, const double *U, double rho,
                              const double *x, unsigned ns, double dt, aef_input_series_t *in,
                              const aef_record_opts_t *o)
{
    static aef_ssm_t ssm;
    const unsigned ny = m->n_y, nj = m->nj, w = 4 + ny + nj;
    char names[4 + AEF_MAX_SENSORS + AEF_MAX_JOINTS][20], kinds[256];
    const char *np[4 + AEF_MAX_SENSORS + AEF_MAX_JOINTS], *up[4 + AEF_MAX_SENSORS + AEF_MAX_JOINTS];
    double row[4 + AEF_MAX_SENSORS + AEF_MAX_JOINTS], y[AEF_MAX_SENSORS], u[AEF_MAX_INPUTS];
    double colour[AEF_MAX_SENSORS]; /* each output's noise, a first-order process */
    const double a = o->corner > 0.0 ? exp(-6.283185307179586 * o->corner * dt) : 0.0;
    const double b = sqrt(1.0 - a * a);
    aef_gauss_t g;
    aef_csv_t csv;
    unsigned i, k;
    size_t len = 0;
    double u_ssm = U[0];
    aef_status_t st = aef_ssm_build(&ssm, m, u_ssm, rho);
    if (st != AEF_OK) {
        return st;
    }
    aef_gauss_seed(&g, o->seed + 1u); /* not the process noise's stream */
    for (i = 0; i < ny; ++i) {
        colour[i] = aef_gauss_next(&g); /* stationary from the start */
    }
    np[0] = "t";
    up[0] = "s";
    np[1] = "U";
    up[1] = "m/s";
    np[2] = "rho";
    up[2] = "kg/m^3";
    np[3] = "mach";
    up[3] = "-";
    kinds[0] = '\0';
    for (i = 0; i < ny; ++i) {
        const int kind = (int)m->sensor_kind[i];
        snprintf(names[4 + i], sizeof names[0], "y%u", i + 1);
        np[4 + i] = names[4 + i];
        up[4 + i] = kind == AEF_SENSOR_ACCEL ? "m/s^2" : "rad or m";
        len += (size_t)snprintf(kinds + len, sizeof kinds - len, "%sy%u %s", i ? ", " : "", i + 1,
                                kind == AEF_SENSOR_ACCEL      ? "accelerometer"
                                : kind == AEF_SENSOR_ESTIMATE ? "to estimate (no noise)"
                                                              : "position");
        if (len >= sizeof kinds) {
            len = sizeof kinds - 1;
        }
    }
    for (i = 0; i < nj; ++i) {
        snprintf(names[4 + ny + i], sizeof names[0], "true_eps%u", i + 1);
        np[4 + ny + i] = names[4 + ny + i];
        up[4 + ny + i] = "half-gap";
    }
    st = aef_csv_open(&csv, path, "recording: the sensors' samples with noise, and the truth", w,
                      np, up);
    if (st == AEF_OK) {
        char text[768]; /* kinds (256) and the figures */
        snprintf(text, sizeof text,
                 "outputs: %s; noise sd %g m/s^2, %g rad or m (%s%g Hz); root moment sd %g N m "
                 "to %g Hz; seed %lu",
                 kinds, o->accel_sd, o->angle_sd, o->corner > 0.0 ? "first-order, corner " : "white, ",
                 o->corner > 0.0 ? o->corner : 0.5 / dt, o->moment_sd, o->band, o->seed);
        st = aef_csv_comment(&csv, text);
    }
    for (k = 0; k < ns && st == AEF_OK; ++k) {
        const double *xk = x + (size_t)k * ssm.nx;
        const double t = (double)k * dt;
        memset(u, 0, sizeof u);
        if (in != NULL && in->n > 0) {
            aef_input_at(t, u, in);
        }
        if (U[k] != u_ssm) { /* a ramp's new speed: the outputs' state space at it */
            u_ssm = U[k];
            st = aef_ssm_build(&ssm, m, u_ssm, rho);
        }
        if (st == AEF_OK) {
            st = aef_sensors_eval(&ssm, xk, u, y);
        }
        row[0] = t;
        row[1] = U[k];
        row[2] = rho;
        row[3] = m->mach;
        for (i = 0; i < ny; ++i) {
            const int kind = (int)m->sensor_kind[i];
            const double sd = kind == AEF_SENSOR_ACCEL      ? o->accel_sd
                              : kind == AEF_SENSOR_ESTIMATE ? 0.0
                                                            : o->angle_sd;
            colour[i] = a * colour[i] + b * aef_gauss_next(&g);
            row[4 + i] = y[i] + sd * colour[i];
        }
        for (i = 0; i < nj; ++i) {
            const double *c = m->joint_c + (size_t)i * (m->nm + m->na);
            double e = -m->joint_offset[i];
            unsigned j;
            for (j = 0; j < m->nm + m->na; ++j) {
                e += c[j] * xk[j];
            }
            row[4 + ny + i] = e / m->joint_delta[i];
        }
        if (st == AEF_OK) {
            st = aef_csv_row(&csv, row);
        }
    }
    if (st == AEF_OK) {
        st = aef_csv_close(&csv);
    } else {
        aef_csv_abort(&csv);
    }
    return st;
}
