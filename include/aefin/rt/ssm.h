/*
 * aefin runtime: the aeroelastic state space of a model table at one flight
 * condition (airspeed U, density rho).
 *
 * States x = [q (n); q' (n); x_a (nl)], nx = 2 n + nl. With
 * q_dyn = rho U^2/2 and the DESIGN.md matrices on the modal block
 *   Mbar = M - q_dyn (b/U)^2 A2,  Cbar = C - q_dyn (b/U) A1,
 *   Kbar = K - q_dyn A0 + sum_j k_gap_j c_j^T c_j,
 * the motion is
 *   q''  = Mbar^-1 (-Kbar q - Cbar q' + q_dyn D x_a + B u
 *                   - sum_j c_j^T (dk_j [j in contact] eps_j + f0_j))
 *   x_a' = (U/b) R x_a + E xi'
 * where eps_j = c_j . q, dk_j = k_j - k_gap_j, and f0_j is the constant part
 * of joint j's force law in its region (aef_ssm_joint_constant). So in each
 * region combination the system is affine, x' = A_c x + [0; Bv v; 0], with
 * the forcing v = [u (nu); f0 (nj)]. A configuration c is a bit mask of the
 * joints in contact (bit j: joint j on either contact side).
 *
 * Memory: aef_ssm_t is the caller's (static storage is fine); it keeps a
 * pointer to the model, which must outlive it. No allocation, no stdio.
 * Sizes: see sizeof(aef_ssm_t) (about 8 (AEF_MAX_DOFS AEF_MAX_STATES +
 * 2 AEF_MAX_DOFS^2) bytes).
 */
#ifndef AEFIN_RT_SSM_H
#define AEFIN_RT_SSM_H

#include "aefin/rt/config.h"
#include "aefin/rt/model.h"
#include "aefin/rt/status.h"

#ifdef __cplusplus
extern "C" {
#endif

#define AEF_MAX_FORCING (AEF_MAX_INPUTS + AEF_MAX_JOINTS)

/* Relative pivot below which Mbar counts as singular: its LU pivots span
 * more than 1e13 in double, 1e9 in float. A span from scaling alone (the
 * bundled fin's gear inertia is 4e-6 of a modal mass) costs no accuracy
 * under partial pivoting; a span near the limit means a numerically
 * singular mass matrix. */
#ifdef AEF_REAL_FLOAT
#define AEF_SSM_PIVOT_RTOL AEF_R(1e-9)
#else
#define AEF_SSM_PIVOT_RTOL AEF_R(1e-13)
#endif

typedef struct aef_ssm {
    const aef_model_t *model;
    unsigned n, nm, nl, nj, nu;
    unsigned nx; /* states, 2 n + nl */
    unsigned nv; /* forcing inputs, nu + nj */
    aef_real_t U, rho, qdyn; /* m/s, kg/m^3, Pa */
    aef_real_t u_over_b;     /* U / b_ref, 1/s */
    /* accelerations: q'' = Z x + Bv v (gap configuration), n x nx, n x nv */
    aef_real_t Z[AEF_MAX_DOFS * AEF_MAX_STATES];
    aef_real_t Bv[AEF_MAX_DOFS * AEF_MAX_FORCING];
    aef_real_t dk[AEF_MAX_JOINTS]; /* k_j - k_gap_j */
    aef_real_t lu[AEF_MAX_DOFS * AEF_MAX_DOFS]; /* LU of Mbar, row-major */
    unsigned piv[AEF_MAX_DOFS];
    aef_real_t pmax, pmin; /* largest and smallest LU pivot magnitudes */
} aef_ssm_t;

/*
 * aef_ssm_build: form the state space of a checked model (aef_model_check
 * is run again here) at airspeed U > 0 (m/s) and density rho >= 0 (kg/m^3).
 * Errors: AEF_ERR_CONFIG (ssm's type from a build with other compile-time
 * maxima: nothing written), AEF_ERR_NULL, AEF_ERR_NONFINITE, AEF_ERR_RANGE
 * (U <= 0, rho < 0), AEF_ERR_SINGULAR (Mbar singular or pivots spanning
 * more than 1/AEF_SSM_PIVOT_RTOL), or the model's check status. Cost
 * O(n^3 + n^2 nx). A macro over aef_ssm_build_cfg (aefin/rt/config.h,
 * "Init functions").
 */
#define aef_ssm_build(ssm, model, U, rho)                                    \
    aef_ssm_build_cfg(AEF_CONFIG_ARGS(aef_ssm_t), (ssm), (model), (U), (rho))
aef_status_t aef_ssm_build_cfg(unsigned long signature, size_t size,
                               aef_ssm_t *ssm, const aef_model_t *model,
                               aef_real_t U, aef_real_t rho);

/*
 * The build in pieces, for a preparation that runs in slices
 * (aefin/rt/sim.h, aef_sim_prepare): aef_ssm_begin checks U and rho as
 * aef_ssm_build does and records the dimensions (the model is not checked
 * again: its caller has checked it); then aef_ssm_form_row for i = 0..n-1
 * (O(n nx) each), aef_ssm_factor_step for k = 0..n-1 (O((n - k)^2);
 * AEF_ERR_SINGULAR, at the last step also for pivots spanning more than
 * 1/AEF_SSM_PIVOT_RTOL), aef_ssm_solve_column for k = 0..nx+nv-1 (O(n^2))
 * and aef_ssm_finish (AEF_ERR_SINGULAR for a non-finite Z). aef_ssm_build
 * is these in order, after aef_model_check.
 */
aef_status_t aef_ssm_begin(aef_ssm_t *ssm, const aef_model_t *model, aef_real_t U,
                           aef_real_t rho);
void aef_ssm_form_row(aef_ssm_t *ssm, unsigned i);
aef_status_t aef_ssm_factor_step(aef_ssm_t *ssm, unsigned k);
void aef_ssm_solve_column(aef_ssm_t *ssm, unsigned k);
aef_status_t aef_ssm_finish(const aef_ssm_t *ssm);

/* Relative displacement eps_j = c_j . q (m or rad) and its rate of joint j
 * at state x; j < nj (not checked: internal use by validated callers). */
aef_real_t aef_ssm_joint_eps(const aef_ssm_t *ssm, unsigned j, const aef_real_t *x);
aef_real_t aef_ssm_joint_rate(const aef_ssm_t *ssm, unsigned j, const aef_real_t *x);

/* Region of joint j at relative displacement eps: +1 contact above the gap,
 * -1 contact below, 0 in the gap (|eps - offset| <= delta). Inline: the
 * integrator's step calls it once per joint. */
static inline int aef_ssm_region(const aef_ssm_t *ssm, unsigned j, aef_real_t eps)
{
    const aef_real_t y = eps - ssm->model->joint_offset[j];
    const aef_real_t d = ssm->model->joint_delta[j];
    return (y > d) ? 1 : (y < -d) ? -1 : 0;
}

/* Constant term f0 of joint j's force in region r (N or N m): the force is
 * k_gap eps + (r != 0) dk eps + f0. */
aef_real_t aef_ssm_joint_constant(const aef_ssm_t *ssm, unsigned j, int region);

/* Configuration bit mask of a region vector (nj entries). Inline, as
 * aef_ssm_region. */
static inline unsigned aef_ssm_config(const aef_ssm_t *ssm, const int *regions)
{
    unsigned j, c = 0;
    for (j = 0; j < ssm->nj; ++j) {
        c |= regions[j] != 0 ? 1u << j : 0u;
    }
    return c;
}

/*
 * aef_ssm_apply: dx = A_c x + [0; acc; 0] for configuration c, where acc
 * (n entries, may be NULL for none) is an added acceleration. x and dx must
 * not overlap. Cost ~ n nx + nl nm.
 */
void aef_ssm_apply(const aef_ssm_t *ssm, unsigned config, const aef_real_t *x,
                   const aef_real_t *acc, aef_real_t *dx);

/* aef_ssm_forcing: acc = Bv v, v = [u (nu); f0 (nj)], acc of n entries. */
void aef_ssm_forcing(const aef_ssm_t *ssm, const aef_real_t *v, aef_real_t *acc);

/*
 * aef_ssm_rhs: the full piecewise-linear right-hand side at state x and
 * inputs u (nu entries; NULL for zero): regions from x, then dx. This is the
 * function a reference integrator (CVODE) integrates. Writes the regions to
 * regions_out (nj entries) when not NULL.
 */
void aef_ssm_rhs(const aef_ssm_t *ssm, const aef_real_t *x, const aef_real_t *u,
                 aef_real_t *dx, int *regions_out);

/*
 * aef_ssm_norm: infinity norm (1/s) of A_c after balancing (aef_eig_balance),
 * the measure that sets the Taylor substeps: the Taylor series is the same
 * in any diagonally scaled basis, so the truncation bound may use the
 * smallest norm found, which is near the fastest eigenvalue's magnitude
 * (the raw norm of a second-order system is ~omega^2). work: nx * nx doubles.
 */
aef_real_t aef_ssm_norm(const aef_ssm_t *ssm, unsigned config, aef_real_t *work);

/*
 * aef_ssm_taylor: exact propagation of x' = A_c x + [0; acc; 0] over tau
 * seconds from x0, as `substeps` Taylor segments of AEF_TAYLOR_TERMS terms
 * (substeps >= ceil(aef_ssm_norm tau / AEF_TAYLOR_THETA) keeps the
 * truncation below 1e-18 relative, in the balanced norm, per segment). x_end, x0 may be the same array.
 * coef (optional, NULL for none): for a single segment (substeps = 1),
 * receives the polynomial of each joint's eps in normalized time
 * s = t/tau, eps_j(s tau) = sum_k coef[j * (AEF_TAYLOR_TERMS + 1) + k] s^k.
 * work: 2 nx doubles. Cost substeps * AEF_TAYLOR_TERMS applies.
 */
#define AEF_TAYLOR_TERMS 16
#define AEF_TAYLOR_THETA AEF_R(0.5)
void aef_ssm_taylor(const aef_ssm_t *ssm, unsigned config, const aef_real_t *x0,
                    const aef_real_t *acc, aef_real_t tau, unsigned substeps,
                    aef_real_t *x_end, aef_real_t *coef, aef_real_t *work);

/*
 * aef_ssm_dense: A_c as a dense nx x nx row-major matrix into a (caller's,
 * nx * nx doubles).
 */
void aef_ssm_dense(const aef_ssm_t *ssm, unsigned config, aef_real_t *a);

/* aef_ssm_dense_row: row r (0..nx-1) of A_c into row (nx entries). */
void aef_ssm_dense_row(const aef_ssm_t *ssm, unsigned config, unsigned r,
                       aef_real_t *row);

/*
 * aef_ssm_eigenvalues: eigenvalues (1/s) of A_c, e.g. config 0 (all joints
 * in the gap) or (1 << nj) - 1 (all in contact). wr, wi: nx entries each,
 * complex pairs adjacent with positive imaginary part first; work: nx * nx
 * doubles. AEF_ERR_RANGE for a config outside [0, 2^nj), AEF_ERR_NOCONV
 * when the QR iteration does not converge (30 iterations per eigenvalue).
 */
aef_status_t aef_ssm_eigenvalues(const aef_ssm_t *ssm, unsigned config,
                                 aef_real_t *wr, aef_real_t *wi, aef_real_t *work);

#ifdef __cplusplus
}
#endif

#endif /* AEFIN_RT_SSM_H */
