/*
 * aefin offline: the actuator's drive train (the reference paper's Fig. 2,
 * Eqs. 1-9): an electric motor (inertia Jm, damping Cm and stiffness Km:
 * the servo's position loop, at the motor shaft) turns gear 1 (inertia
 * J1, reduction N1: theta_1 = theta_m / N1), which meshes with gear 2
 * (inertia J2) through the stiffness k1 and damping c1; gear 2 drives the
 * load links (JL, CL and their own support stiffness KL) through the
 * reduction N2 and the transmission stiffness k, which carries the
 * freeplay: the transmission error is eps = theta_n / N2 - theta_L and its
 * torque k f(eps), f the freeplay function of half-gap delta
 * (aefin/rt/df.h). The fin is held by the load links: theta_L is the fin's
 * root pitch.
 *
 * Generalized coordinates q = [theta_m, theta_n, theta_L] (rad). From the
 * kinetic, potential and dissipation functions
 *   T = (Jm + J1/N1^2) th_m'^2/2 + J2 th_n'^2/2 + JL th_L'^2/2
 *   V = Km th_m^2/2 + k1 (th_m/N1 - th_n)^2/2 + k eps^2/2 + KL th_L^2/2
 *   D = Cm th_m'^2/2 + c1 (th_m'/N1 - th_n')^2/2 + CL th_L'^2/2
 * which give Eqs. 1-9 term by term.
 *
 * Units: inertias kg m^2, dampings N m s/rad, stiffnesses N m/rad,
 * reductions dimensionless (> 0), delta rad.
 */
#ifndef AEFIN_DRIVE_TRAIN_H
#define AEFIN_DRIVE_TRAIN_H

#include <complex.h>
#include <stddef.h>

#include "aefin/rt/status.h"

typedef struct aef_drive_train {
    double Jm, Cm, Km;     /* motor */
    double J1, N1;         /* gear 1 */
    double k1, c1;         /* mesh between gears 1 and 2 */
    double J2, N2;         /* gear 2 */
    double k;              /* load-link transmission, with the freeplay */
    double delta;          /* freeplay half-gap on eps, rad (0: none) */
    double JL, CL, KL;     /* load links */
} aef_drive_train_t;

/*
 * aef_drive_train_check: AEF_OK, or AEF_ERR_RANGE with the reason in why
 * (may be NULL): inertias, dampings and stiffnesses must be finite and
 * >= 0; Jm, JL, N1, N2, k and k1 > 0; delta >= 0.
 */
aef_status_t aef_drive_train_check(const aef_drive_train_t *p, char *why, size_t why_len);

/*
 * aef_drive_train_matrices: M, C, K (3 x 3, row-major, caller's) over q,
 * K without the transmission spring k, and the joint row c (3): eps = c.q,
 * whose spring k (with the freeplay) acts as c^T k f(c.q) (the model
 * table's joint form, DESIGN.md). AEF_ERR_RANGE as aef_drive_train_check.
 */
aef_status_t aef_drive_train_matrices(const aef_drive_train_t *p, double *M, double *C,
                                      double *K, double *c);

/*
 * aef_drive_train_stiffness: the dynamic stiffness at the load links,
 * K(i omega) = T / theta_L for an external torque T on the load links
 * (motor torque command held), at omega >= 0 (rad/s), with the
 * transmission stiffness k_eff (N m/rad: k for the linear train, k times
 * a describing function with freeplay). Time dependence e^{+i omega t}.
 * AEF_ERR_RANGE (parameters, omega < 0, k_eff <= 0), AEF_ERR_SINGULAR at
 * an undamped resonance of the train with theta_L held.
 */
aef_status_t aef_drive_train_stiffness(const aef_drive_train_t *p, double omega, double k_eff,
                                       double complex *K);

/*
 * aef_drive_train_stiffness_light: the same with the gear inertias J1, J2
 * neglected (the paper's Eq. 10 assumption), in closed form: the load
 * links' own impedance in parallel with the train's three springs in
 * series, each reflected to the load side,
 *   K = ZL + 1 / (1/k_eff + 1/(N2^2 (k1 + i omega c1)) + 1/((N1 N2)^2 Zm)),
 *   ZL = KL - omega^2 JL + i omega CL,  Zm = Km - omega^2 Jm + i omega Cm.
 * (Derived from Eqs. 1-9 with J1 = J2 = 0; the extracted Eq. 10 of the
 * paper is the motor-torque form T_motor / theta_L of the same algebra.)
 */
aef_status_t aef_drive_train_stiffness_light(const aef_drive_train_t *p, double omega,
                                             double k_eff, double complex *K);

#endif /* AEFIN_DRIVE_TRAIN_H */
