/*
 * aefin offline: a simulated shaker sine-sweep test of the drive train
 * (aefin/actuator/drive_train.h), as in the reference paper's Table 1: a force
 * F(t) = F0 w(t) sin(phi(t)) at the load links' lever arm r (a torque
 * F r on theta_L), a linear or logarithmic sweep from f0 to f1 Hz over
 * the duration T, w a cosine taper over the first and last 2 % (at most
 * 0.1 s) that keeps the start from ringing, the freeplay active, and
 * Gaussian sensor noise (own generator: the same seed gives the same
 * record on every platform). Integrated by CVODE (Adams; the train is
 * not stiff at these rates) with rootfinding on
 * the freeplay's edges (aefin/sim/ode.h), sampled at fs.
 *   linear: phi = 2 pi (f0 t + (f1 - f0) t^2 / (2 T))
 *   log:    phi = 2 pi f0 T (e^{t ln(f1/f0)/T} - 1) / ln(f1/f0)
 *
 * Memory: the record's arrays are the caller's after aef_sweep_run
 * (free with aef_sweep_record_free).
 */
#ifndef AEFIN_SWEEP_H
#define AEFIN_SWEEP_H

#include <stddef.h>

#include "aefin/actuator/drive_train.h"

typedef struct aef_sweep_spec {
    double f0, f1;        /* Hz, 0 < f0 < f1 < fs/2 */
    double duration;      /* s, > 0 */
    int log;              /* 0 linear, 1 logarithmic */
    double force;         /* amplitude F0, N, > 0 */
    double arm;           /* lever arm r, m, > 0 */
    double fs;            /* sample rate, Hz */
    double noise_force;   /* sensor noise rms: N */
    double noise_angle;   /* rad */
    unsigned long seed;
} aef_sweep_spec_t;

typedef struct aef_sweep_record {
    size_t n;             /* samples, at t = i / fs */
    double fs;            /* Hz */
    double *force;        /* measured force, N */
    double *angle;        /* measured load-link angle theta_L, rad */
} aef_sweep_record_t;

/* The sweep's force (true, noise-free) at t, N. */
double aef_sweep_force(const aef_sweep_spec_t *s, double t);

/*
 * aef_sweep_run: the test, from rest. AEF_ERR_RANGE (spec, or the drive
 * train's parameters, or J2 = 0: gear 2 needs inertia in the time
 * domain), AEF_ERR_NOMEM, AEF_ERR_NOCONV.
 */
aef_status_t aef_sweep_run(const aef_drive_train_t *p, const aef_sweep_spec_t *s,
                           aef_sweep_record_t *r);

void aef_sweep_record_free(aef_sweep_record_t *r);

#endif /* AEFIN_SWEEP_H */
