/*
 * aefin runtime: eigenvalues of a real general matrix, without LAPACK, for
 * stability checks in firmware and tests: balancing (Parlett-Reinsch),
 * reduction to Hessenberg form by stabilized elementary similarity
 * transformations, and the Francis double-shift QR iteration (Wilkinson &
 * Reinsch, Handbook for Automatic Computation II, 1971).
 */
#ifndef AEFIN_RT_EIG_H
#define AEFIN_RT_EIG_H

#include "aefin/rt/real.h"
#include "aefin/rt/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/*
 * aef_eig_real: eigenvalues of the n x n row-major matrix a (destroyed).
 * wr, wi: n entries each; a complex pair is stored adjacent, positive
 * imaginary part first. AEF_ERR_NULL, AEF_ERR_RANGE (n = 0),
 * AEF_ERR_NONFINITE (a non-finite entry), AEF_ERR_NOCONV (no convergence in
 * 30 iterations for some eigenvalue). Work O(n^3), no allocation.
 */
aef_status_t aef_eig_real(aef_real_t *a, unsigned n, aef_real_t *wr, aef_real_t *wi);

/*
 * aef_eig_balance: replace the n x n row-major a by D^-1 a D with D a
 * diagonal of powers of 2 (exact) that makes row and column norms close;
 * the eigenvalues are unchanged and the norm usually drops to near the
 * spectral radius (e.g. [0 1; -w^2 0] -> [0 w; -w 0]).
 */
void aef_eig_balance(aef_real_t *a, unsigned n);

/* aef_eig_balance_row: one row i (1..n) of a balancing sweep, O(n): 1 when
 * it scaled row and column i; aef_eig_balance repeats sweeps of rows 1..n
 * until none scales (a preparation in slices runs them one by one). */
int aef_eig_balance_row(aef_real_t *a, unsigned n, unsigned i);

#ifdef __cplusplus
}
#endif

#endif /* AEFIN_RT_EIG_H */
