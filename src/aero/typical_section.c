/*
 * aefin offline: the typical section with Jones' Wagner approximation as a
 * model table (aefin/aero/typical_section.h).
 *
 * Derivation. Theodorsen's forces per unit span (h down, alpha nose up):
 *   L   = pi rho b^2 (h'' + U alpha' - b a alpha'')
 *       + 2 pi rho U b C w,   w = h' + U alpha + b (1/2 - a) alpha'
 *   M_a = pi rho b^2 (b a h'' - U b (1/2 - a) alpha' - b^2 (1/8 + a^2) alpha'')
 *       + 2 pi rho U b^2 (a + 1/2) C w.
 * With s = (U/b) p and q_dyn = rho U^2 / 2 every term becomes q_dyn times a
 * polynomial in p: e.g. pi rho b^2 h'' = 2 pi q_dyn p^2 h and
 * 2 pi rho U b C h' = 4 pi q_dyn C p h. So [-L; M_a] = q_dyn Q(p) [h; alpha]:
 *   Q_nc = 2 pi [ -p^2,        -b p + b a p^2                      ]
 *               [ b a p^2,     -b^2 (1/2 - a) p - b^2 (1/8 + a^2) p^2 ]
 *   Q_c  = 4 pi C(p) l (r0 + r1 p),  l = [-1; b (a + 1/2)],
 *          r0 = [0, b], r1 = [1, b (1/2 - a)].
 * With C(p) = 1 - sum psi_i p/(p + eps_i) and the identity
 *   p (r0 + r1 p)/(p + eps) = r1 p + p (r0 - eps r1)/(p + eps)
 * the circulatory part is 4 pi l r0 + 4 pi (1 - sum psi_i) l r1 p
 * - sum 4 pi psi_i l (r0 - eps_i r1) p/(p + eps_i): the minimum-state form
 * with one lag per Wagner term and no approximation beyond Jones'.
 */
#include "aefin/aero/typical_section.h"

#include <math.h>
#include <string.h>

#include "aefin/rt/version.h"

static const double pi = 3.14159265358979323846;
/* R.T. Jones' approximation of the Wagner function */
static const double psi[2] = {0.165, 0.335};
static const double eps_lag[2] = {0.0455, 0.3};

void aef_section_params_default(aef_section_params_t *p)
{
    p->b = 0.5;
    p->mu = 100.0;
    p->a_h = -0.5;
    p->x_alpha = 0.25;
    p->r_alpha = 0.5;
    p->omega_alpha = 50.0;
    p->omega_ratio = 0.2;
    p->zeta_h = 0.0;
    p->zeta_alpha = 0.0;
    p->rho_ref = 1.225;
    p->freeplay = -1.0;
}

aef_status_t aef_section_build(const aef_section_params_t *p,
                               aef_section_t *o)
{
    double b, a, m, s_a, i_a, w_a, w_h, k_a, l[2], r0[2], r1[2];
    int i, j;
    aef_model_t *md;
    if (p == NULL || o == NULL) {
        return AEF_ERR_NULL;
    }
    if (!isfinite(p->b) || !isfinite(p->mu) || !isfinite(p->a_h) ||
        !isfinite(p->x_alpha) || !isfinite(p->r_alpha) ||
        !isfinite(p->omega_alpha) || !isfinite(p->omega_ratio) ||
        !isfinite(p->zeta_h) || !isfinite(p->zeta_alpha) ||
        !isfinite(p->rho_ref) || !isfinite(p->freeplay)) {
        return AEF_ERR_NONFINITE;
    }
    if (!(p->b > 0.0) || !(p->mu > 0.0) || !(p->a_h > -1.0 && p->a_h < 1.0) ||
        !(p->r_alpha > 0.0) || !(p->omega_alpha > 0.0) ||
        !(p->omega_ratio > 0.0) || p->zeta_h < 0.0 || p->zeta_alpha < 0.0 ||
        !(p->rho_ref > 0.0)) {
        return AEF_ERR_RANGE;
    }
    memset(o, 0, sizeof *o);
    b = p->b;
    a = p->a_h;
    m = p->mu * pi * p->rho_ref * b * b;
    s_a = p->x_alpha * m * b;
    i_a = p->r_alpha * p->r_alpha * m * b * b;
    w_a = p->omega_alpha;
    w_h = p->omega_ratio * w_a;
    k_a = i_a * w_a * w_a;

    o->M[0] = m;   o->M[1] = s_a;
    o->M[2] = s_a; o->M[3] = i_a;
    o->K[0] = m * w_h * w_h;
    o->K[3] = p->freeplay >= 0.0 ? 0.0 : k_a;
    o->C[0] = 2.0 * p->zeta_h * m * w_h;
    o->C[3] = 2.0 * p->zeta_alpha * i_a * w_a;
    o->B[0] = 0.0; o->B[1] = 1.0; /* h row: u0 pitch moment, u1 plunge force */
    o->B[2] = 1.0; o->B[3] = 0.0; /* alpha row */
    o->root_row[1] = 1.0;

    l[0] = -1.0;
    l[1] = b * (a + 0.5);
    r0[0] = 0.0;
    r0[1] = b;
    r1[0] = 1.0;
    r1[1] = b * (0.5 - a);
    for (i = 0; i < 2; ++i) {
        for (j = 0; j < 2; ++j) {
            o->A0[2 * i + j] = 4.0 * pi * l[i] * r0[j];
            o->A1[2 * i + j] = 4.0 * pi * (1.0 - psi[0] - psi[1]) * l[i] * r1[j];
            o->D[2 * i + j] = -4.0 * pi * psi[j] * l[i]; /* column j: lag j */
            o->E[2 * i + j] = r0[j] - eps_lag[i] * r1[j]; /* row i: lag i */
        }
        o->R[i] = -eps_lag[i];
    }
    /* noncirculatory terms */
    o->A1[1] += -2.0 * pi * b;
    o->A1[3] += -2.0 * pi * b * b * (0.5 - a);
    o->A2[0] = -2.0 * pi;
    o->A2[1] = 2.0 * pi * b * a;
    o->A2[2] = 2.0 * pi * b * a;
    o->A2[3] = -2.0 * pi * b * b * (0.125 + a * a);

    md = &o->model;
    md->nm = 2;
    md->na = 0;
    md->nl = 2;
    md->nu = 2;
    md->nj = p->freeplay >= 0.0 ? 1u : 0u;
    md->b_ref = b;
    md->mach = 0.0;
    md->k_min = 0.0;
    md->k_max = 10.0; /* exact in k for Jones' C(p): any k */
    md->M = o->M;
    md->C = o->C;
    md->K = o->K;
    md->B = o->B;
    md->root_row = o->root_row;
    md->A0 = o->A0;
    md->A1 = o->A1;
    md->A2 = o->A2;
    md->D = o->D;
    md->E = o->E;
    md->R = o->R;
    if (md->nj == 1) {
        o->joint_c[1] = 1.0;
        o->joint_k[0] = k_a;
        o->joint_delta[0] = p->freeplay;
        md->joint_c = o->joint_c;
        md->joint_k = o->joint_k;
        md->joint_k_gap = o->joint_k_gap;
        md->joint_delta = o->joint_delta;
        md->joint_offset = o->joint_offset;
        md->joint_preload = o->joint_preload;
    }
    /* sensors: an accelerometer at the elastic axis (h'', down), the pitch
     * angle, and with freeplay the joint's deflection to estimate */
    o->sensor_row[0] = 1.0;
    o->sensor_kind[0] = AEF_SENSOR_ACCEL;
    o->sensor_row[3] = 1.0;
    o->sensor_kind[1] = AEF_SENSOR_POSITION;
    o->sensor_row[5] = 1.0;
    o->sensor_kind[2] = AEF_SENSOR_ESTIMATE;
    md->n_y = 2 + md->nj;
    md->sensor_row = o->sensor_row;
    md->sensor_kind = o->sensor_kind;
    strncpy(md->tool_version, AEF_VERSION_STRING, AEF_TOOL_VERSION_LEN - 1);
    return aef_model_seal(md);
}
