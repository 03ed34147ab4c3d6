/*
 * aefin offline: strip-theory generalized aerodynamic forces (Theodorsen),
 * the classic quick check for beam-model wings.
 *
 * Each spanwise strip is a two-dimensional section in incompressible flow
 * with Theodorsen's oscillatory lift and moment (time dependence
 * e^{+i omega t}). At a strip of semichord b, elastic axis a semichords aft
 * of midchord, plunge h (m, positive DOWN) and pitch alpha (rad, nose up)
 * about that axis, the lift L (up) and moment M (nose up, about the axis)
 * per unit span are
 *   -L = 2 pi q b [A00 h/b + A01 alpha],
 *    M = 2 pi q b^2 [A10 h/b + A11 alpha],       q = rho U^2 / 2,
 * with, at the strip's reduced frequency k = omega b / U and C = C(k),
 *   A00 = k^2 - 2 i k C,                A01 = -(i k + a k^2 + 2 C (1 + i k (1/2 - a))),
 *   A10 = -a k^2 + 2 i k (a + 1/2) C,   A11 = -i k (1/2 - a) + k^2 (1/8 + a^2)
 *                                             + 2 (a + 1/2) C (1 + i k (1/2 - a)).
 * The generalized forces of modes i, j over strips of width w are then
 *   Q_ij = 2 pi sum w [h_i (A00 h_j + b A01 alpha_j)
 *                      + b alpha_i (A10 h_j + b A11 alpha_j)]
 * so that mode i's generalized force is q Q_ij eta_j: the same convention
 * as the doublet-lattice GAFs (aefin/aero/gaf.h), with a table's reduced
 * frequency k = omega b_ref / U (each strip at k b / b_ref).
 * No compressibility correction and no tip loss: strip theory
 * overestimates the lift of low-aspect-ratio wings (the Goland wing's
 * test shows by how much against the doublet lattice).
 */
#ifndef AEFIN_STRIP_H
#define AEFIN_STRIP_H

#include <complex.h>

#include "aefin/rt/status.h"

/* Theodorsen's function C(k) = H1(k) / (H1(k) + i H0(k)) (Hankel
 * functions of the second kind), k >= 0; C(0) = 1. */
double complex aef_theodorsen(double k);

/* The section matrix A (row-major 2 x 2, above) at reduced frequency
 * k >= 0, elastic axis a (semichords aft of midchord, in (-1, 1)). */
void aef_strip_section(double k, double a, double complex A[4]);

/* Spanwise strips: ns stations, each with its width w (m, > 0), semichord
 * b (m, > 0) and elastic axis a (semichords aft of midchord); the caller
 * owns the arrays. */
typedef struct aef_strips {
    unsigned ns;
    const double *w, *b, *a;
} aef_strips_t;

/*
 * aef_strip_gaf: Q (nk x nm x nm, row-major as aefin/aero/gaf.h's) for nk
 * reduced frequencies k >= 0 (based on b_ref, m, > 0) and nm modes given
 * at the stations by h (nm x ns, m per modal unit, positive down) and
 * alpha (nm x ns, rad per modal unit, nose up). AEF_ERR_NULL,
 * AEF_ERR_RANGE (a width or semichord not positive, |a| >= 1, k < 0).
 */
aef_status_t aef_strip_gaf(const aef_strips_t *s, unsigned nm, const double *h,
                           const double *alpha, double b_ref, unsigned nk, const double *k,
                           double complex *Q);

/*
 * aef_strip_beam_stations: stations at the two Gauss points of each of the
 * nn - 1 elements of a beam along the span (node positions y[nn], m,
 * rising), with the mode shapes interpolated as the beam element does:
 * deflection z (m, positive UP) Hermite-cubic from the nodal z and slope
 * dz/dy, twist linear. Inputs per mode (nm x nn): z, dzdy, twist (rad,
 * nose up); outputs (caller's): ys[2 (nn - 1)] (station positions), w
 * (widths), and h (positive down), alpha (nm x 2 (nn - 1)).
 * AEF_ERR_NULL, AEF_ERR_RANGE (nn < 2 or y not rising).
 */
aef_status_t aef_strip_beam_stations(unsigned nn, const double *y, unsigned nm, const double *z,
                                     const double *dzdy, const double *twist, double *ys,
                                     double *w, double *h, double *alpha);

#endif /* AEFIN_STRIP_H */
