/*
 * aefin runtime: piecewise-linear springs and their describing functions.
 *
 * A joint of the model (an actuator load link, a fin root) is a spring
 * whose restoring force f depends on the relative displacement x of its two
 * ends. aefin's piecewise-linear spring covers freeplay (the reference
 * paper's Eq. 11), freeplay with an offset gap and a preload, and the
 * bilinear spring. With y = x - offset:
 *
 *     |y| <= delta :  f = k_gap y
 *      y  >  delta :  f =  k_gap delta + k (y - delta) + preload
 *      y  < -delta :  f = -k_gap delta + k (y + delta) - preload
 *
 * Freeplay is k_gap = 0, offset = 0, preload = 0. A linear spring is
 * delta = 0 and preload = 0. The bilinear spring is k_gap > 0.
 *
 * Describing functions (Gelb & Vander Velde, "Multiple-input describing
 * functions and nonlinear system design", 1968) replace the spring, for
 * a motion x(t) = B + A sin(omega t), by the equivalent linear stiffnesses
 * that reproduce the first harmonic and the mean of f(x(t)):
 *
 *     dynamic:  K_A = (1/(pi A))  integral_0^{2 pi} f(B + A sin th) sin th dth
 *     static:   N_B = (1/(2 pi B)) integral_0^{2 pi} f(B + A sin th) dth
 *
 * They are returned as ratios to the contact stiffness k. For freeplay with
 * no bias, K_A/k is the paper's Eq. 12:
 *
 *     K_A/k = 0                                                 for A <= delta
 *     K_A/k = 1 - (2/pi) (asin(d) + d sqrt(1 - d^2)), d = delta/A  otherwise
 *
 * which aefin evaluates in the cancellation-free form (2t - sin 2t)/pi with
 * t = acos(delta/A), accurate to a few ulps even for A just above delta.
 *
 * Units: any consistent set. Displacements (x, A, B, delta, offset) share one
 * unit (m for a translation, rad for a rotation); stiffnesses are force per
 * that unit (N/m or N m/rad); forces (f, preload) are N or N m.
 *
 * Errors (every function): AEF_ERR_NULL for a NULL pointer, AEF_ERR_NONFINITE
 * for a NaN or infinite input, AEF_ERR_RANGE for an input outside its range
 * (negative size, zero or negative k); outputs are left unchanged on error.
 *
 * Memory: no allocation, no static state; every function is reentrant and
 * does a bounded amount of work.
 */
#ifndef AEFIN_RT_DF_H
#define AEFIN_RT_DF_H

#include "aefin/rt/real.h"
#include "aefin/rt/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* A piecewise-linear spring; see the force law above. */
typedef struct aef_df_spring {
    aef_real_t k;       /* contact stiffness outside the gap, > 0 (N/m or N m/rad) */
    aef_real_t k_gap;   /* stiffness inside the gap, >= 0 (0 for freeplay) */
    aef_real_t delta;   /* half-gap, >= 0 (m or rad) */
    aef_real_t offset;  /* centre of the gap, finite (m or rad) */
    aef_real_t preload; /* force step at contact, >= 0 (N or N m) */
} aef_df_spring_t;

/* Result of the dual-input describing function (bias B, amplitude A). */
typedef struct aef_df_result {
    aef_real_t dynamic_ratio; /* K_A / k: first-harmonic (in-phase) stiffness
                             ratio, dimensionless */
    aef_real_t static_ratio;  /* N_B / k: static (mean) stiffness ratio,
                             dimensionless; for B = 0 the incremental ratio
                             (dF_mean/dB)/k, which is the limit of N_B/k
                             when the spring is odd about 0 */
    aef_real_t mean_force;    /* mean of f over one period, N or N m */
    aef_real_t ddynamic_dA;   /* d(K_A/k)/dA at fixed B, 1/(m or rad) */
} aef_df_result_t;

/*
 * aef_df_spring_check: validate a spring (k > 0 and finite; k_gap, delta,
 * preload >= 0 and finite; offset finite). k_gap may exceed k (a hardening
 * spring). Returns AEF_OK, AEF_ERR_NULL, AEF_ERR_NONFINITE or AEF_ERR_RANGE.
 */
aef_status_t aef_df_spring_check(const aef_df_spring_t *spring);

/*
 * aef_df_force: restoring force f(x) of a spring at relative displacement x
 * (m or rad). *force in N or N m. At |y| = delta exactly the contact side
 * is taken (f continuous there unless preload > 0).
 */
aef_status_t aef_df_force(const aef_df_spring_t *spring, aef_real_t x,
                          aef_real_t *force);

/*
 * aef_df_dual: dual-input describing function of a spring for the motion
 * x = bias + amplitude sin(omega t). amplitude >= 0 (m or rad); bias any
 * finite value (m or rad). For amplitude = 0 the ratios are the tangent
 * stiffness at the bias (gap side at a kink), ddynamic_dA = 0.
 * AEF_ERR_SINGULAR when preload > 0 and a contact threshold lies exactly at
 * bias +- amplitude (the derivative ddynamic_dA or the incremental static
 * stiffness is unbounded there).
 */
aef_status_t aef_df_dual(const aef_df_spring_t *spring, aef_real_t amplitude,
                         aef_real_t bias, aef_df_result_t *result);

/*
 * aef_df_spring_ratio: single-input describing function K_A/k of a spring
 * (bias 0), amplitude >= 0 (m or rad). Same statuses as aef_df_dual.
 */
aef_status_t aef_df_spring_ratio(const aef_df_spring_t *spring,
                                 aef_real_t amplitude, aef_real_t *ratio);

/*
 * aef_df_freeplay: the paper's Eq. 12, K_eq/k of a freeplay spring of
 * half-gap delta >= 0 for amplitude >= 0 (same unit). 0 for
 * amplitude <= delta; 1 for delta = 0 (a linear spring).
 */
aef_status_t aef_df_freeplay(aef_real_t amplitude, aef_real_t delta, aef_real_t *ratio);

/*
 * aef_df_freeplay_dA: d(K_eq/k)/dA of a freeplay spring, 1/(unit of A):
 * 4 sqrt(1 - d^2) d / (pi A) with d = delta/A for A > delta, else 0
 * (continuous at A = delta). amplitude > 0, delta >= 0.
 */
aef_status_t aef_df_freeplay_dA(aef_real_t amplitude, aef_real_t delta,
                                aef_real_t *dratio_dA);

/*
 * Tolerance of the inverse: the contact angle is solved to a few ulps, so
 * Gamma(returned A/delta) equals the wanted ratio to AEF_DF_INV_RTOL
 * relative. Below ratio ~1e-6 (A/delta - 1 < ~1e-4) merely rounding A/delta
 * to the real type moves Gamma by 1.5 (A/delta)/(A/delta - 1) ulps, which then
 * dominates: work with the contact angle there, not with A/delta.
 */
#define AEF_DF_INV_RTOL (AEF_R(900.0) * AEF_REAL_EPS) /* 1e-13 in double */

/*
 * aef_df_freeplay_inverse: the amplitude ratio A/delta at which a freeplay
 * spring's K_eq/k equals ratio, 0 < ratio < 1 (AEF_ERR_RANGE outside: 0 is
 * reached by every A <= delta and 1 only as A -> infinity). Newton's method
 * on the contact angle, safeguarded by bisection: converges for every
 * ratio in range within 200 iterations, else AEF_ERR_NOCONV.
 */
aef_status_t aef_df_freeplay_inverse(aef_real_t ratio, aef_real_t *a_over_delta);

/*
 * aef_df_spring_inverse: the amplitude A (m or rad) at which a symmetric
 * spring (offset = 0, preload = 0, delta > 0, k_gap != k) has the single-
 * input ratio K_A/k = ratio, strictly between k_gap/k and 1 (for such a
 * spring K_A/k = k_gap/k + (1 - k_gap/k) Gamma(A/delta), Gamma the freeplay
 * function). AEF_ERR_RANGE for a spring outside that family or a ratio
 * outside that open interval.
 */
aef_status_t aef_df_spring_inverse(const aef_df_spring_t *spring,
                                   aef_real_t ratio, aef_real_t *amplitude);

#ifdef __cplusplus
}
#endif

#endif /* AEFIN_RT_DF_H */
