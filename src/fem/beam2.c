/* aefin offline: two-node Euler-Bernoulli space beam (aefin/fem_element.h). */
#include <math.h>
#include <string.h>

#include "aefin/fem_element.h"
#include "element_common.h"

/* Symmetric fill helper on a 12 x 12 matrix. */
static void put(double *a, unsigned i, unsigned j, double v)
{
    a[i * 12 + j] += v;
    if (i != j) {
        a[j * 12 + i] += v;
    }
}

aef_status_t aef_fem_beam2(const double xyz[2][3], const double up[3],
                           const aef_fem_beam_section_t *p, double *k,
                           double *m)
{
    double ex[3], ey[3], ez[3], L = 0.0, d, r[3][3];
    unsigned i;
    if (xyz == NULL || up == NULL || p == NULL || k == NULL || m == NULL) {
        return AEF_ERR_NULL;
    }
    if (!(p->E > 0.0) || !(p->G > 0.0) || !(p->A > 0.0) || !(p->Iy > 0.0) ||
        !(p->Iz > 0.0) || !(p->J > 0.0) || !(p->rho >= 0.0)) {
        return AEF_ERR_RANGE;
    }
    for (i = 0; i < 3; ++i) {
        ex[i] = xyz[1][i] - xyz[0][i];
        L += ex[i] * ex[i];
    }
    L = sqrt(L);
    if (!(L > 0.0) || !isfinite(L)) {
        return AEF_ERR_RANGE;
    }
    for (i = 0; i < 3; ++i) {
        ex[i] /= L;
    }
    d = up[0] * ex[0] + up[1] * ex[1] + up[2] * ex[2];
    for (i = 0; i < 3; ++i) {
        ey[i] = up[i] - d * ex[i];
    }
    d = sqrt(ey[0] * ey[0] + ey[1] * ey[1] + ey[2] * ey[2]);
    if (!(d > 1e-9 * sqrt(up[0] * up[0] + up[1] * up[1] + up[2] * up[2]))) {
        return AEF_ERR_RANGE;
    }
    for (i = 0; i < 3; ++i) {
        ey[i] /= d;
    }
    ez[0] = ex[1] * ey[2] - ex[2] * ey[1];
    ez[1] = ex[2] * ey[0] - ex[0] * ey[2];
    ez[2] = ex[0] * ey[1] - ex[1] * ey[0];
    memcpy(r[0], ex, sizeof ex);
    memcpy(r[1], ey, sizeof ey);
    memcpy(r[2], ez, sizeof ez);

    memset(k, 0, 144 * sizeof *k);
    memset(m, 0, 144 * sizeof *m);
    {
        const double EA = p->E * p->A / L, GJ = p->G * p->J / L;
        const double bz = p->E * p->Iz, by = p->E * p->Iy;
        const double L2 = L * L, L3 = L2 * L;
        /* DOFs: u1 v1 w1 tx1 ty1 tz1 = 0..5, node 2 = 6..11 */
        put(k, 0, 0, EA); put(k, 0, 6, -EA); put(k, 6, 6, EA);
        put(k, 3, 3, GJ); put(k, 3, 9, -GJ); put(k, 9, 9, GJ);
        /* bending in the local x-y plane: v, theta_z */
        put(k, 1, 1, 12 * bz / L3); put(k, 1, 5, 6 * bz / L2);
        put(k, 1, 7, -12 * bz / L3); put(k, 1, 11, 6 * bz / L2);
        put(k, 5, 5, 4 * bz / L); put(k, 5, 7, -6 * bz / L2);
        put(k, 5, 11, 2 * bz / L); put(k, 7, 7, 12 * bz / L3);
        put(k, 7, 11, -6 * bz / L2); put(k, 11, 11, 4 * bz / L);
        /* bending in the local x-z plane: w, theta_y (theta_y = -dw/dx) */
        put(k, 2, 2, 12 * by / L3); put(k, 2, 4, -6 * by / L2);
        put(k, 2, 8, -12 * by / L3); put(k, 2, 10, -6 * by / L2);
        put(k, 4, 4, 4 * by / L); put(k, 4, 8, 6 * by / L2);
        put(k, 4, 10, 2 * by / L); put(k, 8, 8, 12 * by / L3);
        put(k, 8, 10, 6 * by / L2); put(k, 10, 10, 4 * by / L);
    }
    {
        const double mu = p->rho * p->A * L, c = mu / 420.0;
        const double ip = p->rho * (p->Iy + p->Iz) * L;
        put(m, 0, 0, mu / 3); put(m, 0, 6, mu / 6); put(m, 6, 6, mu / 3);
        put(m, 3, 3, ip / 3); put(m, 3, 9, ip / 6); put(m, 9, 9, ip / 3);
        put(m, 1, 1, 156 * c); put(m, 1, 5, 22 * L * c); put(m, 1, 7, 54 * c);
        put(m, 1, 11, -13 * L * c); put(m, 5, 5, 4 * L * L * c);
        put(m, 5, 7, 13 * L * c); put(m, 5, 11, -3 * L * L * c);
        put(m, 7, 7, 156 * c); put(m, 7, 11, -22 * L * c);
        put(m, 11, 11, 4 * L * L * c);
        put(m, 2, 2, 156 * c); put(m, 2, 4, -22 * L * c); put(m, 2, 8, 54 * c);
        put(m, 2, 10, 13 * L * c); put(m, 4, 4, 4 * L * L * c);
        put(m, 4, 8, -13 * L * c); put(m, 4, 10, -3 * L * L * c);
        put(m, 8, 8, 156 * c); put(m, 8, 10, 22 * L * c);
        put(m, 10, 10, 4 * L * L * c);
    }
    aef_fem_rotate(k, 2, (const double(*)[3])r);
    aef_fem_rotate(m, 2, (const double(*)[3])r);
    return AEF_OK;
}
