/*
 * aefin offline: flutter of a model table's state space (aefin/rt/ssm.h),
 * the time-domain model's own answer: the runtime's aef_flutter_speed
 * (aefin/rt/margin.h, which says how the crossing is judged) refined to
 * 1e-10 relative, with its workspace on the heap.
 */
#ifndef AEFIN_MODEL_FLUTTER_H
#define AEFIN_MODEL_FLUTTER_H

#include "aefin/rt/model.h"

/* *U (m/s) and *omega (rad/s, the root's imaginary part there).
 * AEF_ERR_NOCONV when nothing crosses (or an eigenvalue solve does not
 * converge); AEF_ERR_RANGE (0 < u_lo < u_hi, n_scan >= 2, rho >= 0),
 * AEF_ERR_NOMEM, or aef_ssm_build's status. */
aef_status_t aef_model_flutter(const aef_model_t *m, double rho, double u_lo, double u_hi,
                               unsigned n_scan, double *U, double *omega);

#endif /* AEFIN_MODEL_FLUTTER_H */
