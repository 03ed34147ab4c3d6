/*
 * aefin offline: the classic two-degree-of-freedom typical section
 * (plunge h, pitch alpha about the elastic axis) in incompressible flow,
 * with R.T. Jones' two-lag approximation of the Wagner function, written as
 * a model table (aefin/rt/model.h). It is the standard test case of
 * aeroelastic codes (Lee, Price & Wong, Prog. Aerospace Sci. 35, 1999) and
 * the validation case of the runtime.
 *
 * Per unit span, h positive down, alpha nose up (rad), semichord b:
 *   m h'' + S h_a'' ... :  M = [m, S; S, I],  S = x_alpha m b,
 *   I = r_alpha^2 m b^2, m = mu pi rho_ref b^2, K = diag(m w_h^2, I w_a^2),
 *   C = diag(2 zeta_h m w_h, 2 zeta_a I w_a).
 * Aerodynamics (Theodorsen, generalized forces [-L, M_alpha]) with
 *   C(p) = 1 - 0.165 p/(p + 0.0455) - 0.335 p/(p + 0.3),  p = s b / U,
 * exactly in minimum-state form (derivation in typical_section.c):
 *   A0 = 4 pi l r0, A1 = 4 pi (1 - psi1 - psi2) l r1 + noncirculatory,
 *   A2 = noncirculatory, D_i = -4 pi psi_i l, E_i = r0 - eps_i r1,
 *   R = -(eps1, eps2), with l = [-1; b (a + 1/2)], r0 = [0, b],
 *   r1 = [1, b (1/2 - a)].
 * Inputs: u0 = pitch moment (N m per m span), u1 = plunge force (N/m, down).
 * root_row picks alpha. With pitch freeplay, K_alpha moves from K into
 * joint 0 (c = [0, 1], stiffness K_alpha, half-gap delta, no preload).
 * Sensors: h'' (an accelerometer at the elastic axis, m/s^2), alpha (rad),
 * and with freeplay the joint's deflection alpha to estimate.
 *
 * Memory: everything lives in the caller's aef_section_t; its .model points
 * into it, so the object must not be copied or moved after the build.
 */
#ifndef AEFIN_TYPICAL_SECTION_H
#define AEFIN_TYPICAL_SECTION_H

#include "aefin/rt/model.h"

typedef struct aef_section_params {
    double b;           /* semichord, m, > 0 */
    double mu;          /* mass ratio m / (pi rho_ref b^2), > 0 */
    double a_h;         /* elastic axis aft of midchord, semichords, (-1, 1) */
    double x_alpha;     /* static unbalance S / (m b) */
    double r_alpha;     /* radius of gyration about the EA / b, > 0 */
    double omega_alpha; /* uncoupled pitch frequency, rad/s, > 0 */
    double omega_ratio; /* omega_h / omega_alpha, > 0 */
    double zeta_h;      /* plunge damping ratio, >= 0 */
    double zeta_alpha;  /* pitch damping ratio, >= 0 */
    double rho_ref;     /* density that fixes m from mu, kg/m^3, > 0 */
    double freeplay;    /* pitch half-gap, rad; < 0: no joint (linear) */
} aef_section_params_t;

typedef struct aef_section {
    double M[4], C[4], K[4], B[4], root_row[2];
    double joint_c[2], joint_k[1], joint_k_gap[1], joint_delta[1];
    double joint_offset[1], joint_preload[1];
    double A0[4], A1[4], A2[4], D[4], E[4], R[2];
    double sensor_row[6], sensor_kind[3];
    aef_model_t model;
} aef_section_t;

/* The Lee, Price & Wong case: mu 100, a_h -0.5, x_alpha 0.25, r_alpha 0.5,
 * omega_h/omega_alpha 0.2, no damping; b = 0.5 m, omega_alpha = 50 rad/s,
 * rho_ref = 1.225 kg/m^3, no freeplay. */
void aef_section_params_default(aef_section_params_t *p);

/*
 * aef_section_build: fill *out from *p, seal and check the model
 * (aef_model_seal: a caller changing out's arrays afterwards seals it
 * again). AEF_ERR_NULL, AEF_ERR_NONFINITE, AEF_ERR_RANGE for a parameter
 * outside its range, or the status of aef_model_seal.
 */
aef_status_t aef_section_build(const aef_section_params_t *p,
                               aef_section_t *out);

#endif /* AEFIN_TYPICAL_SECTION_H */
