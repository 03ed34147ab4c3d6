/*
 * aefin offline: the infinite-plate spline (Harder & Desmarais, J.
 * Aircraft 9(2), 1972) from structural points to aerodynamic points.
 *
 * The deflection of an infinite plate through the n structural points,
 *   w(x, y) = a0 + a1 x + a2 y + sum_i F_i r_i^2 ln r_i^2,
 *   r_i^2 = (x - x_i)^2 + (y - y_i)^2,
 * with sum F_i = sum x_i F_i = sum y_i F_i = 0 and w(x_i, y_i) = w_i,
 * is linear in the w_i: w(p) = sum_i G(p, i) w_i. It reproduces any rigid
 * motion (plunge, pitch, roll) exactly. Coordinates in m, in the plane of
 * the lifting surface.
 *
 * Memory: the caller owns G (np x n, row-major) and Gx (np x n, the x
 * derivatives, 1/m; NULL if not wanted).
 */
#ifndef AEFIN_SPLINE_H
#define AEFIN_SPLINE_H

#include "aefin/rt/status.h"

/*
 * aef_ips_build: interpolation matrices from n >= 3 structural points xy
 * (n x 2) to np points p (np x 2). AEF_ERR_SINGULAR when the structural
 * points are collinear (no plane through them is defined), AEF_ERR_RANGE
 * for n < 3, AEF_ERR_NOMEM.
 */
aef_status_t aef_ips_build(unsigned n, const double *xy, unsigned np,
                           const double *p, double *G, double *Gx);

#endif /* AEFIN_SPLINE_H */
