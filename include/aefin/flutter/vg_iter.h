/*
 * aefin offline: the reference paper's iterative v-g with a
 * frequency-dependent root stiffness (the actuator's dynamic stiffness).
 *
 * The stiffness is K(omega) = K_s + K_root(omega) phi_r^T phi_r, K_s the
 * structure's without the root spring, phi_r (n) the root-pitch row of the
 * modes, K_root complex (N m/rad; its phase is the actuator's loss). From
 * omega_0 (the flutter frequency with K_root(omega_start), or a given
 * one) the k-method (aefin/flutter/vg.h) is solved with K(omega_i) for the
 * flutter frequency omega_{i+1}, until |omega_{i+1} - omega_i| <= tol
 * omega_i (the paper's 1 %: tol 0.01), or until K_root(omega_{i+1}) is
 * the K_root just used (a frequency-independent root: one iteration, the
 * plain v-g's result). Reported: the flutter point, the
 * iterations, and each iterate. AEF_ERR_NOCONV when no flutter is found
 * at an iterate, or the iterates have not settled after max_iter (an
 * oscillation between two branches looks like this: the history shows it).
 */
#ifndef AEFIN_VG_ITER_H
#define AEFIN_VG_ITER_H

#include "aefin/flutter/vg.h"

/* K_root at omega (rad/s) into *K; nonzero if omega is outside its data. */
typedef int (*aef_root_stiffness_fn)(double omega, double complex *K, void *user);

typedef struct aef_vg_iter_opts {
    double tol;            /* relative, > 0 (default 0.01) */
    unsigned max_iter;     /* >= 1 (default 30) */
    double omega_start;    /* rad/s, > 0: K_root(omega_start) for the first
                              solve (default 0: the caller must set it) */
} aef_vg_iter_opts_t;

typedef struct aef_vg_iter_result {
    aef_vg_point_t flutter;
    unsigned branch, iterations;
    double omega[64];      /* the iterates, omega[0] = omega_start */
} aef_vg_iter_result_t;

/*
 * aef_vg_iterative: p->K is K_s (n x n); phi_r (n). nk reduced
 * frequencies k as for aef_vg_flutter. AEF_ERR_RANGE (options, or K_root
 * undefined at an iterate), AEF_ERR_NOCONV, statuses of aef_vg_flutter.
 */
aef_status_t aef_vg_iterative(const aef_vg_problem_t *p, const double *phi_r,
                              aef_root_stiffness_fn root, void *user, unsigned nk,
                              const double *k, const aef_vg_iter_opts_t *o,
                              aef_vg_iter_result_t *r);

#endif /* AEFIN_VG_ITER_H */
