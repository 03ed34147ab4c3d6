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

aef_status_t aef_margin_begin(aef_margin_search_t *s, const aef_model_t *m, aef_real_t rho,
                              aef_real_t u_lo, aef_real_t u_hi, unsigned n_scan, aef_real_t rtol)
{
    if (s == NULL || m == NULL) {
        return AEF_ERR_NULL;
    }
    s->phase = 0;
    if (!(u_lo > AEF_R(0.0) && u_hi > u_lo) || n_scan < 2 || !(rho >= AEF_R(0.0)) ||
        !(rtol > AEF_R(0.0)) || !isfinite(u_hi)) {
        return AEF_ERR_RANGE;
    }
    s->m = m;
    s->rho = rho;
    s->u_lo = u_lo;
    s->u_hi = u_hi;
    s->n_scan = n_scan;
    s->rtol = rtol;
    s->j = s->it = 0;
    s->gprev = s->uprev = s->lo = s->hi = AEF_R(0.0);
    s->U = s->omega = AEF_R(0.0);
    s->evals = 0;
    s->phase = 1;
    return AEF_OK;
}

aef_status_t aef_margin_run(aef_margin_search_t *s, aef_margin_ws_t *ws, int *done)
{
    aef_real_t u, g = AEF_R(0.0), om = AEF_R(0.0);
    aef_status_t st;
    if (s == NULL || ws == NULL || done == NULL) {
        return AEF_ERR_NULL;
    }
    *done = 0;
    if (s->phase < 1 || s->phase > 3) {
        return AEF_ERR_RANGE;
    }
    u = s->phase == 1   ? s->u_lo + (s->u_hi - s->u_lo) * (aef_real_t)s->j /
                                      (aef_real_t)(s->n_scan - 1)
        : s->phase == 2 ? AEF_R(0.5) * (s->lo + s->hi)
                        : s->hi;
    st = growth(s->m, s->rho, u, ws, &g, &om);
    ++s->evals;
    if (st != AEF_OK) {
        s->phase = 0;
        *done = 1;
        return st;
    }
    switch (s->phase) {
    case 1: /* the scan, until the growth changes sign */
        if (s->j > 0 && s->gprev < AEF_R(0.0) && g >= AEF_R(0.0)) {
            s->lo = s->uprev;
            s->hi = u;
            s->phase = s->hi - s->lo > s->rtol * s->hi ? 2 : 3;
        } else if (++s->j == s->n_scan) {
            s->phase = 0;
            *done = 1;
            return AEF_ERR_NOCONV;
        }
        s->gprev = g;
        s->uprev = u;
        break;
    case 2: /* bisection */
        if (g < AEF_R(0.0)) {
            s->lo = u;
        } else {
            s->hi = u;
        }
        if (!(++s->it < 200 && s->hi - s->lo > s->rtol * s->hi)) {
            s->phase = 3;
        }
        break;
    default: /* the crossing's frequency at the upper end */
        s->U = u;
        s->omega = om;
        s->phase = 4;
        *done = 1;
        break;
    }
    return AEF_OK;
}

aef_status_t aef_flutter_speed(const aef_model_t *m, aef_real_t rho, aef_real_t u_lo,
                               aef_real_t u_hi, unsigned n_scan, aef_real_t rtol,
                               aef_margin_ws_t *ws, aef_real_t *U, aef_real_t *omega)
{
    aef_margin_search_t s;
    int done = 0;
    aef_status_t st;
    if (m == NULL || ws == NULL || U == NULL || omega == NULL) {
        return AEF_ERR_NULL;
    }
    st = aef_margin_begin(&s, m, rho, u_lo, u_hi, n_scan, rtol);
    while (st == AEF_OK && !done) {
        st = aef_margin_run(&s, ws, &done);
    }
    if (st == AEF_OK) {
        *U = s.U;
        *omega = s.omega;
    }
    return st;
}
