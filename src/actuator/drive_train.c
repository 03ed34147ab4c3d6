/* aefin offline: the actuator's drive train (aefin/actuator/drive_train.h). */
#include "aefin/actuator/drive_train.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define CI ((double complex)I)

aef_status_t aef_drive_train_check(const aef_drive_train_t *p, char *why, size_t why_len)
{
    static const struct {
        const char *name;
        size_t off;
        int positive;
    } f[] = {
        {"Jm", offsetof(aef_drive_train_t, Jm), 1}, {"Cm", offsetof(aef_drive_train_t, Cm), 0},
        {"Km", offsetof(aef_drive_train_t, Km), 0}, {"J1", offsetof(aef_drive_train_t, J1), 0},
        {"N1", offsetof(aef_drive_train_t, N1), 1}, {"k1", offsetof(aef_drive_train_t, k1), 1},
        {"c1", offsetof(aef_drive_train_t, c1), 0}, {"J2", offsetof(aef_drive_train_t, J2), 0},
        {"N2", offsetof(aef_drive_train_t, N2), 1}, {"k", offsetof(aef_drive_train_t, k), 1},
        {"delta", offsetof(aef_drive_train_t, delta), 0},
        {"JL", offsetof(aef_drive_train_t, JL), 1}, {"CL", offsetof(aef_drive_train_t, CL), 0},
        {"KL", offsetof(aef_drive_train_t, KL), 0},
    };
    size_t i;
    if (p == NULL) {
        return AEF_ERR_NULL;
    }
    for (i = 0; i < sizeof f / sizeof f[0]; ++i) {
        double v;
        memcpy(&v, (const char *)p + f[i].off, sizeof v);
        if (!isfinite(v) || v < 0.0 || (f[i].positive && !(v > 0.0))) {
            if (why != NULL) {
                snprintf(why, why_len, "%s must be %s", f[i].name,
                         f[i].positive ? "> 0" : ">= 0");
            }
            return AEF_ERR_RANGE;
        }
    }
    return AEF_OK;
}

aef_status_t aef_drive_train_matrices(const aef_drive_train_t *p, double *M, double *C,
                                      double *K, double *c)
{
    /* a = (1/N1, -1, 0): the mesh's relative rotation */
    double a[3];
    unsigned i, j;
    aef_status_t st = aef_drive_train_check(p, NULL, 0);
    if (st != AEF_OK) {
        return st;
    }
    if (M == NULL || C == NULL || K == NULL || c == NULL) {
        return AEF_ERR_NULL;
    }
    a[0] = 1.0 / p->N1;
    a[1] = -1.0;
    a[2] = 0.0;
    for (i = 0; i < 3; ++i) {
        for (j = 0; j < 3; ++j) {
            M[3 * i + j] = 0.0;
            C[3 * i + j] = p->c1 * a[i] * a[j];
            K[3 * i + j] = p->k1 * a[i] * a[j];
        }
    }
    M[0] = p->Jm + p->J1 / (p->N1 * p->N1);
    M[4] = p->J2;
    M[8] = p->JL;
    C[0] += p->Cm;
    C[8] += p->CL;
    K[0] += p->Km;
    K[8] += p->KL;
    c[0] = 0.0;
    c[1] = 1.0 / p->N2;
    c[2] = -1.0;
    return AEF_OK;
}

aef_status_t aef_drive_train_stiffness(const aef_drive_train_t *p, double omega, double k_eff,
                                       double complex *K)
{
    double M[9], C[9], Ks[9], c[3];
    double complex Z[9], det;
    unsigned i, j;
    aef_status_t st = aef_drive_train_matrices(p, M, C, Ks, c);
    if (st != AEF_OK) {
        return st;
    }
    if (K == NULL) {
        return AEF_ERR_NULL;
    }
    if (!(omega >= 0.0) || !(k_eff > 0.0) || !isfinite(omega) || !isfinite(k_eff)) {
        return AEF_ERR_RANGE;
    }
    /* impedance Z = K + k_eff c c^T - omega^2 M + i omega C */
    for (i = 0; i < 3; ++i) {
        for (j = 0; j < 3; ++j) {
            Z[3 * i + j] = Ks[3 * i + j] + k_eff * c[i] * c[j] - omega * omega * M[3 * i + j] +
                           CI * omega * C[3 * i + j];
        }
    }
    /* theta_L's: Z_LL - Z_Lr Z_rr^-1 Z_rL over r = (theta_m, theta_n) */
    det = Z[0] * Z[4] - Z[1] * Z[3];
    if (cabs(det) == 0.0) {
        return AEF_ERR_SINGULAR;
    }
    *K = Z[8] - (Z[6] * (Z[4] * Z[2] - Z[1] * Z[5]) + Z[7] * (Z[0] * Z[5] - Z[3] * Z[2])) / det;
    return AEF_OK;
}

aef_status_t aef_drive_train_stiffness_light(const aef_drive_train_t *p, double omega,
                                             double k_eff, double complex *K)
{
    double complex zl, zm, inv;
    aef_status_t st = aef_drive_train_check(p, NULL, 0);
    if (st != AEF_OK) {
        return st;
    }
    if (K == NULL) {
        return AEF_ERR_NULL;
    }
    if (!(omega >= 0.0) || !(k_eff > 0.0) || !isfinite(omega) || !isfinite(k_eff)) {
        return AEF_ERR_RANGE;
    }
    zl = p->KL - omega * omega * p->JL + CI * omega * p->CL;
    zm = p->Km - omega * omega * p->Jm + CI * omega * p->Cm;
    inv = 1.0 / k_eff + 1.0 / (p->N2 * p->N2 * (p->k1 + CI * omega * p->c1));
    if (cabs(zm) == 0.0) { /* the motor's own resonance: it gives way entirely */
        *K = zl;
        return AEF_OK;
    }
    inv += 1.0 / (p->N1 * p->N1 * p->N2 * p->N2 * zm);
    *K = zl + 1.0 / inv;
    return AEF_OK;
}
