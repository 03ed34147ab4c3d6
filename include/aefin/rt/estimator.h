/*
 * aefin runtime: a state estimator on the piecewise-linear aeroelastic
 * model, from the measured samples of a table's sensors (aefin/rt/model.h,
 * "Sensors"; aefin/rt/sensors.h): the estimated state, the freeplay
 * joints' deflections, which no sensor measures, and their variances.
 *
 * Method: a switched steady-state Kalman filter. The prediction is the
 * simulator's exact step (aefin/rt/sim.h) from the last estimate, switches
 * inside the step included, so the estimate's mean follows the nonlinear
 * model; the correction uses, in each joint configuration c (a bit mask of
 * the joints in contact, at the predicted state), the steady-state gain of
 * the linear model of that configuration:
 *   x-_{k+1} = sim step of x+_k,   x+_{k+1} = x-_{k+1} + L_c (y_{k+1} - yhat),
 * yhat the sensors' outputs at x-_{k+1} (aef_sensors_eval, its region's
 * offsets included). L_c = P_c C_c^T (C_c P_c C_c^T + R)^-1, P_c the
 * stabilizing solution of the filter's Riccati equation
 *   P = Phi P Phi^T - Phi P C^T (C P C^T + R)^-1 C P Phi^T + Q
 * for Phi = Phi_c(h), the step's transition in configuration c (the
 * simulator's own), C = C_c the measured outputs' rows on the state (a
 * position: its row on q; an acceleration: its row times the q'' rows of
 * A_c), R = diag(r) and Q the process noise: white modal acceleration of
 * spectral density qacc on every degree of freedom, integrated over the
 * step, per DOF [[h^3/3, h^2/2], [h^2/2, h]] qacc on (q_i, q'_i), none on
 * the aerodynamic lag states. The Riccati equation is solved by the
 * structured doubling algorithm (Chu, Fan & Lin, 2005), quadratically
 * convergent, so lightly damped modes converge in a few tens of
 * iterations where the plain recursion would need hundreds.
 *
 * Memory. A configuration with a joint in its gap can have a mode that no
 * acceleration sees: the section's pitch in its gap, for instance, has a
 * static position (the plunge spring holding the lift, no moment about
 * the axis) at eigenvalue 0, where the accelerations are 0. Its Riccati
 * equation then has no stabilizing solution: the variance of that
 * direction grows without bound while the motion stays in the gap, and a
 * gain computed from it is meaningless. The motion leaves the gap within
 * a cycle, though, where contact makes that direction seen again. So with
 * joints the gains are designed for the transition rho Phi_c, rho =
 * exp(-h / T), T the period of the slowest oscillatory mode of the
 * all-contact configuration: the filter remembers an unseen drift for
 * about one cycle. Without joints rho = 1 and the filter is the exact
 * steady-state Kalman filter. The prediction always uses Phi_c itself.
 *
 * Precision. The Riccati equation is solved in double in the float build
 * too: its solution spans many orders of magnitude (a modal displacement's
 * variance against a lag state's, over steps of 1e-4 s on modes of 50 to
 * 700 Hz), and in float the doubling stalls or breaks down on the bundled
 * fin's tables. The gains and variances are then stored in the build's
 * type, and the step runs in it. The workspace is in double; the cost of
 * a double multiply-add where the FPU has none (Cortex-M4F: in software)
 * is what AEF_EST_WEIGHT counts in the slices' budget.
 *
 * Variances. Those reported are of the steady state after a correction in
 * the present configuration, P+_c = P_c - L_c C_c P_c: exact for a linear
 * model; across switches an indication only (in a gap, typically an
 * over-estimate: the filter's assumed drift there).
 *
 * Samples. y holds the table's n_y outputs in their order, in its units
 * (m or rad, m/s^2 or rad/s^2); the non-measured outputs
 * (AEF_SENSOR_ESTIMATE) and those left out of the mask are ignored. A
 * sample that is NaN or infinite (the way to say "missing") or larger in
 * magnitude than its ymax is skipped: its innovation is not used, the step
 * still runs with the others, and the status says so.
 *
 * Memory: aef_est_t is the caller's (static storage is fine), about
 * 8 (AEF_MAX_CONFIGS AEF_MAX_STATES AEF_MAX_SENSORS + AEF_MAX_STATES)
 * bytes in double; it keeps a pointer to the simulator, whose state is the
 * estimate and which must outlive it. The gains' computation takes a
 * workspace aef_est_ws_t (caller's, about 7 AEF_MAX_STATES^2 reals and the
 * new gains), which can serve other work between the gains' computations.
 * No allocation, no stdio.
 */
#ifndef AEFIN_RT_ESTIMATOR_H
#define AEFIN_RT_ESTIMATOR_H

#include "aefin/rt/config.h"
#include "aefin/rt/sim.h"
#include "aefin/rt/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The doubling iterations' limit and their convergence: the prior
 * covariance's largest change under AEF_EST_TOL of its largest entry. The
 * gains are computed in double in either build (header: "Precision"). */
#define AEF_EST_MAX_ITERS 60
#define AEF_EST_TOL 1e-12

typedef struct aef_est {
    aef_sim_t *sim;      /* the model's propagator; its state is the estimate */
    unsigned nx, n, ny;  /* states, DOFs, the table's outputs */
    unsigned nm;         /* measured outputs the gains use */
    unsigned meas[AEF_MAX_SENSORS]; /* their indices among the ny */
    unsigned mask;       /* the measured outputs given to init, bit i for output i */
    unsigned exclude;    /* outputs excluded since (aef_est_exclude) */
    aef_real_t r[AEF_MAX_SENSORS];    /* measurement noise variance per output (units^2) */
    aef_real_t ymax[AEF_MAX_SENSORS]; /* |y| above it is out of range; 0: no limit */
    aef_real_t qacc;     /* process noise spectral density, (modal unit)^2 / s^3 */
    aef_real_t rho;      /* the gains' memory factor per step (header), in (0, 1] */
    unsigned nconf;      /* configurations with gains, 2^nj */
    int ready;           /* gains formed for the simulator's active condition */
    aef_real_t gain[AEF_MAX_CONFIGS][AEF_MAX_STATES * AEF_MAX_SENSORS]; /* L_c, nx x nm */
    aef_real_t var_y[AEF_MAX_CONFIGS][AEF_MAX_SENSORS];  /* each output's estimate */
    aef_real_t var_j[AEF_MAX_CONFIGS][AEF_MAX_JOINTS];   /* each joint's deflection */
    unsigned iters[AEF_MAX_CONFIGS];                     /* doubling steps taken */
    aef_real_t yhat[AEF_MAX_SENSORS];  /* the last step's predicted outputs */
    aef_real_t innov[AEF_MAX_SENSORS]; /* its innovations (0 where skipped) */
    unsigned skipped_last;             /* its skipped outputs, bit i for output i */
    unsigned long steps, skipped;      /* steps, and samples skipped, since init */
    aef_real_t x[AEF_MAX_STATES];      /* scratch of the step */
} aef_est_t;

/* The weight of one of the gains' double multiply-adds in a slice's
 * budget, which counts the integrator's step's multiply-adds
 * (aef_sim_step_work): what a gains multiply-add costs against a step's.
 * Measured by make test-embedded, the largest slice against the
 * estimator's median step: in double on Cortex-M7, 2 (strided products
 * against the step's blocked ones) gives slices of about 1.3 to 1.5 steps
 * (2.5 to 2.6 at 1); in float on Cortex-M4F, where double is done in
 * software, 96 gives 1.7 to 2.0; a float build on a processor with double
 * in hardware (Cortex-M7) takes -DAEF_EST_WEIGHT=32ul (0.55 to 0.61 steps
 * at 96). */
#ifndef AEF_EST_WEIGHT
#ifdef AEF_REAL_FLOAT
#define AEF_EST_WEIGHT 96ul
#else
#define AEF_EST_WEIGHT 2ul
#endif
#endif

/* The gains' computation: its matrices and its progress (a job of units,
 * aef_est_gains_run), with the results until they are complete. */
typedef struct aef_est_ws {
    double a[AEF_MAX_STATES * AEF_MAX_STATES], g[AEF_MAX_STATES * AEF_MAX_STATES];
    double h[AEF_MAX_STATES * AEF_MAX_STATES], w[AEF_MAX_STATES * AEF_MAX_STATES];
    double x1[AEF_MAX_STATES * AEF_MAX_STATES], x2[AEF_MAX_STATES * AEF_MAX_STATES];
    double t[AEF_MAX_STATES * AEF_MAX_STATES];
    double c_rows[AEF_MAX_SENSORS * AEF_MAX_STATES], pc[AEF_MAX_STATES * AEF_MAX_SENSORS];
    double s[AEF_MAX_SENSORS * AEF_MAX_SENSORS], v[AEF_MAX_STATES];
    aef_real_t row[AEF_MAX_STATES], orow[AEF_MAX_STATES];
    unsigned piv[AEF_MAX_STATES];
    aef_real_t gain[AEF_MAX_CONFIGS][AEF_MAX_STATES * AEF_MAX_SENSORS];
    aef_real_t var_y[AEF_MAX_CONFIGS][AEF_MAX_SENSORS];
    aef_real_t var_j[AEF_MAX_CONFIGS][AEF_MAX_JOINTS];
    unsigned iters[AEF_MAX_CONFIGS];
    unsigned nm, meas[AEF_MAX_SENSORS]; /* the measured outputs it is for */
    const aef_sim_bank_t *bank; /* the condition it is for (the active bank at begin) */
    aef_real_t rho;
    double change, hmax;
    unsigned nconf, c, i, j, it; /* configurations; the present one, indices, iteration */
    double acc;                 /* a variance being summed */
    int phase;                  /* 0: none in progress */
    aef_status_t status;
    unsigned long work;         /* multiply-adds spent since begin */
} aef_est_ws_t;

/* The largest unit of the gains' computation, in weighted multiply-adds:
 * nx n <= nx^2 / 2 (an output's row, n DOFs; it runs in the build's type
 * but is counted as the rest) or nm^3 (S's Cholesky factor), whichever is
 * larger, times AEF_EST_WEIGHT. The doubling itself is made of entries of
 * products and rows of eliminations and solves, nx multiply-adds each. */
#define AEF_EST_UNIT_MAX(nx, nm) \
    (AEF_EST_WEIGHT * ((unsigned long)(nx) * ((nx) / 2ul) > (unsigned long)(nm) * (nm) * (nm) \
                           ? (unsigned long)(nx) * ((nx) / 2ul) \
                           : (unsigned long)(nm) * (nm) * (nm)))

/*
 * aef_est_init: an estimator on sim (initialized, aefin/rt/sim.h; its
 * present state is the first estimate) using the measured outputs whose
 * bit is set in mask (bit i: output i of the table; AEF_SENSOR_ESTIMATE
 * outputs are never measured), with r[i] (> 0, the output's units^2) the
 * variance of output i's noise and ymax[i] (>= 0; 0: none; ymax may be
 * NULL) its range, both indexed by output (ny entries), and the process
 * noise qacc (> 0, (modal unit)^2 / s^3). Forms the gains at sim's active
 * condition (aef_est_gains, in ws). AEF_ERR_NULL, AEF_ERR_RANGE (no
 * measured output in mask, a bit beyond the outputs, r not > 0, ymax < 0,
 * qacc not > 0, sim not initialized), AEF_ERR_NONFINITE, AEF_ERR_CONFIG
 * (est's type from a build with other compile-time maxima), and
 * aef_est_gains's. A macro over aef_est_init_cfg (aefin/rt/config.h, "Init
 * functions").
 */
#define aef_est_init(est, sim, mask, r, ymax, qacc, ws)                                 \
    aef_est_init_cfg(AEF_CONFIG_ARGS(aef_est_t), (est), (sim), (mask), (r), (ymax), \
                     (qacc), (ws))
aef_status_t aef_est_init_cfg(unsigned long signature, size_t size, aef_est_t *est,
                              aef_sim_t *sim, unsigned mask, const aef_real_t *r,
                              const aef_real_t *ymax, aef_real_t qacc, aef_est_ws_t *ws);

/*
 * aef_est_gains: the gains and variances of every configuration at the
 * simulator's active condition, at once: aef_est_init calls it; call it
 * again after aef_sim_set_condition. Until it succeeds, aef_est_step
 * returns AEF_ERR_RANGE. Work per configuration: about 8 nx^3
 * multiply-adds per doubling step, at most AEF_EST_MAX_ITERS of them (10
 * to 30 are typical: est->iters), and O(nx^2 (n + nm)): on the bundled
 * fin's tables 19.8 to 31.8 million instructions on Cortex-M7 in double,
 * 215 to 335 million on M4F in float (make test-embedded). AEF_ERR_NULL,
 * AEF_ERR_RANGE (the simulator not initialized), AEF_ERR_NOCONV (a
 * configuration whose Riccati equation the doubling did not solve: a
 * mode the sensors cannot see that does not decay, one the noise does not
 * reach), AEF_ERR_SINGULAR (a singular doubling step or innovation
 * covariance), AEF_ERR_NONFINITE.
 *
 * The same while the loop runs, after the condition change of the
 * simulator's slices (aef_sim_prepare_run's *done):
 * aef_est_gains_begin(est, ws) starts the computation for the active
 * condition (it replaces one in progress); each aef_est_gains_run(est, ws,
 * budget, &done) then does units of it until budget multiply-adds are spent
 * (the last may pass it by AEF_EST_UNIT_MAX(nx, nm): with budget =
 * aef_sim_step_work(sim), a slice costs about two normal steps). The slice
 * that completes it puts the new gains in force before it returns (*done =
 * 1); until then aef_est_step uses the previous condition's. Statuses as
 * aef_est_gains; aef_est_gains_run also AEF_ERR_NULL for done, and
 * AEF_ERR_RANGE when none is in progress or the simulator's condition has
 * changed since begin (begin again). A failure leaves the previous gains
 * in force. The work of a whole computation is ws->work afterwards.
 */
aef_status_t aef_est_gains(aef_est_t *est, aef_est_ws_t *ws);
aef_status_t aef_est_gains_begin(aef_est_t *est, aef_est_ws_t *ws);

/*
 * aef_est_exclude: leave out the outputs whose bit is set in exclude (a
 * failed sensor: aefin/rt/lco_watch.h's faults; 0 takes every output of
 * init back): from the next step their samples are not used (no status),
 * and a gains' computation without them begins (aef_est_gains_begin; run
 * it with aef_est_gains_run, or at once with aef_est_gains). Until it
 * completes the previous gains serve the remaining outputs. AEF_ERR_NULL,
 * AEF_ERR_RANGE (nothing measured would remain: nothing changed), and
 * aef_est_gains_begin's statuses.
 */
aef_status_t aef_est_exclude(aef_est_t *est, aef_est_ws_t *ws, unsigned exclude);
aef_status_t aef_est_gains_run(aef_est_t *est, aef_est_ws_t *ws, unsigned long budget,
                               int *done);

/*
 * aef_est_step: one step of the simulator's length with inputs u (nu
 * entries, held over the step; NULL for zero) and the samples y (ny
 * entries) taken at its end. The estimate is the simulator's state
 * afterwards (aef_sim_state, aef_est_joint, aef_est_output). Returns
 * AEF_OK when every measured sample was used; AEF_ERR_NONFINITE when one
 * or more was NaN or infinite and AEF_ERR_RANGE when one or more was out
 * of range (the step is taken, those samples skipped: skipped_last);
 * AEF_ERR_NULL for a NULL est or y, AEF_ERR_RANGE before the gains, and
 * aef_sim_step's statuses (AEF_DIVERGED: the estimate left the bounds).
 * Work: one simulator step, one aef_sensors_eval (its region's offsets,
 * the accelerations' q'' rows), nx nm multiply-adds for the correction and
 * a state copy: per step, aef_sim_step_work(sim) + n_y n + n_acc nx + nx
 * nm + 2 nx multiply-adds (n_acc accelerometers), plus a switch step's
 * when the motion switches. Measured on the bundled fin's tables (make
 * test-embedded, every measured output used): a median of 5360 to 6880
 * instructions on Cortex-M7 in double and 5490 to 7210 on M4F in float,
 * about three times the simulator's own step; the worst (a switch step)
 * 34300 and 21700.
 */
aef_status_t aef_est_step(aef_est_t *est, const aef_real_t *u, const aef_real_t *y);

/*
 * aef_est_joint: joint j's estimated deflection eps (m or rad, from the
 * gap's centre, as aef_sim_joint) and its variance var (units^2) in the
 * present configuration; either pointer may be NULL. aef_est_output: the
 * same for the table's output i (a position-like output: its value; an
 * acceleration: row . q'' at the estimate with no input) with the
 * variance of its estimate. AEF_ERR_NULL, AEF_ERR_RANGE (j or i out of
 * range, no gains).
 */
aef_status_t aef_est_joint(const aef_est_t *est, unsigned j, aef_real_t *eps, aef_real_t *var);
aef_status_t aef_est_output(const aef_est_t *est, unsigned i, aef_real_t *value,
                            aef_real_t *var);

#ifdef __cplusplus
}
#endif

#endif /* AEFIN_RT_ESTIMATOR_H */
