/*
 * aefin runtime: the linear flutter speed of a model table at a density
 * (and, for a schedule, at the Mach number of the model handed in), so
 * that monitoring firmware can give the flutter margin, U_f - U, at the
 * present flight condition from the model itself.
 *
 * With every joint in contact (the linear system of the full stiffness),
 * U_f is the least airspeed in [u_lo, u_hi] where an oscillatory
 * eigenvalue (Im > 0) of the state matrix (aefin/rt/ssm.h) whose reduced
 * frequency Im b_ref / U lies within the fit's range (up to 1.1 k_max:
 * beyond it the rational functions extrapolate, and a root there means
 * nothing) crosses into the right half plane (its Re / |lambda| above
 * AEF_MARGIN_GTOL: a neutral mode the air does not touch stays out), found
 * on n_scan rising speeds and refined by bisection to rtol relative.
 * Eigenvalues by aef_eig_real (aefin/rt/eig.h). The offline tools' answer
 * (aefin/flutter/model_flutter.h) is this function.
 *
 * Work: n_scan + about log2(1 / rtol) state-space builds and eigenvalue
 * solves, each O(nx^3) (make test-embedded measures one on the bundled
 * fin's tables): a search is a background task, not a step's work.
 * Memory: the workspace is the caller's (about sizeof(aef_ssm_t) + 8
 * AEF_MAX_STATES^2 bytes; static storage is fine). No allocation, no stdio.
 */
#ifndef AEFIN_RT_MARGIN_H
#define AEFIN_RT_MARGIN_H

#include "aefin/rt/ssm.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The growth rate a root must exceed to count as crossed: rounding of
 * the eigenvalues keeps a neutral mode within it. */
#ifdef AEF_REAL_FLOAT
#define AEF_MARGIN_GTOL AEF_R(1e-4)
#else
#define AEF_MARGIN_GTOL AEF_R(1e-9)
#endif

typedef struct aef_margin_ws {
    aef_ssm_t ssm;
    aef_real_t a[AEF_MAX_STATES * AEF_MAX_STATES];
    aef_real_t wr[AEF_MAX_STATES], wi[AEF_MAX_STATES];
} aef_margin_ws_t;

/*
 * aef_flutter_speed: *U (m/s) and *omega (rad/s, the crossing root's
 * imaginary part there) of model m (a checked table; a schedule's model at
 * a Mach number, aef_schedule_view, carries no crc: seal a copy with
 * aef_model_seal first) at density rho (kg/m^3, >= 0), searched
 * in [u_lo, u_hi] (0 < u_lo < u_hi) on n_scan >= 2 speeds and refined to
 * rtol (> 0). AEF_ERR_NOCONV when nothing crosses in the range (or an
 * eigenvalue solve does not converge); AEF_ERR_RANGE for the arguments;
 * AEF_ERR_NULL; or aef_ssm_build's status. ws: the caller's workspace.
 */
aef_status_t aef_flutter_speed(const aef_model_t *m, aef_real_t rho, aef_real_t u_lo,
                               aef_real_t u_hi, unsigned n_scan, aef_real_t rtol,
                               aef_margin_ws_t *ws, aef_real_t *U, aef_real_t *omega);

/*
 * The same search a piece at a time, for a background task or a slow
 * loop: aef_margin_begin(s, m, rho, u_lo, u_hi, n_scan, rtol) with the
 * arguments of aef_flutter_speed (statuses AEF_ERR_NULL, AEF_ERR_RANGE),
 * then each aef_margin_run(s, ws, &done) does one evaluation (one
 * state-space build and eigenvalue solve: 270 to 440 thousand
 * instructions on Cortex-M7 for the bundled fin's tables, make
 * test-embedded) and sets *done when the search ends: AEF_OK with s->U
 * (m/s) and s->omega (rad/s), or AEF_ERR_NOCONV when nothing crosses in
 * the range, or an evaluation's failing status. AEF_ERR_RANGE when none is
 * in progress, AEF_ERR_NULL. aef_flutter_speed is this loop, so the two
 * give the same bits. An evaluation is the smallest piece (the eigenvalue
 * solve is not cut further): it is far longer than a control tick's step,
 * and belongs to a lower-priority task or to one call every few hundred
 * ticks. s is the caller's; it keeps a pointer to m.
 */
typedef struct aef_margin_search {
    const aef_model_t *m;
    aef_real_t rho, u_lo, u_hi, rtol;
    unsigned n_scan, j, it;
    int phase; /* 0 none, 1 scan, 2 bisection, 3 the last evaluation, 4 done */
    aef_real_t gprev, uprev, lo, hi;
    aef_real_t U, omega;   /* the result */
    unsigned long evals;   /* evaluations so far */
} aef_margin_search_t;

aef_status_t aef_margin_begin(aef_margin_search_t *s, const aef_model_t *m, aef_real_t rho,
                              aef_real_t u_lo, aef_real_t u_hi, unsigned n_scan, aef_real_t rtol);
aef_status_t aef_margin_run(aef_margin_search_t *s, aef_margin_ws_t *ws, int *done);

#ifdef __cplusplus
}
#endif

#endif /* AEFIN_RT_MARGIN_H */
