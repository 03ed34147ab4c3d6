/* aefin runtime: the linear flutter speed of a model (aefin/rt/margin.h). */
#include "aefin/rt/margin.h"

#include <math.h>

#include "aefin/rt/eig.h"

/* The largest growth rate Re / |lambda| less AEF_MARGIN_GTOL over the
 * oscillatory roots within the fit's range at U, and that root's
 * imaginary part. */
static aef_status_t growth(const aef_model_t *m, aef_real_t rho, aef_real_t U,
                           aef_margin_ws_t *ws, aef_real_t *g, aef_real_t *om)
{
    const unsigned all = (1u << m->nj) - 1u;
    unsigned i, nx;
    aef_status_t st = aef_ssm_build(&ws->ssm, m, U, rho);
    if (st != AEF_OK) {
        return st;
    }
    nx = ws->ssm.nx;
    aef_ssm_dense(&ws->ssm, all, ws->a);
    st = aef_eig_real(ws->a, nx, ws->wr, ws->wi);
    if (st != AEF_OK) {
        return st;
    }
    *g = -AEF_REAL_MAX;
    *om = AEF_R(0.0);
    for (i = 0; i < nx; ++i) {
        const aef_real_t wr = ws->wr[i], wi = ws->wi[i];
        const aef_real_t k = wi * m->b_ref / U;
        const aef_real_t rate = wr / AEF_SQRT(wr * wr + wi * wi) - AEF_MARGIN_GTOL;
        if (wi > AEF_R(1e-9) * (AEF_FABS(wr) + AEF_R(1.0)) && k <= AEF_R(1.1) * m->k_max &&
            rate > *g) {
            *g = rate;
            *om = wi;
        }
    }
    return AEF_OK;
}

aef_status_t aef_flutter_speed(const aef_model_t *m, aef_real_t rho, aef_real_t u_lo,
                               aef_real_t u_hi, unsigned n_scan, aef_real_t rtol,
                               aef_margin_ws_t *ws, aef_real_t *U, aef_real_t *omega)
{
    aef_real_t g0 = AEF_R(0.0), om0 = AEF_R(0.0), gprev = AEF_R(0.0), uprev = AEF_R(0.0);
    unsigned j, it;
    aef_status_t st = AEF_ERR_NOCONV;
    if (m == NULL || ws == NULL || U == NULL || omega == NULL) {
        return AEF_ERR_NULL;
    }
    if (!(u_lo > AEF_R(0.0) && u_hi > u_lo) || n_scan < 2 || !(rho >= AEF_R(0.0)) ||
        !(rtol > AEF_R(0.0))) {
        return AEF_ERR_RANGE;
    }
    for (j = 0; j < n_scan; ++j) {
        const aef_real_t u = u_lo + (u_hi - u_lo) * (aef_real_t)j / (aef_real_t)(n_scan - 1);
        aef_status_t sg = growth(m, rho, u, ws, &g0, &om0);
        if (sg != AEF_OK) {
            return sg;
        }
        if (j > 0 && gprev < AEF_R(0.0) && g0 >= AEF_R(0.0)) {
            aef_real_t lo = uprev, hi = u;
            for (it = 0; it < 200 && hi - lo > rtol * hi; ++it) {
                const aef_real_t mid = AEF_R(0.5) * (lo + hi);
                sg = growth(m, rho, mid, ws, &g0, &om0);
                if (sg != AEF_OK) {
                    return sg;
                }
                if (g0 < AEF_R(0.0)) {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            sg = growth(m, rho, hi, ws, &g0, &om0);
            if (sg == AEF_OK) {
                *U = hi;
                *omega = om0;
            }
            return sg;
        }
        gprev = g0;
        uprev = u;
    }
    return st;
}
