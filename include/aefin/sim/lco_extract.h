/*
 * aefin offline: what a time response settles into, and its numbers: the
 * classification of a sampled signal (a joint's displacement over its
 * half-gap, say) as decaying, a limit cycle (with its period count),
 * quasi-periodic, chaotic or diverging, and for a limit cycle its
 * amplitude, bias, frequency and harmonic content.
 *
 * Criterion (documented, deterministic):
 *   - the first `transient` fraction of the record is rejected;
 *   - the rest is cut into cycles at the upward crossings of its mean
 *     (linearly interpolated); each cycle's maximum is a Poincare sample
 *     (the section y' = 0 at the maximum) and its (max - min)/2 its
 *     amplitude;
 *   - decaying: the largest |y - 0| of the part is below `floor`, or the
 *     cycle amplitudes fall by more than `rtol` per cycle on average (a
 *     least-squares line through their logarithms, its slope also above
 *     three of its standard errors: a trend, not scatter); diverging: they
 *     rise so, or the signal leaves `bound`;
 *   - otherwise steady: a limit cycle of period count p (the smallest p <=
 *     max_period with every sample within rtol of the sample p cycles on,
 *     relative to the amplitude);
 *   - otherwise quasi-periodic when the spectrum (Hann window, FFTW) is
 *     discrete: 99 % of its power in at most 2 % of the bins (and at least
 *     the 16 that a few leaked lines take), chaotic when broadband.
 * For a limit cycle: amplitude (max - min)/2 and bias (max + min)/2 over the
 * analysed part, frequency 1 / the mean crossing interval (Hz; the base
 * oscillation, a period-p cycle repeating every p of them), harmonics 1..8
 * of that frequency over whole cycles, relative to the first.
 */
#ifndef AEFIN_LCO_EXTRACT_H
#define AEFIN_LCO_EXTRACT_H

#include <stddef.h>

#include "aefin/rt/status.h"

typedef enum aef_motion {
    AEF_MOTION_DECAYING = 0,
    AEF_MOTION_LCO = 1,
    AEF_MOTION_QUASI_PERIODIC = 2,
    AEF_MOTION_CHAOTIC = 3,
    AEF_MOTION_DIVERGING = 4,
    AEF_MOTION_UNSETTLED = 5      /* fewer than 4 cycles in the analysed part */
} aef_motion_t;

/* "decaying", "LCO", ... */
const char *aef_motion_name(aef_motion_t m);

typedef struct aef_extract_opts {
    double transient;     /* [0, 0.9], default 0.5 */
    double rtol;          /* > 0, default 1e-3 */
    double floor;         /* >= 0, default 1e-6 (signal units) */
    double bound;         /* > 0, default 1e6 (signal units) */
    unsigned max_period;  /* 1..16, default 8 */
} aef_extract_opts_t;

#define AEF_EXTRACT_HARMONICS 8

typedef struct aef_extract {
    aef_motion_t motion;
    unsigned period_count;        /* p for a limit cycle, else 0 */
    unsigned cycles;              /* whole cycles in the analysed part */
    double amplitude, bias;       /* signal units */
    double frequency;             /* Hz */
    double growth;                /* mean relative change of the cycle amplitude per cycle */
    double harmonics[AEF_EXTRACT_HARMONICS]; /* |c_h| / |c_1|, h = 1..8 */
} aef_extract_t;

void aef_extract_opts_default(aef_extract_opts_t *o);

/*
 * aef_lco_extract: classify y (n samples, interval dt s > 0). The Poincare
 * samples (cycle maxima) go to poincare (up to max_poincare; may be NULL),
 * their count to *n_poincare (may be NULL). AEF_ERR_NULL, AEF_ERR_RANGE
 * (options, n < 16, dt <= 0), AEF_ERR_NONFINITE (a sample is not finite:
 * the result says diverging), AEF_ERR_NOMEM.
 */
aef_status_t aef_lco_extract(const double *y, size_t n, double dt, const aef_extract_opts_t *o,
                             aef_extract_t *r, double *poincare, size_t max_poincare,
                             size_t *n_poincare);

#endif /* AEFIN_LCO_EXTRACT_H */
