/* aefin offline: simulated sine-sweep tests (aefin/actuator/sweep.h). */
#include "aefin/actuator/sweep.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "aefin/sim/ode.h"

static const double two_pi = 6.28318530717958647692;

double aef_sweep_force(const aef_sweep_spec_t *s, double t)
{
    const double T = s->duration, taper = fmin(0.02 * T, 0.1);
    double phi, w = 1.0;
    if (t < 0.0 || t > T) {
        return 0.0;
    }
    if (s->log) {
        const double l = log(s->f1 / s->f0);
        phi = two_pi * s->f0 * T * expm1(t * l / T) / l;
    } else {
        phi = two_pi * (s->f0 * t + (s->f1 - s->f0) * t * t / (2.0 * T));
    }
    if (t < taper) {
        w = 0.5 * (1.0 - cos(3.14159265358979323846 * t / taper));
    } else if (t > T - taper) {
        w = 0.5 * (1.0 - cos(3.14159265358979323846 * (T - t) / taper));
    }
    return s->force * w * sin(phi);
}

typedef struct ctx {
    const aef_drive_train_t *p;
    const aef_sweep_spec_t *s;
    double M[9], C[9], K[9], c[3], Minv[9];
    aef_sweep_record_t *r;
    size_t next;
    uint64_t rng;
    int have_spare;
    double spare;
} ctx_t;

/* splitmix64: a small generator with the same stream everywhere */
static double uniform01(ctx_t *c)
{
    uint64_t z = (c->rng += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return ((double)(z >> 11) + 0.5) / 9007199254740992.0; /* (0, 1) */
}

/* standard normal, Box-Muller */
static double gauss(ctx_t *c)
{
    double u, v;
    if (c->have_spare) {
        c->have_spare = 0;
        return c->spare;
    }
    u = uniform01(c);
    v = uniform01(c);
    c->spare = sqrt(-2.0 * log(u)) * sin(two_pi * v);
    c->have_spare = 1;
    return sqrt(-2.0 * log(u)) * cos(two_pi * v);
}

/* the freeplay's torque function f(eps) (times k in the caller) */
static double freeplay(double eps, double delta)
{
    return eps > delta ? eps - delta : eps < -delta ? eps + delta : 0.0;
}

static int rhs(double t, const double *x, double *xdot, void *user)
{
    const ctx_t *c = user;
    const double *q = x, *qd = x + 3;
    const double eps = c->c[0] * q[0] + c->c[1] * q[1] + c->c[2] * q[2];
    const double fj = c->p->k * freeplay(eps, c->p->delta);
    double g[3];
    unsigned i, j;
    for (i = 0; i < 3; ++i) {
        g[i] = -c->c[i] * fj;
        for (j = 0; j < 3; ++j) {
            g[i] -= c->C[3 * i + j] * qd[j] + c->K[3 * i + j] * q[j];
        }
    }
    g[2] += aef_sweep_force(c->s, t) * c->s->arm;
    for (i = 0; i < 3; ++i) {
        xdot[i] = qd[i];
        xdot[3 + i] = c->Minv[3 * i] * g[0] + c->Minv[3 * i + 1] * g[1] + c->Minv[3 * i + 2] * g[2];
    }
    return 0;
}

static int roots(double t, const double *x, double *g, void *user)
{
    const ctx_t *c = user;
    const double eps = c->c[0] * x[0] + c->c[1] * x[1] + c->c[2] * x[2];
    (void)t;
    g[0] = eps - c->p->delta;
    g[1] = eps + c->p->delta;
    return 0;
}

static int sample(double t, const double *x, void *user)
{
    ctx_t *c = user;
    if (c->next < c->r->n) {
        c->r->force[c->next] = aef_sweep_force(c->s, t) + c->s->noise_force * gauss(c);
        c->r->angle[c->next] = x[2] + c->s->noise_angle * gauss(c);
        ++c->next;
    }
    return 0;
}

void aef_sweep_record_free(aef_sweep_record_t *r)
{
    if (r != NULL) {
        free(r->force);
        free(r->angle);
        memset(r, 0, sizeof *r);
    }
}

aef_status_t aef_sweep_run(const aef_drive_train_t *p, const aef_sweep_spec_t *s,
                           aef_sweep_record_t *r)
{
    ctx_t c;
    aef_ode_t sys;
    aef_cvode_opts_t o;
    double x0[6] = {0, 0, 0, 0, 0, 0}, d;
    aef_status_t st;
    if (p == NULL || s == NULL || r == NULL) {
        return AEF_ERR_NULL;
    }
    memset(r, 0, sizeof *r);
    if (!(s->f0 > 0.0) || !(s->f1 > s->f0) || !(s->fs > 2.0 * s->f1) || !(s->duration > 0.0) ||
        !(s->force > 0.0) || !(s->arm > 0.0) || !(s->noise_force >= 0.0) ||
        !(s->noise_angle >= 0.0) || !(p->J2 > 0.0) || s->duration * s->fs > 1e9) {
        return AEF_ERR_RANGE;
    }
    memset(&c, 0, sizeof c);
    st = aef_drive_train_matrices(p, c.M, c.C, c.K, c.c);
    if (st != AEF_OK) {
        return st;
    }
    /* M is diagonal */
    c.Minv[0] = 1.0 / c.M[0];
    c.Minv[4] = 1.0 / c.M[4];
    c.Minv[8] = 1.0 / c.M[8];
    c.p = p;
    c.s = s;
    c.r = r;
    c.rng = (uint64_t)s->seed;
    r->fs = s->fs;
    r->n = (size_t)floor(s->duration * s->fs) + 1;
    r->force = malloc(r->n * sizeof *r->force);
    r->angle = malloc(r->n * sizeof *r->angle);
    if (r->force == NULL || r->angle == NULL) {
        aef_sweep_record_free(r);
        return AEF_ERR_NOMEM;
    }
    sample(0.0, x0, &c);
    aef_cvode_opts_default(&o);
    o.bdf = 0;
    o.rtol = 1e-9;
    /* absolute tolerance a millionth of the static deflection under F0 */
    d = s->force * s->arm / (p->KL + p->k);
    o.atol = 1e-6 * d;
    o.dt_out = 1.0 / s->fs;
    o.max_steps = 100000;
    sys.nx = 6;
    sys.nroots = p->delta > 0.0 ? 2u : 0u;
    sys.rhs = rhs;
    sys.roots = roots;
    sys.user = &c;
    st = aef_ode_run(&sys, x0, (double)(r->n - 1) / s->fs, &o, sample, &c, NULL);
    if (st != AEF_OK) {
        aef_sweep_record_free(r);
    }
    return st;
}
