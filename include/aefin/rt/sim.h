/*
 * aefin runtime: fixed-step real-time integrator of the aeroelastic state
 * space (aefin/rt/ssm.h) with piecewise-linear (freeplay) joints.
 *
 * Method. Between joint switches the system is affine with constant
 * inputs over a step (zero-order hold), so each step is exact:
 *   x(t + h) = Phi_c x(t) + Gamma_c v,  Phi_c = exp(A_c h),
 *   Gamma_c = int_0^h exp(A_c s) ds Bv,  v = [u; f0(regions)],
 * with one [Phi_c | Gamma_c] per gap/contact configuration c, computed by
 * aef_sim_set_condition. A step whose end state lies in another region
 * for some joint, or whose cubic Hermite interpolant of a joint's motion
 * (end values and rates, O(h^4)) crosses a threshold in between (a graze),
 * is redone by exact Taylor segments (aef_ssm_taylor): each joint's
 * displacement is then a polynomial in time, the earliest threshold
 * crossing is located on it by sampling (8 points per segment) and
 * regula falsi (Illinois) to 1e-14 of the segment, the configuration is
 * switched there and the step is finished in the new one. A crossing of a
 * whole gap within one step is two switches in that step. At most
 * AEF_MAX_SWITCHES_PER_STEP switches are located per step; a step needing
 * more finishes in its last configuration and is counted in
 * switch_overflows (chattering at a threshold is the only way to get there).
 *
 * Cost. aef_sim_set_condition: for each of the 2^nj configurations,
 * (nx + nv) exact propagations of m_c AEF_TAYLOR_TERMS applies each, with
 * m_c = ceil(h aef_ssm_norm(A_c) / AEF_TAYLOR_THETA): O(2^nj m_c 16 (nx + nv)
 * n nx) flops plus the O(n^3) state-space build. aef_sim_step without a
 * switch: one (nx) x (nx + nv) matrix-vector product plus O(nj n); with
 * switches at most (AEF_MAX_SWITCHES_PER_STEP + 1) segments, each of
 * m_c (2 AEF_TAYLOR_TERMS) applies. No allocation, no factorization in the
 * step; no function pointers.
 *
 * Memory: aef_sim_t is the caller's (static storage is fine) and holds
 * everything; it keeps a pointer to the model, which must outlive it.
 */
#ifndef AEFIN_RT_SIM_H
#define AEFIN_RT_SIM_H

#include "aefin/rt/config.h"
#include "aefin/rt/model.h"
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

typedef struct aef_sim {
    aef_ssm_t ssm;
    double h;       /* step, s */
    unsigned nconf; /* 2^nj */
    unsigned sub[AEF_MAX_CONFIGS];  /* Taylor substeps per full step */
    double norm[AEF_MAX_CONFIGS];   /* balanced ||A_c||_inf, 1/s */
    double pg[AEF_MAX_CONFIGS][AEF_SIM_ROWS_PAD * AEF_SIM_ROW]; /* [Phi|Gamma] */
    double x[AEF_MAX_STATES]; /* state */
    double t;                 /* time, s */
    int region[AEF_MAX_JOINTS];
    double jeps[AEF_MAX_JOINTS];  /* joint displacements at x (m or rad) */
    double jrate[AEF_MAX_JOINTS]; /* and their rates */
    double bound_joint; /* |eps_j| limit (m or rad), 0: none */
    double bound_state; /* max |x_i| limit, 0: none */
    unsigned long steps, switches, slow_steps, switch_overflows;
    /* scratch of the step (kept here so the stack stays small) */
    double v[AEF_MAX_FORCING];
    double x1[AEF_MAX_STATES];
    double seg[AEF_MAX_STATES];
    double work[2 * AEF_MAX_STATES];
    double coef[AEF_MAX_JOINTS * (AEF_TAYLOR_TERMS + 1)];
    double acc[AEF_MAX_DOFS];
    int ready;
} aef_sim_t;

/*
 * aef_sim_init: set up for model (checked) at airspeed U > 0 (m/s), density
 * rho >= 0 (kg/m^3), step h > 0 (s); state zero, t = 0, no divergence
 * bound. Statuses of aef_ssm_build, AEF_ERR_RANGE for h <= 0 or a step so
 * long that a configuration would need more than 10^6 Taylor substeps.
 */
aef_status_t aef_sim_init(aef_sim_t *sim, const aef_model_t *model, double U,
                          double rho, double h);

/* aef_sim_set_condition: new U, rho, h; keeps the state and time. Cost as
 * documented above. On failure the simulator is unusable until a
 * successful call (aef_sim_step returns AEF_ERR_RANGE). */
aef_status_t aef_sim_set_condition(aef_sim_t *sim, double U, double rho,
                                   double h);

/* aef_sim_set_state: x (nx entries, finite) and time t (s). */
aef_status_t aef_sim_set_state(aef_sim_t *sim, const double *x, double t);

/* aef_sim_set_bounds: divergence guard; 0 disables a bound (both >= 0). */
aef_status_t aef_sim_set_bounds(aef_sim_t *sim, double max_joint,
                                double max_state);

/*
 * aef_sim_step: advance one step with inputs u (nu entries, held over the
 * step; NULL for zero). AEF_ERR_NONFINITE for a non-finite input (state not
 * advanced); AEF_DIVERGED when the new state crosses a bound or is not
 * finite (the new state is kept for inspection; further steps keep
 * returning AEF_DIVERGED until aef_sim_set_state).
 */
aef_status_t aef_sim_step(aef_sim_t *sim, const double *u);

/* Accessors. aef_sim_state: nx states [q; q'; x_a]. */
const double *aef_sim_state(const aef_sim_t *sim);
aef_status_t aef_sim_joint(const aef_sim_t *sim, unsigned j, double *eps);
aef_status_t aef_sim_root_pitch(const aef_sim_t *sim, double *theta);

#ifdef __cplusplus
}
#endif

#endif /* AEFIN_RT_SIM_H */
