/*
 * aefin offline: airspeed sweeps of a model table in the time domain, the
 * bifurcation diagram of its limit cycles (the reference paper's Fig. 10a
 * from simulations), and the helpers a single run needs.
 *
 * The signal is the first joint's displacement over its half-gap, (eps_1 -
 * offset) / delta (the root pitch in rad for a table without joints). A
 * sweep runs the speeds up, then down, each run starting from the state
 * the previous one ended in (so that hysteresis shows: a cycle that exists
 * only when it is entered from above), by the runtime's integrator
 * (aefin/rt/sim.h) or CVODE (aefin/sim/cvode_sim.h), and classifies each run
 * (aefin/sim/lco_extract.h).
 *
 * Memory: the caller's arrays; the runtime's simulator is allocated and
 * freed inside.
 */
#ifndef AEFIN_BIFURCATION_H
#define AEFIN_BIFURCATION_H

#include "aefin/sim/lco_extract.h"
#include "aefin/rt/model.h"

/* The signal at state x. */
double aef_model_signal(const aef_model_t *m, const double *x);

/* x0 (nx, caller's): at rest, displaced along the first joint's row to A
 * half-gaps (or, with by_pitch or without joints, along the root row to A
 * rad). AEF_ERR_RANGE when that row is zero. */
aef_status_t aef_model_start(const aef_model_t *m, int by_pitch, double A, double *x0);

typedef enum aef_integrator {
    AEF_INTEGRATOR_RUNTIME = 0,
    AEF_INTEGRATOR_CVODE = 1,      /* Adams-Moulton (nonstiff) */
    AEF_INTEGRATOR_CVODE_BDF = 2   /* BDF (stiff) */
} aef_integrator_t;

typedef struct aef_bif_point {
    double U;           /* m/s */
    int dir;            /* +1 on the way up, -1 down */
    aef_extract_t ex;   /* what the run settled into */
} aef_bif_point_t;

/*
 * aef_bif_sweep: nu rising speeds U (m/s, > 0), up then down (2 nu - 1
 * runs: the top one once), each t_run s at step (output interval) dt,
 * from x0 (nx) at the first. out: 2 nu - 1 points. A run that decays or
 * diverges (the state beyond 1e6 or a joint beyond 1e4 half-gaps) leaves
 * nothing to carry: the next starts from x0 again (a cycle entered from
 * the perturbation on the way up, followed down from above: hysteresis
 * shows as the two sweeps parting). Statuses of aef_sim_init and aef_cvode_sim, AEF_ERR_NULL,
 * AEF_ERR_RANGE, AEF_ERR_NOMEM.
 */
aef_status_t aef_bif_sweep(const aef_model_t *m, double rho, unsigned nu, const double *U,
                           const double *x0, aef_integrator_t integ, double t_run, double dt,
                           double transient, aef_bif_point_t *out);

#endif /* AEFIN_BIFURCATION_H */
