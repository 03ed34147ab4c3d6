/*
 * aefin offline: limit cycles of a fin with freeplay at the root, in the
 * frequency domain (the reference paper's Figs. 10-11).
 *
 * At a root-pitch amplitude A (half-gap delta) the freeplay spring acts as
 * its describing function: K_root = Gamma(A/delta) K_link (aefin/rt/df.h,
 * the paper's Eq. 12), K_link the linked stiffness (a constant, or the
 * actuator's dynamic stiffness K_dyn(omega)). The flutter speed of the
 * linearized system at that stiffness is the speed of a limit cycle of
 * amplitude A; with K_dyn the iterative v-g (aefin/flutter/vg_iter.h) finds it.
 * Along a branch, a cycle is stable when dU/dA > 0 (a larger amplitude
 * needs more speed: a disturbance that grows the cycle meets more
 * damping), unstable when dU/dA < 0; where the flutter point jumps to
 * another mode the branch is discontinuous (reported as the branch index
 * changing).
 */
#ifndef AEFIN_LCO_H
#define AEFIN_LCO_H

#include "aefin/flutter/vg_iter.h"

/* The most amplitudes of one branch. */
#define AEF_LCO_MAX 4096

typedef struct aef_lco_point {
    double a_over_delta;   /* >= 1 (aef_root_scaled leaves it alone) */
    double gamma;          /* the describing function there (the scale) */
    double U, omega;       /* the cycle's speed (m/s) and frequency (rad/s) */
    unsigned branch;       /* the v-g branch that flutters */
    int stable;            /* +1 stable, -1 unstable, 0 unknown (end points) */
    aef_status_t status;   /* AEF_OK, or why there is no cycle at this A */
    unsigned iterations;   /* of the iterative v-g */
} aef_lco_point_t;

/*
 * aef_root_scaled: the flutter point (iterative v-g) with the root
 * stiffness scale[i] K_link (scale >= 0; K_link = k_link, or dyn(omega)
 * with user when dyn is not NULL) for i < n, each point starting from the
 * previous one's frequency: the paper's root-stiffness sweep (its Fig. 9,
 * scale = K / K_theta) and the frame of the LCO branches below. out[i]
 * gets gamma = scale[i], U, omega, branch, iterations and a status;
 * stable = 0. AEF_OK when at least one point was found; AEF_ERR_NULL,
 * AEF_ERR_RANGE, AEF_ERR_NOCONV (none).
 */
aef_status_t aef_root_scaled(const aef_vg_problem_t *p, const double *phi_r, double k_link,
                             aef_root_stiffness_fn dyn, void *user, unsigned n,
                             const double *scale, unsigned nk, const double *k,
                             const aef_vg_iter_opts_t *o, aef_lco_point_t *out);

/*
 * aef_lco_branch: p->K = K_s (without the root spring), phi_r (n); the
 * linked stiffness k_link (N m/rad, > 0) when dyn is NULL, else dyn(omega)
 * (with user); na <= AEF_LCO_MAX amplitudes a[] > 1, rising; nk reduced frequencies k for
 * the k-method; o as aef_vg_iterative's (o->omega_start, the first
 * iterate, is taken from the previous amplitude's cycle along the branch).
 * out (na) receives every amplitude, with a status each; the call returns
 * AEF_OK when at least one cycle was found. AEF_ERR_NULL, AEF_ERR_RANGE,
 * AEF_ERR_NOCONV (none found).
 */
aef_status_t aef_lco_branch(const aef_vg_problem_t *p, const double *phi_r, double k_link,
                            aef_root_stiffness_fn dyn, void *user, unsigned na, const double *a,
                            unsigned nk, const double *k, const aef_vg_iter_opts_t *o,
                            aef_lco_point_t *out);

#endif /* AEFIN_LCO_H */
