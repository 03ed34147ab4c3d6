/* aefin offline: frequency-domain limit cycles (aefin/flutter/lco.h). */
#include "aefin/flutter/lco.h"

#include <math.h>
#include <stddef.h>

#include "aefin/rt/df.h"

typedef struct scaled {
    double gamma, k_link;
    aef_root_stiffness_fn dyn;
    void *user;
} scaled_t;

/* Gamma times the linked stiffness. */
static int scaled_root(double omega, double complex *K, void *u)
{
    const scaled_t *s = u;
    double complex kd = s->k_link;
    if (s->dyn != NULL && s->dyn(omega, &kd, s->user) != 0) {
        return 1;
    }
    *K = s->gamma * kd;
    return 0;
}

aef_status_t aef_root_scaled(const aef_vg_problem_t *p, const double *phi_r, double k_link,
                             aef_root_stiffness_fn dyn, void *user, unsigned n,
                             const double *scale, unsigned nk, const double *k,
                             const aef_vg_iter_opts_t *o, aef_lco_point_t *out)
{
    aef_vg_iter_opts_t oi;
    scaled_t s;
    unsigned i, found = 0;
    if (p == NULL || phi_r == NULL || scale == NULL || k == NULL || o == NULL || out == NULL) {
        return AEF_ERR_NULL;
    }
    if (n == 0 || (dyn == NULL && !(k_link > 0.0))) {
        return AEF_ERR_RANGE;
    }
    for (i = 0; i < n; ++i) {
        if (!(scale[i] >= 0.0) || !isfinite(scale[i])) {
            return AEF_ERR_RANGE;
        }
    }
    oi = *o;
    s.k_link = k_link;
    s.dyn = dyn;
    s.user = user;
    for (i = 0; i < n; ++i) {
        aef_vg_iter_result_t r;
        aef_lco_point_t *pt = &out[i];
        pt->gamma = scale[i];
        pt->stable = 0;
        pt->U = pt->omega = (double)NAN;
        pt->branch = p->n;
        s.gamma = scale[i];
        r.iterations = 0;
        pt->status = aef_vg_iterative(p, phi_r, scaled_root, &s, nk, k, &oi, &r);
        pt->iterations = r.iterations;
        if (pt->status == AEF_OK) {
            pt->U = r.flutter.U;
            pt->omega = r.flutter.omega;
            pt->branch = r.branch;
            oi.omega_start = r.flutter.omega; /* the next point starts here */
            ++found;
        }
    }
    return found > 0 ? AEF_OK : AEF_ERR_NOCONV;
}

aef_status_t aef_lco_branch(const aef_vg_problem_t *p, const double *phi_r, double k_link,
                            aef_root_stiffness_fn dyn, void *user, unsigned na, const double *a,
                            unsigned nk, const double *k, const aef_vg_iter_opts_t *o,
                            aef_lco_point_t *out)
{
    double gam[AEF_LCO_MAX];
    unsigned i;
    aef_status_t st;
    if (p == NULL || phi_r == NULL || a == NULL || k == NULL || o == NULL || out == NULL) {
        return AEF_ERR_NULL;
    }
    if (na == 0 || na > AEF_LCO_MAX || (dyn == NULL && !(k_link > 0.0))) {
        return AEF_ERR_RANGE;
    }
    for (i = 0; i < na; ++i) {
        if (!(a[i] > 1.0) || (i > 0 && !(a[i] > a[i - 1]))) {
            return AEF_ERR_RANGE;
        }
        if (aef_df_freeplay(a[i], 1.0, &gam[i]) != AEF_OK) {
            return AEF_ERR_RANGE;
        }
    }
    st = aef_root_scaled(p, phi_r, k_link, dyn, user, na, gam, nk, k, o, out);
    for (i = 0; i < na; ++i) {
        out[i].a_over_delta = a[i];
    }
    /* stability from the slope of U(A) between neighbours on one branch */
    for (i = 0; i < na; ++i) {
        const aef_lco_point_t *l = i > 0 ? &out[i - 1] : NULL, *r = i + 1 < na ? &out[i + 1] : NULL;
        aef_lco_point_t *pt = &out[i];
        double slope = 0.0;
        int have = 0;
        if (pt->status != AEF_OK) {
            continue;
        }
        if (l != NULL && r != NULL && l->status == AEF_OK && r->status == AEF_OK &&
            l->branch == pt->branch && r->branch == pt->branch) {
            slope = r->U - l->U;
            have = 1;
        }
        if (have && slope != 0.0) {
            pt->stable = slope > 0.0 ? 1 : -1;
        }
    }
    return st;
}
