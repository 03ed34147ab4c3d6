/* aefin offline: CVODE reference simulation of a model table
 * (aefin/sim/cvode_sim.h), on the piecewise-smooth ODE driver (aefin/sim/ode.h). */
#include "aefin/sim/cvode_sim.h"

#include <math.h>
#include <stdlib.h>

#include "aefin/sim/ode.h"
#include "aefin/rt/ssm.h"

void aef_cvode_opts_default(aef_cvode_opts_t *o)
{
    o->rtol = 1e-10;
    o->atol = 1e-12;
    o->bdf = 0;
    o->dt_out = 1e-3;
    o->max_steps = 100000;
    o->input = NULL;
    o->input_ctx = NULL;
    o->condition = NULL;
    o->condition_ctx = NULL;
}

/*
 * A varying condition. aef_ssm_build checks the model every time (CRC and
 * definiteness: ~25 us on the bundled fin, ~130 right-hand sides), so a
 * build per solver step would dominate the run. At a fixed density the
 * right-hand side is a quadratic polynomial in the airspeed, exactly:
 * aefin/rt/ssm.h's Mbar depends on rho alone, and U enters as q_dyn (U^2),
 * q_dyn b/U (U) and U/b (U). So a speed change at the density of the last
 * build is the Lagrange combination of the right-hand sides of three state
 * spaces built at speeds around it ("nodes", rebuilt when U leaves them);
 * a density change is built directly. The nodes are checked against the
 * direct build each time they are made; a mismatch (a state space no
 * longer quadratic in U) turns them off for the run: every change then
 * builds. Bit for bit, a callback returning the fixed condition gives the
 * fixed-condition run (the one direct build, never the nodes).
 */
#define NODE_SPREAD 0.25 /* nodes U_c (1 -+ w), U_c, used while |U - U_c| <= w U_c:
                          * there the weights' magnitudes sum to <= 1.25 */
#define NODE_CHECK 1e-10 /* allowed mismatch per unit of weight, relative to the
                          * largest rhs entry: rounding is ~1e-14 (2.5e-14 on the
                          * bundled fin: a row's terms cancel), a structural
                          * change O(1) */

typedef struct sys_user {
    /* the direct build in use (*cur, at U_cur, rho_cur) and a spare the
     * next condition is built into, so that a failed build leaves *cur whole */
    aef_ssm_t ssm[2];
    aef_ssm_t *cur;
    double U_cur, rho_cur;  /* m/s, kg/m^3 */
    aef_ssm_t node[3];
    double U_node[3], rho_node; /* m/s, kg/m^3 */
    int nodes;      /* 1 built, 0 not yet, -1 off (see nodes_build) */
    int interp;     /* this right-hand side: the nodes with weights w */
    double w[3];
    double U, rho;  /* the fixed arguments: the callback's defaults */
    aef_status_t st; /* a failed build's status */
    const aef_model_t *model;
    const aef_cvode_opts_t *o;
} sys_user_t;

static void weights(sys_user_t *su, double U)
{
    const double *n = su->U_node;
    su->w[0] = (U - n[1]) * (U - n[2]) / ((n[0] - n[1]) * (n[0] - n[2]));
    su->w[1] = (U - n[0]) * (U - n[2]) / ((n[1] - n[0]) * (n[1] - n[2]));
    su->w[2] = (U - n[0]) * (U - n[1]) / ((n[2] - n[0]) * (n[2] - n[1]));
}

/* dx at x, u from the nodes (weights w) or from *cur. */
static void eval(const sys_user_t *su, const double *x, const double *u, double *dx)
{
    if (su->interp) {
        double f[AEF_MAX_STATES];
        unsigned i, k;
        aef_ssm_rhs(&su->node[0], x, u, dx, NULL);
        for (i = 0; i < su->cur->nx; ++i) {
            dx[i] *= su->w[0];
        }
        for (k = 1; k < 3; ++k) {
            aef_ssm_rhs(&su->node[k], x, u, f, NULL);
            for (i = 0; i < su->cur->nx; ++i) {
                dx[i] += su->w[k] * f[i];
            }
        }
    } else {
        aef_ssm_rhs(su->cur, x, u, dx, NULL);
    }
}

/* Nodes around U at rho (= rho_cur), checked at U_cur against *cur on a
 * probe state with every entry nonzero; 1 when they are usable. A node
 * that does not build, or a failed check, turns them off (-1): the direct
 * build then decides and reports the status. */
static int nodes_build(sys_user_t *su, double U, double rho)
{
    const unsigned nx = su->cur->nx;
    double x[AEF_MAX_STATES], fd[AEF_MAX_STATES], fi[AEF_MAX_STATES];
    double lam = 0.0, scale = 0.0, err = 0.0;
    unsigned i, k;
    su->nodes = -1;
    for (k = 0; k < 3; ++k) {
        su->U_node[k] = U * (1.0 + NODE_SPREAD * ((double)k - 1.0));
        if (aef_ssm_build(&su->node[k], su->model, su->U_node[k], rho) != AEF_OK) {
            return 0;
        }
    }
    su->rho_node = rho;
    for (i = 0; i < nx; ++i) {
        x[i] = 1.0 + (double)i / (double)nx;
    }
    weights(su, su->U_cur);
    su->interp = 0;
    eval(su, x, NULL, fd);
    su->interp = 1;
    eval(su, x, NULL, fi);
    for (k = 0; k < 3; ++k) {
        lam += fabs(su->w[k]);
    }
    for (i = 0; i < nx; ++i) {
        scale = fmax(scale, fabs(fd[i]));
        err = fmax(err, fabs(fi[i] - fd[i]));
    }
    su->nodes = err <= NODE_CHECK * lam * scale ? 1 : -1;
    return su->nodes == 1;
}

/* The state space at the condition of time t (at the fixed one without a
 * callback): *cur when (U, rho) are those of the last direct build, the
 * nodes for another speed at its density, else a new direct build. */
static aef_status_t condition_at(sys_user_t *su, double t)
{
    double U = su->U, rho = su->rho;
    aef_ssm_t *next;
    aef_status_t st;
    if (su->o->condition != NULL) {
        su->o->condition(t, &U, &rho, su->o->condition_ctx);
    }
    su->interp = 0;
    if (su->cur != NULL && rho == su->rho_cur) {
        if (U == su->U_cur) {
            return AEF_OK;
        }
        if ((su->nodes == 1 && rho == su->rho_node &&
             fabs(U - su->U_node[1]) <= NODE_SPREAD * su->U_node[1]) ||
            (su->nodes >= 0 && nodes_build(su, U, rho))) {
            weights(su, U);
            su->interp = 1;
            return AEF_OK;
        }
    }
    next = su->cur == &su->ssm[0] ? &su->ssm[1] : &su->ssm[0];
    st = aef_ssm_build(next, su->model, U, rho);
    if (st == AEF_OK) {
        su->cur = next;
        su->U_cur = U;
        su->rho_cur = rho;
    }
    return st;
}

static int rhs(double t, const double *x, double *xdot, void *user)
{
    sys_user_t *su = user;
    double u[AEF_MAX_INPUTS];
    if (su->o->condition != NULL) {
        su->st = condition_at(su, t);
        if (su->st != AEF_OK) {
            return 1; /* unrecoverable for aef_ode_run: CVODE stops */
        }
    }
    if (su->o->input != NULL) {
        su->o->input(t, u, su->o->input_ctx);
    }
    eval(su, x, su->o->input != NULL ? u : NULL, xdot);
    return 0;
}

/* Two switching surfaces per joint: eps - offset - delta, + delta (the
 * joints' geometry: the same at every condition). */
static int roots(double t, const double *x, double *g, void *user)
{
    const aef_ssm_t *s = ((const sys_user_t *)user)->cur;
    unsigned j;
    (void)t;
    for (j = 0; j < s->nj; ++j) {
        double e = aef_ssm_joint_eps(s, j, x) - s->model->joint_offset[j];
        g[2 * j] = e - s->model->joint_delta[j];
        g[2 * j + 1] = e + s->model->joint_delta[j];
    }
    return 0;
}

aef_status_t aef_cvode_sim(const aef_model_t *model, double U, double rho,
                           const double *x0, double t_end,
                           const aef_cvode_opts_t *o, aef_cvode_out_fn out,
                           void *ctx, aef_cvode_stats_t *stats)
{
    sys_user_t *s;
    aef_ode_t sys;
    aef_status_t st;
    if (model == NULL || x0 == NULL || o == NULL) {
        return AEF_ERR_NULL;
    }
    s = malloc(sizeof *s);
    if (s == NULL) {
        return AEF_ERR_NOMEM;
    }
    s->o = o;
    s->model = model;
    s->U = U;
    s->rho = rho;
    s->cur = NULL;
    s->nodes = 0;
    s->st = AEF_OK;
    st = condition_at(s, 0.0);
    if (st == AEF_OK) {
        sys.nx = s->cur->nx;
        sys.nroots = 2 * s->cur->nj;
        sys.rhs = rhs;
        sys.roots = roots;
        sys.user = s;
        st = aef_ode_run(&sys, x0, t_end, o, out, ctx, stats);
        if (st != AEF_OK && s->st != AEF_OK) {
            st = s->st; /* CVODE stopped on a condition it could not build */
        }
    }
    free(s);
    return st;
}
