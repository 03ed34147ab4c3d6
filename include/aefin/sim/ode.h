/*
 * aefin offline: integration of a piecewise-smooth ODE system x' = f(t, x)
 * with SUNDIALS CVODE, rootfinding on switching functions g(t, x) and a
 * restart of the integrator at every root (so a kink in f, a freeplay
 * joint's, say, is resolved to the tolerance, not smeared over a step).
 * The reference time simulation of model tables (aefin/sim/cvode_sim.h) and the
 * actuator's sine-sweep test (aefin/actuator/sweep.h) both run on it.
 *
 * Memory: CVODE allocates; everything is released before return.
 */
#ifndef AEFIN_ODE_H
#define AEFIN_ODE_H

#include "aefin/sim/cvode_sim.h" /* aef_cvode_opts_t, aef_cvode_stats_t, aef_cvode_out_fn */

typedef struct aef_ode {
    unsigned nx;     /* states, >= 1 */
    unsigned nroots; /* switching functions, >= 0 */
    /* x' (nx) at t; return 0, or nonzero for an unrecoverable error */
    int (*rhs)(double t, const double *x, double *xdot, void *user);
    /* g (nroots) at t; NULL when nroots is 0 */
    int (*roots)(double t, const double *x, double *g, void *user);
    void *user;
} aef_ode_t;

/*
 * aef_ode_run: from x0 (nx) over [0, t_end] s, calling out at every
 * dt_out (options as in aefin/sim/cvode_sim.h; stats may be NULL).
 * AEF_ERR_RANGE (options), AEF_ERR_NOMEM, AEF_ERR_NOCONV (CVODE failed; its
 * message goes to stderr).
 */
aef_status_t aef_ode_run(const aef_ode_t *sys, const double *x0, double t_end,
                         const aef_cvode_opts_t *opts, aef_cvode_out_fn out, void *ctx,
                         aef_cvode_stats_t *stats);

#endif /* AEFIN_ODE_H */
