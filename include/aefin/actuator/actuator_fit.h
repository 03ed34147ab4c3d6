/*
 * aefin offline: the drive train's parameters fitted to a measured
 * dynamic stiffness (aefin/actuator/h1.h) by bounded nonlinear least squares.
 *
 * Unknowns: any subset of the parameters of aefin/actuator/drive_train.h (the mask,
 * bit i for field i in the order Jm, Cm, Km, J1, N1, k1, c1, J2, N2, k,
 * delta (named "freeplay"), JL, CL, KL; the reductions and the freeplay
 * are normally known), each
 * within bounds lo < p < hi (> 0), fitted as theta = ln p. Residuals, for
 * every bin with coherence gamma^2 in the band, weighted by gamma^2:
 *   gamma^2 (ln |K_model| - ln |K_meas|)  and  gamma^2 arg(K_model / K_meas)
 * (log-magnitude, so every decade of stiffness counts alike; phase in
 * radians). Levenberg-Marquardt, the bounds kept as Kuhn-Tucker
 * conditions: an unknown on a bound whose gradient pushes it outwards is
 * held there (its multiplier is the gradient), the step is taken in the
 * others. Several starts (the given start and starts scaled by 1/3 and 3
 * in turn for each unknown), the best kept.
 *
 * Reported: the parameters, the residual's rms, and from the Jacobian J at
 * the optimum the standard errors (relative, as std(theta)), with
 * Cov = s^2 (J^T J)^-1, s^2 = |r|^2 / (2m - n) but not below 1e-6 (a 0.1 %
 * measurement floor, so exact data still show the directions they do not
 * fix); an unknown whose relative
 * standard error exceeds 10 % (or that sits on a bound) is flagged as not
 * identifiable by the data: the least squares leave it in a wide valley
 * (the linearized error understates such valleys, so the threshold is
 * far above the 2 % an identified parameter must meet).
 */
#ifndef AEFIN_ACTUATOR_FIT_H
#define AEFIN_ACTUATOR_FIT_H

#include <complex.h>
#include <stddef.h>

#include "aefin/actuator/drive_train.h"

#define AEF_DT_NPARAM 14

typedef struct aef_actuator_fit {
    aef_drive_train_t p;            /* the fitted train */
    unsigned nfree;
    unsigned index[AEF_DT_NPARAM];  /* the unknowns' field numbers */
    double rel_se[AEF_DT_NPARAM];   /* relative standard error, by unknown */
    int identifiable[AEF_DT_NPARAM];
    int at_bound[AEF_DT_NPARAM];
    double rms;                     /* residual rms (dimensionless) */
    unsigned iterations, starts;
} aef_actuator_fit_t;

/* The name of field i (< AEF_DT_NPARAM), and its value in p. */
const char *aef_dt_param_name(unsigned i);
double aef_dt_param(const aef_drive_train_t *p, unsigned i);
void aef_dt_param_set(aef_drive_train_t *p, unsigned i, double v);

/*
 * aef_actuator_fit: fit start's unknowns (mask) to the m points (f Hz,
 * K N m/rad, coherence in [0, 1]) within the bounds lo, hi (by field; only
 * the unknowns' are read). AEF_ERR_RANGE (no unknowns, fewer points than
 * unknowns, a start outside its bounds), AEF_ERR_NOCONV (no start
 * converged), AEF_ERR_NULL.
 */
aef_status_t aef_actuator_fit(const aef_drive_train_t *start, unsigned mask, const double *lo,
                              const double *hi, size_t m, const double *f,
                              const double complex *K, const double *coh,
                              aef_actuator_fit_t *out);

#endif /* AEFIN_ACTUATOR_FIT_H */
