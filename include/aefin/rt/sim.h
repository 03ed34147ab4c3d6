/*
 * aefin runtime: fixed-step real-time integrator of the aeroelastic state
 * space (aefin/rt/ssm.h) with piecewise-linear (freeplay) joints.
 *
 * Method. Between joint switches the system is affine with constant
 * inputs over a step (zero-order hold), so each step is exact:
 *   x(t + tau) = Phi_c(tau) x(t) + Gamma_c(tau) v,  Phi_c = exp(A_c tau),
 *   Gamma_c = int_0^tau exp(A_c s) ds Bv,  v = [u; f0(regions)].
 * The step h is divided into a grid of N sub-intervals dt = h / N, with N
 * the smallest that makes rho = ||A_c|| dt <= 1 for every configuration
 * c (N <= AEF_SIM_MAX_GRID). aef_sim_set_condition keeps, for every
 * configuration c (a bit mask of the joints in contact):
 *   - the transitions P_c(i) = [Phi_c | Gamma_c](i dt), i = 1..N;
 *   - each joint's rows of them, eps_j and its rate at i dt as a row on
 *     [x; v] (O(nx) per evaluation);
 *   - each joint's Taylor rows over one sub-interval: eps_j(t0 + s dt) =
 *     sum_m (T_jm . [x(t0); v]) s^m, m = 0..K, in normalized time s;
 *   - the switch-correction vectors G_jk = dt (A_c dt)^k g_j / k!, with
 *     g_j the acceleration per unit force of joint j.
 * A step predicts each joint's end values from its rows; when a joint ends
 * in another region, or the cubic Hermite interpolant of its motion (end
 * values and rates) leaves its region in between (a graze), the step is a
 * switch step:
 *   1. scan the grid points (rows) for the first sub-interval that changes
 *      region or grazes;
 *   2. propagate to its start (one product with P_c(i));
 *   3. locate the crossing s* on the joint's Taylor polynomial (8
 *      samples, then safeguarded Newton to 100 ulps of the sub-interval);
 *   4. switch exactly at s* without propagating to it: the state at the
 *      sub-interval's start is corrected to the one whose flow in the new
 *      configuration c' passes through the true state after the switch,
 *        y = x - int_0^{s* dt} exp(-A_c' u) g_j dF_j(u) du,
 *      dF_j the change of the joint's force law (affine in eps_j), as the
 *      series sum_{k+m<K} (-1)^k G_jk S_m s*^(k+m+1) / (k+m+1) (O(K nx));
 *   5. go on scanning in c' from s*; at the end, one product with
 *      P_c'(N - i) gives the state at t + h.
 * The series is exact to its truncation, rho^(K+1)/(K+1)! <= the unit
 * roundoff of the real type (K <= AEF_SIM_MAX_TERMS); no Taylor
 * propagation runs inside a step. At most
 * AEF_MAX_SWITCHES_PER_STEP located crossings (or Hermite alarms that the
 * exact search clears) are handled per step; a step needing more finishes
 * in its last configuration and is counted in switch_overflows
 * (chattering at a threshold is the only way to get there).
 *
 * Work. Counted in multiply-adds (MAC) by aef_sim_t.ops_last (the last
 * step) and ops_max (the largest since init), with r = nx + nv (row
 * length), S = AEF_MAX_SWITCHES_PER_STEP, E = AEF_SIM_ROOT_EVALS and
 * pad(m) = m rounded up to a multiple of AEF_SIM_BLOCK:
 *   a step without a switch:  nx r + 2 nj r;
 *   any step, at most (AEF_SIM_WORK_BOUND):
 *     (S + 1) (nx r + nj pad(2 N) r) + 2 nj r
 *       + S [nj (pad(K + 1) r + (K + 1) E) + pad(nx) K + K (K + 1) / 2]
 *   (products with the transitions and the grid rows, the prediction,
 *   then per handled crossing the Taylor rows and the root search of each
 *   joint, the correction). O(nj) scalar bookkeeping is not counted.
 * On the bundled fin's tables the largest step measured is 5 to 8.5
 * normal steps in instructions (README, "The runtime in firmware").
 * A condition's preparation (aef_sim_prepare, aef_sim_set_condition): per
 * configuration, K applies of the state space for each of the r columns
 * of the sub-interval's transition (one Taylor segment of K terms), N - 1
 * compositions of nx r multiply-adds per column, and O((K + N) nj r nx)
 * for the rows. No allocation, no factorization in the step, no function
 * pointers.
 *
 * Memory: aef_sim_t is the caller's (static storage is fine) and holds
 * everything; it keeps a pointer to the model (or the schedule), which
 * must outlive it. Its size is dominated by the transitions:
 * AEF_SIM_BANKS AEF_MAX_CONFIGS AEF_SIM_MAX_GRID AEF_SIM_ROWS_PAD
 * AEF_SIM_ROW reals (config.h); each bank also holds a schedule's
 * interpolated aerodynamics (aef_model_mach_t, aefin/rt/schedule.h).
 */
#ifndef AEFIN_RT_SIM_H
#define AEFIN_RT_SIM_H

#include "aefin/rt/config.h"
#include "aefin/rt/model.h"
#include "aefin/rt/schedule.h"
#include "aefin/rt/ssm.h"
#include "aefin/rt/status.h"

#ifdef __cplusplus
extern "C" {
#endif

#define AEF_SIM_ROW (AEF_MAX_STATES + AEF_MAX_FORCING)
/* [Phi | Gamma] is stored in blocks of 8 rows, column by column inside a
 * block (rows padded with zeros to a multiple of 8), so that the step's
 * product streams through memory and vectorizes without reordering any
 * sum: each row is still summed in column order. */
#define AEF_SIM_BLOCK 8
#define AEF_SIM_ROWS_PAD \
    ((AEF_MAX_STATES + AEF_SIM_BLOCK - 1) / AEF_SIM_BLOCK * AEF_SIM_BLOCK)
#define AEF_SIM_MAT (AEF_SIM_ROWS_PAD * AEF_SIM_ROW)

/* The largest unit of work of a preparation, in the weighted
 * multiply-adds of sim_grid.c (at most two normal steps' worth). */
#define AEF_SIM_UNIT_MAX(nx, nv) \
    (2ul * (nx) * ((nx) + (nv)) + 4ul * (AEF_SIM_MAX_TERMS + AEF_MAX_CONFIGS))

/* Rows padded to whole blocks: r rows take AEF_SIM_PAD(r). */
#define AEF_SIM_PAD(r) (((r) + AEF_SIM_BLOCK - 1) / AEF_SIM_BLOCK * AEF_SIM_BLOCK)

/* Locating one crossing on a joint's Taylor polynomial: 8 samples, then
 * safeguarded Newton, at most 50 iterations (it converges in 3 to 5).
 * AEF_SIM_ROOT_EVALS: polynomial evaluations, a Newton iteration (value
 * and derivative) counting two. */
#define AEF_SIM_SAMPLES 8
#define AEF_SIM_ROOT_ITERS 50
#define AEF_SIM_ROOT_EVALS (AEF_SIM_SAMPLES + 1 + 2 * AEF_SIM_ROOT_ITERS)

/* The work bound of any step (multiply-adds) for state dimensions nx, nv,
 * nj and the grid's N and K: see "Work" above. */
#define AEF_SIM_WORK_BOUND(nx, nv, nj, N, K)                                   \
    ((unsigned long)(AEF_MAX_SWITCHES_PER_STEP + 1) *                          \
         ((unsigned long)(nx) * ((nx) + (nv)) +                                \
          (unsigned long)(nj) * AEF_SIM_PAD(2 * (N)) * ((nx) + (nv))) +        \
     2ul * (nj) * ((nx) + (nv)) +                                              \
     (unsigned long)AEF_MAX_SWITCHES_PER_STEP *                                \
         ((unsigned long)(nj) * (AEF_SIM_PAD((K) + 1) * ((nx) + (nv)) +        \
                                 ((K) + 1) * AEF_SIM_ROOT_EVALS) +             \
          (unsigned long)AEF_SIM_PAD(nx) * (K) + (unsigned long)(K) * ((K) + 1) / 2))

/* What a configuration keeps (aef_sim_set_condition). Row sets are
 * matrices on [x; v] in the blocked layout, so that one product gives
 * them all. */
typedef struct aef_sim_conf {
    aef_real_t norm;  /* balanced ||A_c||_inf, 1/s */
    aef_real_t pg[AEF_SIM_MAX_GRID][AEF_SIM_MAT]; /* P_c(i), i = 1..N */
    /* joint j's eps and rate at each grid point i = 1..N: rows 2 (i-1)
     * and 2 (i-1) + 1 */
    aef_real_t grid[AEF_MAX_JOINTS][AEF_SIM_PAD(2 * AEF_SIM_MAX_GRID) * AEF_SIM_ROW];
    /* the same two rows at i = N for the step's prediction, interleaved:
     * column k's eps entry at [2 k], its rate entry at [2 k + 1] */
    aef_real_t last[AEF_MAX_JOINTS][2 * AEF_SIM_ROW];
    /* joint j's Taylor rows m = 0..K over one sub-interval */
    aef_real_t taylor[AEF_MAX_JOINTS][AEF_SIM_PAD(AEF_SIM_MAX_TERMS + 1) * AEF_SIM_ROW];
    /* joint j's correction vectors G_k as the columns k = 0..K-1 of an
     * nx x K blocked matrix */
    aef_real_t gcorr[AEF_MAX_JOINTS][AEF_SIM_ROWS_PAD * AEF_SIM_MAX_TERMS];
} aef_sim_conf_t;

/* Everything that depends on the flight condition: the step reads the
 * active bank while a preparation fills the other. */
typedef struct aef_sim_bank {
    aef_ssm_t ssm;   /* the condition's state space */
    aef_real_t mach;     /* Mach number */
    unsigned lo;         /* a schedule's interval (aef_schedule_locate) */
    aef_real_t w;        /*   and the upper table's weight */
    aef_model_mach_t aero; /* a schedule's model at mach (the ssm's model) */
    aef_real_t h;        /* step, s */
    aef_real_t dt;       /* grid sub-interval h / ngrid, s */
    aef_real_t rho;      /* largest ||A_c|| dt */
    unsigned nconf;  /* 2^nj */
    unsigned ngrid;  /* N, sub-intervals per step */
    unsigned nterms; /* K, Taylor terms over a sub-interval */
    aef_sim_conf_t conf[AEF_MAX_CONFIGS];
} aef_sim_bank_t;

/* A preparation of a condition in slices (aef_sim_prepare): where it
 * stands, and its own scratch (the step's is in use meanwhile). */
typedef struct aef_sim_prep {
    int phase;             /* 0: none in progress (sim_grid.c) */
    unsigned bank;         /* the bank it fills */
    unsigned c, j, i, k;   /* its cursors */
    unsigned sweeps;       /* balancing sweeps of the configuration */
    unsigned half;         /* which half of a Taylor row's product */
    int scaled;            /* the sweep so far scaled a row */
    aef_status_t status;   /* of the last preparation */
    unsigned long work;    /* multiply-adds of the last (or current) one */
    unsigned long slices;  /* aef_sim_prepare_run calls it took */
    aef_real_t xe[AEF_MAX_STATES], tv[AEF_MAX_STATES], tw[AEF_MAX_STATES];
    aef_real_t col[AEF_MAX_STATES], y[AEF_MAX_STATES];
    aef_real_t e[AEF_MAX_FORCING], acc[AEF_MAX_DOFS];
    aef_real_t rowbuf[2][AEF_SIM_ROW];
} aef_sim_prep_t;

typedef struct aef_sim {
    const aef_model_t *model;     /* the table, or a schedule's first */
    const aef_schedule_t *sched;  /* the schedule, or NULL for one table */
    aef_sim_bank_t bank[AEF_SIM_BANKS];
    unsigned active; /* the bank the step reads */
    aef_sim_prep_t prep;
    /* the state is xs[xi] (aef_sim_state); a step writes the other and
     * flips xi, so that no copy is made */
    aef_real_t xs[2][AEF_MAX_STATES];
    unsigned xi;
    aef_real_t t;                 /* time, s */
    int region[AEF_MAX_JOINTS];
    unsigned config; /* region[]'s configuration (aef_ssm_config) */
    aef_real_t f0[AEF_MAX_JOINTS][3]; /* joint j's constant force in region r at [r + 1] */
    /* joint displacements at the state (m or rad), jeps[xi], and their
     * rates, jrate[xi]: flipped with it */
    aef_real_t jeps[2][AEF_MAX_JOINTS];
    aef_real_t jrate[2][AEF_MAX_JOINTS];
    aef_real_t bound_joint; /* |eps_j| limit (m or rad), 0: none */
    aef_real_t bound_state; /* max |x_i| limit, 0: none */
    unsigned long steps, switches, slow_steps, switch_overflows;
    unsigned long ops_last, ops_max; /* multiply-adds per step (see Work) */
    /* scratch of the step (kept here so the stack stays small) */
    aef_real_t v[AEF_MAX_FORCING];
    int vzero; /* v holds the forcing of region[] with no input (u NULL) */
    aef_real_t x1[AEF_MAX_STATES]; /* the switch step's correction */
    aef_real_t xa[AEF_MAX_STATES];
    aef_real_t seg[AEF_MAX_STATES];
    aef_real_t coef[AEF_MAX_JOINTS][AEF_SIM_PAD(AEF_SIM_MAX_TERMS + 1)];
    aef_real_t gvals[AEF_MAX_JOINTS][AEF_SIM_PAD(2 * AEF_SIM_MAX_GRID)];
    aef_real_t cw[3][AEF_SIM_MAX_TERMS + 1]; /* the correction's series */
    int ready;
} aef_sim_t;

/*
 * aef_sim_init: set up for model (checked) at airspeed U > 0 (m/s), density
 * rho >= 0 (kg/m^3), step h > 0 (s); state zero, t = 0, no divergence
 * bound; the Mach number is the model's. Statuses of aef_ssm_build,
 * AEF_ERR_RANGE for h <= 0 or a step too long for the grid (||A_c|| h /
 * AEF_SIM_MAX_GRID needs more than AEF_SIM_MAX_TERMS Taylor terms: shorten
 * h or raise AEF_SIM_MAX_GRID), AEF_ERR_CONFIG (sim's type from a build
 * with other compile-time maxima: nothing written). A macro over
 * aef_sim_init_cfg (aefin/rt/config.h, "Init functions").
 */
#define aef_sim_init(sim, model, U, rho, h)                                  \
    aef_sim_init_cfg(AEF_CONFIG_ARGS(aef_sim_t), (sim), (model), (U), (rho), (h))
aef_status_t aef_sim_init_cfg(unsigned long signature, size_t size,
                              aef_sim_t *sim, const aef_model_t *model,
                              aef_real_t U, aef_real_t rho, aef_real_t h);

/*
 * aef_sim_init_schedule: the same over a schedule of tables
 * (aefin/rt/schedule.h, made by aef_schedule_init or
 * aef_schedule_from_blob), at Mach number mach within the schedule's
 * range: the model is the schedule's interpolated to mach, made inside
 * the preparation (its ROWS phase interpolates one row of the aerodynamic
 * matrices before forming that row of the state space, so a condition
 * change with a new Mach stays in slices). The schedule must outlive sim.
 * Statuses of aef_sim_init, and aef_schedule_locate's for mach
 * (AEF_ERR_RANGE outside the schedule, AEF_ERR_NONFINITE); AEF_ERR_DIM for
 * an empty schedule. A macro over aef_sim_init_schedule_cfg.
 */
#define aef_sim_init_schedule(sim, sched, U, rho, mach, h)                    \
    aef_sim_init_schedule_cfg(AEF_CONFIG_ARGS(aef_sim_t), (sim), (sched), (U), \
                              (rho), (mach), (h))
aef_status_t aef_sim_init_schedule_cfg(unsigned long signature, size_t size,
                                       aef_sim_t *sim, const aef_schedule_t *sched,
                                       aef_real_t U, aef_real_t rho, aef_real_t mach,
                                       aef_real_t h);

/* aef_sim_set_condition: new U, rho, h at the same Mach; keeps the state
 * and time. Runs a whole preparation (below) at once: it blocks for its
 * work, about aef_sim_t.prep.work multiply-adds. On failure the condition
 * before it stays in force (with AEF_SIM_BANKS 1, the simulator is
 * unusable until a successful call: aef_sim_step returns AEF_ERR_RANGE).
 * Statuses of aef_sim_init. aef_sim_set_condition_mach: the same with a
 * new Mach number, within the schedule's range (a simulator of one table:
 * its Mach only, else AEF_ERR_RANGE). */
aef_status_t aef_sim_set_condition(aef_sim_t *sim, aef_real_t U, aef_real_t rho,
                                   aef_real_t h);
aef_status_t aef_sim_set_condition_mach(aef_sim_t *sim, aef_real_t U, aef_real_t rho,
                                        aef_real_t mach, aef_real_t h);

/*
 * Changing the condition while the loop runs. aef_sim_prepare starts a
 * preparation of (U, rho, h) in the spare bank (it replaces one in
 * progress); each aef_sim_prepare_run then does a slice of it, units of
 * work until `budget` multiply-adds are spent (a unit is at most
 * AEF_SIM_UNIT_MAX(nx, nv) = nx (nx + nv) + 2 nx, at most one normal
 * step's work: with budget = aef_sim_step_work(sim), a slice costs at most
 * two normal steps). The slice that completes it makes the new condition
 * the active one before it returns, so the switch falls between two steps
 * (*done = 1). Meanwhile aef_sim_step runs on the old condition. The work
 * of a preparation (aef_sim_t.prep.work after it) is, per configuration,
 * K (nx + nv) applies of the state space for the sub-interval's
 * transition, N - 1 compositions of nx (nx + nv)^2, and O((K + N) nj nx r)
 * for the rows, plus O(n^2 (n + nx)) for the state space; the bundled
 * fin's tables take 0.73 and 0.96 million weighted multiply-adds (the
 * weights of sim_grid.c: instructions per multiply-add against the
 * step's), about 1450 slices of one normal step. RAM: the second bank,
 * sizeof(aef_sim_bank_t) (AEF_SIM_BANKS 2, the default; 1 saves it and
 * makes aef_sim_prepare return AEF_ERR_RANGE).
 * aef_sim_prepare: AEF_ERR_NULL, AEF_ERR_RANGE (not initialized, one bank,
 * U <= 0, rho < 0, h <= 0), AEF_ERR_NONFINITE. aef_sim_prepare_run:
 * AEF_ERR_NULL, AEF_ERR_RANGE (none in progress), or the status of a
 * preparation that failed (aef_sim_init's: the old condition stays).
 */
aef_status_t aef_sim_prepare(aef_sim_t *sim, aef_real_t U, aef_real_t rho, aef_real_t h);
/* aef_sim_prepare_mach: the same with a new Mach number (as
 * aef_sim_set_condition_mach); its interpolation is part of the slices. */
aef_status_t aef_sim_prepare_mach(aef_sim_t *sim, aef_real_t U, aef_real_t rho,
                                  aef_real_t mach, aef_real_t h);
aef_status_t aef_sim_prepare_run(aef_sim_t *sim, unsigned long budget, int *done);

/* The multiply-adds of a normal step at the active condition,
 * nx (nx + nv) + 2 nj (nx + nv): the natural slice budget. 0 for NULL. */
unsigned long aef_sim_step_work(const aef_sim_t *sim);

/* The active bank (its state space: aef_sim_active(sim)->ssm). */
const aef_sim_bank_t *aef_sim_active(const aef_sim_t *sim);

/* aef_sim_set_state: x (nx entries, finite) and time t (s). */
aef_status_t aef_sim_set_state(aef_sim_t *sim, const aef_real_t *x, aef_real_t t);

/* aef_sim_set_bounds: divergence guard; 0 disables a bound (both >= 0). */
aef_status_t aef_sim_set_bounds(aef_sim_t *sim, aef_real_t max_joint,
                                aef_real_t max_state);

/*
 * aef_sim_step: advance one step with inputs u (nu entries, held over the
 * step; NULL for zero). AEF_ERR_NONFINITE for a non-finite input (state not
 * advanced); AEF_DIVERGED when the new state crosses a bound or is not
 * finite (the new state is kept for inspection; further steps keep
 * returning AEF_DIVERGED until aef_sim_set_state).
 */
aef_status_t aef_sim_step(aef_sim_t *sim, const aef_real_t *u);

/* Accessors. aef_sim_state: nx states [q; q'; x_a]. */
const aef_real_t *aef_sim_state(const aef_sim_t *sim);
aef_status_t aef_sim_joint(const aef_sim_t *sim, unsigned j, aef_real_t *eps);
aef_status_t aef_sim_root_pitch(const aef_sim_t *sim, aef_real_t *theta);

#ifdef __cplusplus
}
#endif

#endif /* AEFIN_RT_SIM_H */
