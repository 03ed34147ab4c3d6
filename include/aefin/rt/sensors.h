/*
 * aefin runtime: a model table's sensor outputs (aefin/rt/model.h,
 * "Sensors") at a state of its state space.
 *
 * y = Cy x + Dy u in each contact region: a position-like output (the
 * root encoder, a motor angle, the freeplay joint's deflection) is its row
 * times q; an acceleration is its row times q'', which the state
 * derivative gives (aef_ssm_rhs: Mbar^-1 of the stiffness, damping,
 * aerodynamic and joint forces and B u at the ssm's flight condition), so
 * that Cy and Dy depend on the condition and on the joints' regions, and
 * are never stored.
 *
 * Memory: nothing allocated; the caller's arrays. No stdio.
 */
#ifndef AEFIN_RT_SENSORS_H
#define AEFIN_RT_SENSORS_H

#include "aefin/rt/ssm.h"

#ifdef __cplusplus
extern "C" {
#endif

/*
 * aef_sensors_eval: the n_y outputs of ssm's model (in its units: m or rad
 * for a position-like one, m/s^2 or rad/s^2 for an acceleration) at state x
 * (nx entries, aefin/rt/ssm.h) with inputs u (nu entries; NULL for zero),
 * into y (n_y entries, the caller's; nothing written for n_y = 0).
 * AEF_ERR_NULL for a NULL ssm, x or y (y may be NULL when n_y = 0). Work:
 * n_y n multiply-adds, and one state derivative (O(n nx)) when the model
 * has an acceleration output; stack about 8 (AEF_MAX_STATES + AEF_MAX_DOFS)
 * bytes.
 */
aef_status_t aef_sensors_eval(const aef_ssm_t *ssm, const aef_real_t *x, const aef_real_t *u,
                              aef_real_t *y);

#ifdef __cplusplus
}
#endif

#endif /* AEFIN_RT_SENSORS_H */
