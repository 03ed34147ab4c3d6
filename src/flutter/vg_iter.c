/* aefin offline: the iterative v-g (aefin/flutter/vg_iter.h). */
#include "aefin/flutter/vg_iter.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

aef_status_t aef_vg_iterative(const aef_vg_problem_t *p, const double *phi_r,
                              aef_root_stiffness_fn root, void *user, unsigned nk,
                              const double *k, const aef_vg_iter_opts_t *o,
                              aef_vg_iter_result_t *r)
{
    const unsigned n = p != NULL ? p->n : 0;
    aef_vg_problem_t q;
    double complex *K, kr;
    double omega;
    unsigned it, i, j;
    aef_status_t st = AEF_ERR_NOCONV;
    if (p == NULL || phi_r == NULL || root == NULL || k == NULL || o == NULL || r == NULL ||
        p->K == NULL) {
        return AEF_ERR_NULL;
    }
    if (!(o->tol > 0.0) || o->max_iter < 1 || o->max_iter > 63 || !(o->omega_start > 0.0)) {
        return AEF_ERR_RANGE;
    }
    K = malloc((size_t)n * n * sizeof *K);
    if (K == NULL) {
        return AEF_ERR_NOMEM;
    }
    memset(r, 0, sizeof *r);
    q = *p;
    q.K = K;
    omega = o->omega_start;
    r->omega[0] = omega;
    if (root(omega, &kr, user) != 0) {
        free(K);
        return AEF_ERR_RANGE;
    }
    for (it = 0; it < o->max_iter; ++it) {
        double complex kn;
        for (i = 0; i < n; ++i) {
            for (j = 0; j < n; ++j) {
                K[(size_t)i * n + j] = p->K[(size_t)i * n + j] + kr * phi_r[i] * phi_r[j];
            }
        }
        st = aef_vg_flutter(&q, nk, k, NULL, &r->branch, &r->flutter);
        if (st != AEF_OK) {
            break;
        }
        r->iterations = it + 1;
        r->omega[it + 1] = r->flutter.omega;
        if (root(r->flutter.omega, &kn, user) != 0) {
            st = AEF_ERR_RANGE;
            break;
        }
        /* settled: the frequency moved by tol at most, or the stiffness
         * there is the one just used (a frequency-independent root: the
         * next solve would repeat this one) */
        if (fabs(r->flutter.omega - omega) <= o->tol * omega || kn == kr) {
            st = AEF_OK;
            break;
        }
        omega = r->flutter.omega;
        kr = kn;
        st = AEF_ERR_NOCONV;
    }
    free(K);
    return st;
}
