/* aefin offline: flutter of a model table's state space (aefin/model_flutter.h). */
#include "aefin/model_flutter.h"

#include <lapacke.h>
#include <math.h>
#include <stdlib.h>

#include "aefin/rt/ssm.h"

/* The largest growth rate relative to the root's magnitude (Re / |lambda|,
 * minus the negative damping ratio) over the oscillatory eigenvalues in
 * the fit's range at U, less AEF_MODEL_GTOL (a mode the air does not touch
 * and no damping holds sits at 0 within rounding: not a crossing), and
 * that root's imaginary part. */
#define AEF_MODEL_GTOL 1e-9
static aef_status_t growth(const aef_model_t *m, double rho, double U, aef_ssm_t *ssm, double *a,
                           double *wr, double *wi, double *g, double *om)
{
    const unsigned all = (1u << m->nj) - 1u;
    unsigned i, nx;
    aef_status_t st = aef_ssm_build(ssm, m, U, rho);
    if (st != AEF_OK) {
        return st;
    }
    nx = ssm->nx;
    aef_ssm_dense(ssm, all, a);
    if (LAPACKE_dgeev(LAPACK_ROW_MAJOR, 'N', 'N', (lapack_int)nx, a, (lapack_int)nx, wr, wi, NULL,
                      1, NULL, 1) != 0) {
        return AEF_ERR_SINGULAR;
    }
    *g = -HUGE_VAL;
    *om = 0.0;
    for (i = 0; i < nx; ++i) {
        /* oscillatory, and within the fit's reduced frequencies (10 %
         * beyond k_max allowed): outside them the rational functions are
         * extrapolations, and their roots say nothing */
        const double k = wi[i] * m->b_ref / U;
        const double rate = wr[i] / hypot(wr[i], wi[i]) - AEF_MODEL_GTOL;
        if (wi[i] > 1e-9 * (fabs(wr[i]) + 1.0) && k <= 1.1 * m->k_max && rate > *g) {
            *g = rate;
            *om = wi[i];
        }
    }
    return AEF_OK;
}

aef_status_t aef_model_flutter(const aef_model_t *m, double rho, double u_lo, double u_hi,
                               unsigned n_scan, double *U, double *omega)
{
    aef_ssm_t *ssm;
    double *a, *wr, *wi, g0 = 0.0, om0 = 0.0, gprev = 0.0, uprev = 0.0;
    unsigned j, it;
    aef_status_t st = AEF_ERR_NOCONV;
    if (m == NULL || U == NULL || omega == NULL) {
        return AEF_ERR_NULL;
    }
    if (!(u_lo > 0.0 && u_hi > u_lo) || n_scan < 2 || !(rho >= 0.0)) {
        return AEF_ERR_RANGE;
    }
    ssm = malloc(sizeof *ssm);
    a = malloc((size_t)AEF_MAX_STATES * AEF_MAX_STATES * sizeof *a);
    wr = malloc(2 * (size_t)AEF_MAX_STATES * sizeof *wr);
    if (ssm == NULL || a == NULL || wr == NULL) {
        free(ssm);
        free(a);
        free(wr);
        return AEF_ERR_NOMEM;
    }
    wi = wr + AEF_MAX_STATES;
    for (j = 0; j < n_scan; ++j) {
        const double u = u_lo + (u_hi - u_lo) * j / (n_scan - 1);
        aef_status_t sg = growth(m, rho, u, ssm, a, wr, wi, &g0, &om0);
        if (sg != AEF_OK) {
            st = sg;
            break;
        }
        if (j > 0 && gprev < 0.0 && g0 >= 0.0) {
            double lo = uprev, hi = u;
            for (it = 0; it < 200 && hi - lo > 1e-10 * hi; ++it) {
                const double mid = 0.5 * (lo + hi);
                sg = growth(m, rho, mid, ssm, a, wr, wi, &g0, &om0);
                if (sg != AEF_OK) {
                    break;
                }
                if (g0 < 0.0) {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            if (sg == AEF_OK) {
                sg = growth(m, rho, hi, ssm, a, wr, wi, &g0, &om0);
            }
            st = sg;
            if (sg == AEF_OK) {
                *U = hi;
                *omega = om0;
            }
            break;
        }
        gprev = g0;
        uprev = u;
    }
    free(ssm);
    free(a);
    free(wr);
    return st;
}
