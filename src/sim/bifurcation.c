/* aefin offline: airspeed sweeps in the time domain (aefin/sim/bifurcation.h). */
#include "aefin/sim/bifurcation.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "aefin/sim/cvode_sim.h"
#include "aefin/rt/sim.h"

double aef_model_signal(const aef_model_t *m, const double *x)
{
    const unsigned n = m->nm + m->na;
    double s = 0.0;
    unsigned i;
    if (m->nj > 0) {
        for (i = 0; i < n; ++i) {
            s += m->joint_c[i] * x[i];
        }
        return (s - m->joint_offset[0]) / (m->joint_delta[0] > 0.0 ? m->joint_delta[0] : 1.0);
    }
    for (i = 0; i < n; ++i) {
        s += m->root_row[i] * x[i];
    }
    return s;
}

aef_status_t aef_model_start(const aef_model_t *m, int by_pitch, double A, double *x0)
{
    const unsigned n = m->nm + m->na, nx = 2 * n + m->nl;
    const int joint = m->nj > 0 && !by_pitch;
    const double *row = joint ? m->joint_c : m->root_row;
    const double target = joint ? m->joint_offset[0] + A * m->joint_delta[0] : A;
    double rr = 0.0;
    unsigned i;
    memset(x0, 0, nx * sizeof *x0);
    for (i = 0; i < n; ++i) {
        rr += row[i] * row[i];
    }
    if (!(rr > 0.0)) {
        return AEF_ERR_RANGE;
    }
    for (i = 0; i < n; ++i) {
        x0[i] = row[i] * target / rr;
    }
    return AEF_OK;
}

typedef struct run {
    const aef_model_t *m;
    double *sig;
    size_t ns, cap;
    double *x;  /* the last state */
    unsigned nx;
} run_t;

static int keep(double t, const double *x, void *ctx)
{
    run_t *r = ctx;
    (void)t;
    if (r->ns < r->cap) {
        r->sig[r->ns++] = aef_model_signal(r->m, x);
    }
    memcpy(r->x, x, r->nx * sizeof *x);
    return fabs(r->sig[r->ns - 1]) > 1e4; /* diverged: stop */
}

aef_status_t aef_bif_sweep(const aef_model_t *m, double rho, unsigned nu, const double *U,
                           const double *x0, aef_integrator_t integ, double t_run, double dt,
                           double transient, aef_bif_point_t *out)
{
    const unsigned n = m != NULL ? m->nm + m->na : 0, nx = m != NULL ? 2 * n + m->nl : 0;
    const unsigned nrun = 2 * nu - 1;
    aef_sim_t *sim = NULL;
    run_t r;
    unsigned k, j;
    aef_status_t st = AEF_OK;
    if (m == NULL || U == NULL || x0 == NULL || out == NULL) {
        return AEF_ERR_NULL;
    }
    if (nu == 0 || !(t_run > 0.0) || !(dt > 0.0) || t_run / dt < 16.0 || t_run / dt > 1e8) {
        return AEF_ERR_RANGE;
    }
    for (k = 0; k < nu; ++k) {
        if (!(U[k] > 0.0) || (k > 0 && !(U[k] > U[k - 1]))) {
            return AEF_ERR_RANGE;
        }
    }
    memset(&r, 0, sizeof r);
    r.m = m;
    r.nx = nx;
    r.cap = (size_t)(t_run / dt) + 2;
    r.sig = malloc(r.cap * sizeof *r.sig);
    r.x = malloc(nx * sizeof *r.x);
    if (integ == AEF_INTEGRATOR_RUNTIME) {
        sim = malloc(sizeof *sim);
    }
    if (r.sig == NULL || r.x == NULL || (integ == AEF_INTEGRATOR_RUNTIME && sim == NULL)) {
        free(r.sig);
        free(r.x);
        free(sim);
        return AEF_ERR_NOMEM;
    }
    memcpy(r.x, x0, nx * sizeof *x0);
    for (j = 0; j < nrun && st == AEF_OK; ++j) {
        const unsigned iu = j < nu ? j : nrun - 1 - j;
        aef_extract_opts_t eo;
        aef_bif_point_t *p = &out[j];
        int diverged = 0;
        p->U = U[iu];
        p->dir = j < nu ? 1 : -1;
        r.ns = 0;
        if (integ == AEF_INTEGRATOR_RUNTIME) {
            st = j == 0 ? aef_sim_init(sim, m, U[iu], rho, dt)
                        : aef_sim_set_condition(sim, U[iu], rho, dt);
            if (st == AEF_OK) {
                st = aef_sim_set_state(sim, r.x, 0.0);
            }
            if (st == AEF_OK) {
                st = aef_sim_set_bounds(sim, 0.0, 1e6);
            }
            (void)keep(0.0, r.x, &r);
            while (st == AEF_OK && r.ns < r.cap - 1) {
                st = aef_sim_step(sim, NULL);
                if (st == AEF_DIVERGED || keep(sim->t, aef_sim_state(sim), &r)) {
                    diverged = 1;
                    st = AEF_OK;
                    break;
                }
            }
        } else {
            aef_cvode_opts_t co;
            double xs[AEF_MAX_STATES];
            aef_cvode_opts_default(&co);
            co.dt_out = dt;
            co.bdf = integ == AEF_INTEGRATOR_CVODE_BDF;
            memcpy(xs, r.x, nx * sizeof *xs);
            st = aef_cvode_sim(m, U[iu], rho, xs, t_run, &co, keep, &r, NULL);
            diverged = r.ns > 0 && fabs(r.sig[r.ns - 1]) > 1e4;
        }
        if (st != AEF_OK) {
            break;
        }
        aef_extract_opts_default(&eo);
        eo.transient = transient;
        if (diverged) {
            memset(&p->ex, 0, sizeof p->ex);
            p->ex.motion = AEF_MOTION_DIVERGING;
            memcpy(r.x, x0, nx * sizeof *x0); /* the next run starts afresh */
        } else {
            st = aef_lco_extract(r.sig, r.ns, dt, &eo, &p->ex, NULL, 0, NULL);
            if (st == AEF_ERR_NONFINITE || (st == AEF_OK && p->ex.motion == AEF_MOTION_DECAYING)) {
                /* nothing left to carry: the next run is perturbed afresh */
                memcpy(r.x, x0, nx * sizeof *x0);
                st = AEF_OK;
            }
        }
    }
    free(r.sig);
    free(r.x);
    free(sim);
    return st;
}
