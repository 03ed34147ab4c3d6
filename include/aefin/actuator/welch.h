/*
 * aefin offline: Welch spectral estimates and the H1 frequency response.
 *
 * The records x (input) and y (output), n samples at fs Hz, are cut into
 * segments of nseg samples overlapping by the fraction overlap, each
 * multiplied by the periodic Hann window w_i = (1 - cos(2 pi i / nseg))/2
 * and transformed (FFTW3). One-sided densities at f_k = k fs / nseg,
 * k = 0 .. nseg/2:
 *   Sxx = (2 / (fs U K)) sum over segments |X_k|^2   (U = sum w_i^2,
 *   K segments; not doubled at k = 0 and at the Nyquist bin),
 *   likewise Syy, and Sxy = (2 / (fs U K)) sum conj(X_k) Y_k, so that
 *   H1 = Sxy / Sxx estimates Y/X unbiased by noise on y, and the
 *   coherence gamma^2 = |Sxy|^2 / (Sxx Syy) is in [0, 1].
 * Units: Sxx in (x's unit)^2 / Hz (the sum of S df over the bins is the
 * record's mean square: Parseval).
 */
#ifndef AEFIN_WELCH_H
#define AEFIN_WELCH_H

#include <complex.h>
#include <stddef.h>

#include "aefin/rt/status.h"

/*
 * aef_welch: the nseg/2 + 1 bins of Sxx, Syy (may be NULL) and Sxy (may
 * be NULL; then y is not read and may be NULL), caller's arrays.
 * nseg even, >= 8, <= n; overlap in [0, 0.95]. AEF_ERR_RANGE,
 * AEF_ERR_NULL, AEF_ERR_NOMEM.
 */
aef_status_t aef_welch(const double *x, const double *y, size_t n, double fs, size_t nseg,
                       double overlap, double *sxx, double *syy, double complex *sxy);

#endif /* AEFIN_WELCH_H */
