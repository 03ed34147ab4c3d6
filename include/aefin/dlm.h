/*
 * aefin offline: the doublet-lattice method (DLM) for oscillating
 * lifting surfaces in subsonic flow (Albano & Rodden, AIAA J. 7(2), 1969),
 * planar kernel, with the parabolic approximation of the incremental
 * kernel's numerator along each doublet line (Rodden, Giesing & Kalman
 * 1971) and Laschka's 11-term exponential fit of the kernel integral.
 *
 * Normalwash at the control points per unit pressure coefficient of each
 * box, w_i / U = sum_j D_ij dCp_j (dCp = (p_lower - p_upper)/q, positive
 * for lift; w along the box normal, +z), with D = D0 + D1: D0 the steady
 * part (the vortex lattice of aefin/vlm.h, dCp = 2 Gamma/(U chord)), D1
 * the oscillatory increment, which vanishes as k -> 0. Time dependence
 * e^{+i omega t}; reduced frequency k = omega b_ref / U. A surface
 * displacement z(x) (m, z up) gives w/U = dz/dx + i (k/b_ref) z.
 *
 * The parabolic approximation wants boxes no wider than about a quarter
 * of a wavelength 2 pi b_ref / k across the span. This version handles
 * planar surfaces (all boxes in one plane z = const; AEF_ERR_RANGE
 * otherwise).
 */
#ifndef AEFIN_DLM_H
#define AEFIN_DLM_H

#include <complex.h>

#include "aefin/aero_mesh.h"

/*
 * aef_dlm_matrix: D (nbox x nbox, row-major, complex, caller's) at Mach
 * in [0, 1) and reduced frequency k >= 0 (b_ref > 0, m), symmetry as in
 * aefin/vlm.h. AEF_ERR_RANGE, AEF_ERR_NOMEM.
 */
aef_status_t aef_dlm_matrix(const aef_aero_mesh_t *mesh, double mach, double k,
                            double b_ref, int symmetry, double complex *D);

/* aef_dlm_solve: dCp (nbox) with D dCp = w/U (nbox). AEF_ERR_SINGULAR. */
aef_status_t aef_dlm_solve(const aef_aero_mesh_t *mesh, double mach, double k,
                           double b_ref, int symmetry, const double complex *w_over_u,
                           double complex *dcp);

#endif /* AEFIN_DLM_H */
