/*
 * aefin offline: natural cubic splines (second derivative zero at both
 * ends) through n >= 2 points x_i (rising), y_i. The second derivatives
 * M_i solve
 *   h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1}
 *     = 6 [(y_{i+1} - y_i)/h_i - (y_i - y_{i-1})/h_{i-1}],  M_0 = M_{n-1} = 0
 * (diagonally dominant: the Thomas algorithm). On [x_j, x_{j+1}], with
 * h = x_{j+1} - x_j, u = x - x_j, v = x_{j+1} - x:
 *   S(x) = (M_j v^3 + M_{j+1} u^3)/(6h) + (y_j/h - M_j h/6) v + (y_{j+1}/h - M_{j+1} h/6) u.
 * The data may be strided (every stride-th double), so one call serves a
 * column of a table or the real or imaginary parts of complex numbers.
 */
#ifndef AEFIN_NSPLINE_H
#define AEFIN_NSPLINE_H

#include <stddef.h>

/* M (strided like y, caller's), work 2 n doubles. */
void aef_nspline_m2(unsigned n, const double *x, const double *y, size_t stride, double *M,
                    double *work);

/* The interval j (0 <= j <= n-2) holding t, the last or first for t beyond. */
unsigned aef_nspline_interval(unsigned n, const double *x, double t);

/* S and S' at t in interval j (also beyond the ends: the end cubic
 * continues), from y and M strided alike. */
void aef_nspline_eval(const double *x, const double *y, const double *M, size_t stride,
                      unsigned j, double t, double *s, double *ds);

#endif /* AEFIN_NSPLINE_H */
