/*
 * aefin offline: the dynamic stiffness identified from sine-sweep
 * records by the H1 estimator (aefin/actuator/welch.h), averaged over several
 * tests as the reference paper did.
 *
 * A test is the torque on the load links T(t) = F(t) r (N m) and their
 * angle theta_L(t) (rad), sampled at fs. Each record is padded with nseg/2
 * zeros at both ends, so that its start and end (where a sweep begins and
 * ends at rest) fall mid-segment, not under a window's edge; the spectra
 * of all tests added are averaged (each test counts once). Then
 *   H1 = S_T,theta / S_T,T (rad / (N m)),  K = 1 / H1 (N m/rad),
 *   gamma^2 = |S_T,theta|^2 / (S_T,T S_theta,theta).
 * The estimate is biased where a segment is not much longer than the
 * train's memory (its slowest decay time): aef_h1_default_nseg picks
 * segments of about 0.8 of the sweep's duration (a power of two).
 *
 * Memory: aef_h1_init allocates; aef_h1_free releases.
 */
#ifndef AEFIN_H1_H
#define AEFIN_H1_H

#include <complex.h>
#include <stddef.h>

#include "aefin/rt/status.h"

typedef struct aef_h1 {
    double fs;           /* Hz */
    size_t nseg, nf;     /* segment length; bins nseg/2 + 1 at k fs / nseg */
    double overlap;      /* of the segments, [0, 0.95] */
    unsigned ntests;
    double *stt, *syy;   /* nf: averaged auto-spectra, (N m)^2/Hz and rad^2/Hz */
    double complex *sty; /* nf: cross-spectrum, N m rad / Hz */
} aef_h1_t;

/* The largest power of two nseg with nseg / fs <= max(0.8 duration, 0.25 s),
 * at least 256. */
size_t aef_h1_default_nseg(double fs, double duration);

/* AEF_ERR_RANGE (fs <= 0, nseg odd or < 8, overlap outside [0, 0.95]),
 * AEF_ERR_NOMEM. */
aef_status_t aef_h1_init(aef_h1_t *h, double fs, size_t nseg, double overlap);

/* Add one test: n >= 1 samples of torque (N m) and angle (rad).
 * AEF_ERR_NULL, AEF_ERR_NOMEM. */
aef_status_t aef_h1_add(aef_h1_t *h, const double *torque, const double *angle, size_t n);

/* Bin k (< nf): frequency (Hz), dynamic stiffness K (N m/rad) and
 * coherence gamma^2; K is NaN where S_T,theta is 0. */
void aef_h1_at(const aef_h1_t *h, size_t k, double *f, double complex *K, double *coh);

void aef_h1_free(aef_h1_t *h);

#endif /* AEFIN_H1_H */
