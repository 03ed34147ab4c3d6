/* aefin offline, FE modes: subspace iteration on banded matrices (private). */
#ifndef AEFIN_FEM_SUBSPACE_H
#define AEFIN_FEM_SUBSPACE_H

#include "aefin/rt/status.h"

/*
 * The `count` lowest eigenpairs of K x = lambda M x, K positive
 * semidefinite and M positive definite, both n x n symmetric in LAPACK's
 * upper band storage (column-major, half-bandwidth `band`, leading
 * dimension band + 1). Subspace iteration (Bathe) with a block of
 * p = max(2 count, count + 8) vectors, inverse iteration on K - sigma M
 * (banded Cholesky; sigma = 0, or slightly negative when K is singular),
 * Rayleigh-Ritz each step (after an M-orthonormalization), until the
 * wanted eigenvalues change by less than 1e-12 relative, or stop improving
 * below 1e-8 (the rounding floor of an ill-conditioned model). lambda: count; x: n x count column-major,
 * M-orthonormal. AEF_ERR_NOCONV after 500 iterations; AEF_ERR_NOT_PD if
 * M or the shifted K cannot be factored; AEF_ERR_NOMEM.
 */
aef_status_t aef_fem_subspace(unsigned n, unsigned band, const double *kb,
                              const double *mb, unsigned count, double *lambda,
                              double *x, unsigned *iterations);

#endif /* AEFIN_FEM_SUBSPACE_H */
