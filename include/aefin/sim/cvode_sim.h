/*
 * aefin offline: reference time simulation of a model table with SUNDIALS
 * CVODE. It integrates exactly the right-hand side the runtime builds
 * (aef_ssm_rhs: one source of truth for the model), with rootfinding on
 * every joint's thresholds (eps - offset = +-delta) and a restart of the
 * integrator at each switch, so the piecewise-linear joint is resolved
 * to the integrator's tolerance.
 *
 * Memory: CVODE allocates; everything is released before return.
 */
#ifndef AEFIN_CVODE_SIM_H
#define AEFIN_CVODE_SIM_H

#include "aefin/rt/model.h"

/* Called at t = k dt_out with the state x (nx entries); return nonzero to
 * stop early. */
typedef int (*aef_cvode_out_fn)(double t, const double *x, void *ctx);

/* The inputs u (the model's nu entries) at t; NULL in the options: zero. */
typedef void (*aef_cvode_input_fn)(double t, double *u, void *ctx);

/*
 * A flight condition varying in time: the airspeed *U (m/s, finite, > 0)
 * and the density *rho (kg/m^3, finite, >= 0) at t (s). On entry they hold
 * aef_cvode_sim's U and rho arguments: a callback overwrites what varies
 * (a speed ramp writes *U only). It is called at every time the solver
 * evaluates the right-hand side, in no particular order and a little past
 * t_end too (CVODE steps beyond an output time and interpolates back), so
 * it must be a function of t alone, defined on [0, t_end + a step]. CVODE
 * follows it to its tolerance only if it is smooth in t (continuous with
 * its first few derivatives): a kink, a ramp that stops, costs the
 * solver failed steps there and a jump is resolved only to the step size;
 * split such a run in two at the kink instead.
 */
typedef void (*aef_cvode_condition_fn)(double t, double *U, double *rho, void *ctx);

typedef struct aef_cvode_opts {
    double rtol;     /* relative tolerance, > 0 */
    double atol;     /* absolute tolerance (state units), > 0 */
    int bdf;         /* 1: BDF (stiff), 0: Adams-Moulton */
    double dt_out;   /* output interval, s, > 0 */
    long max_steps;  /* per output interval (CVodeSetMaxNumSteps) */
    aef_cvode_input_fn input;  /* NULL: inputs zero */
    void *input_ctx;
    /* NULL: the fixed condition of aef_cvode_sim's U and rho arguments;
     * otherwise the state space at (U(t), rho(t)), see aef_cvode_sim */
    aef_cvode_condition_fn condition;
    void *condition_ctx;
} aef_cvode_opts_t;

typedef struct aef_cvode_stats {
    long steps, rhs_evals, roots, restarts;
} aef_cvode_stats_t;

/* Defaults: rtol 1e-10, atol 1e-12, Adams, dt_out 1e-3 s, 100000 steps,
 * no inputs, a fixed condition (condition NULL). */
void aef_cvode_opts_default(aef_cvode_opts_t *o);

/*
 * aef_cvode_sim: integrate model at (U, rho) (m/s, kg/m^3) from x0 (nx
 * entries) over [0, t_end] s with the options' inputs (smooth between the
 * solver's steps: a continuous u(t) is what CVODE can follow), calling out
 * at every dt_out.
 *
 * With opts->condition set, the right-hand side at t is the state space at
 * the callback's (U(t), rho(t)), U and rho being its defaults; the joints'
 * thresholds (the root functions) do not depend on the condition. A
 * condition aef_ssm_build refuses (U <= 0, rho < 0, not finite, Mbar
 * singular) stops CVODE there (its message goes to stderr) and its status
 * is returned; the out calls made so far stand. Cost: a change of density
 * rebuilds the state space (aef_ssm_build, which checks the model each
 * time: ~25 us on the bundled fin, ~130 right-hand sides), about once per
 * solver step: a 2 s run of the fin's actuator table at rtol 1e-10 takes
 * ~6 times the fixed condition's time. A change of speed alone is cheap:
 * at a fixed density the right-hand side is quadratic in U, so it is
 * combined from three state spaces built at nearby speeds (three
 * right-hand sides per evaluation, exact to rounding): a speed ramp runs
 * in ~1.1 to 1.3 times the fixed condition's time. A callback returning the
 * fixed condition gives the fixed-condition run bit for bit.
 *
 * Statuses of aef_ssm_build, AEF_ERR_NULL, AEF_ERR_RANGE for bad options,
 * AEF_ERR_NOMEM, and AEF_ERR_NOCONV when CVODE fails (its message goes to
 * stderr). Memory: ~5 sizeof(aef_ssm_t) of heap during the call.
 */
aef_status_t aef_cvode_sim(const aef_model_t *model, double U, double rho,
                           const double *x0, double t_end,
                           const aef_cvode_opts_t *opts, aef_cvode_out_fn out,
                           void *ctx, aef_cvode_stats_t *stats);

#endif /* AEFIN_CVODE_SIM_H */
