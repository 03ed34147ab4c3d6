/*
 * aefin offline: the steady vortex-lattice method (VLM).
 *
 * Each box of an aefin/aero/aero_mesh.h mesh carries a horseshoe vortex: its
 * quarter-chord line plus two trailing legs to x = +infinity. The normal
 * velocity each induces at every three-quarter-chord control point, per
 * unit circulation (m/s per m^2/s), forms the aerodynamic influence matrix
 * AIC. Compressibility by Prandtl-Glauert: the geometry is stretched to
 * x / beta, beta = sqrt(1 - M^2), and the incompressible problem solved
 * there; the circulations returned give the compressible loads directly:
 * lift per box rho U Gamma l_y (l the quarter-chord vector), so
 * C_L = 2 sum Gamma_j l_y,j / (U S).
 *
 * Symmetry: 0 none; +1 a symmetric image about the plane y = 0 (a half
 * model of a wing symmetric in its motion); -1 antisymmetric.
 */
#ifndef AEFIN_VLM_H
#define AEFIN_VLM_H

#include "aefin/aero/aero_mesh.h"

/* aic: nbox x nbox row-major, caller's. AEF_ERR_RANGE for mach outside
 * [0, 1) or symmetry outside {-1, 0, 1}. */
aef_status_t aef_vlm_aic(const aef_aero_mesh_t *mesh, double mach, int symmetry,
                         double *aic);

/* Row i (< nbox) of the AIC into row (nbox, caller's); arguments as
 * aef_vlm_aic's, not checked (for callers that build matrices by rows). */
void aef_vlm_aic_row(const aef_aero_mesh_t *mesh, double mach, int symmetry, unsigned i,
                     double *row);

/*
 * aef_vlm_solve: circulations gamma (nbox, m^2/s per unit rhs) with
 * AIC gamma = rhs; rhs_i = -(V_inf . n_i) - (surface normal velocity),
 * m/s (for an angle of attack alpha, rad: rhs_i = -U sin(alpha) n_z,i).
 * AEF_ERR_SINGULAR, AEF_ERR_NOMEM, or aef_vlm_aic's statuses.
 */
aef_status_t aef_vlm_solve(const aef_aero_mesh_t *mesh, double mach, int symmetry,
                           const double *rhs, double *gamma);

#endif /* AEFIN_VLM_H */
