/* A synthetic 12-mode, 4-DOF, 6-lag fin model (see synth_model.h). */
#include "synth_model.h"

#include "aef_test.h"

#include <math.h>
#include <string.h>


void aef_synth_condition(double *U, double *rho)
{
    *U = 200.0;
    *rho = 1.225;
}

aef_status_t aef_synth_build(aef_synth_t *s, int with_joint)
{
    const unsigned nm = AEF_SYNTH_NM, n = AEF_SYNTH_N, nl = AEF_SYNTH_NL;
    const double pi = 3.14159265358979323846;
    const double k_link = 5.0e4; /* N m/rad, load link */
    /* drive train 0.5..1.7 kHz, as an electric actuator's gear train */
    const double k_chain = 2.0e5, j_dt = 1.0e-2, c_dt = 2.0;
    unsigned long seed = 20070401UL;
    unsigned i, k;
    aef_model_t *m = &s->model;
    memset(s, 0, sizeof *s);
    /* fin modes: mass-normalized, 20..405 Hz, 1 % damping */
    for (i = 0; i < nm; ++i) {
        double w = 2.0 * pi * (20.0 + 35.0 * i);
        s->M[i * n + i] = 1.0;
        s->K[i * n + i] = w * w;
        s->C[i * n + i] = 2.0 * 0.01 * w;
        s->root_row[i] = 0.05 * aef_test_uniform(&seed) / (1.0 + i);
    }
    s->root_row[0] = 0.2; /* the pitch mode carries the root */
    /* drive train: a chain of 4 inertias, the first grounded to the motor */
    for (i = nm; i < n; ++i) {
        s->M[i * n + i] = j_dt * (1.0 + 0.5 * (i - nm));
        s->C[i * n + i] = c_dt;
        s->K[i * n + i] = 2.0 * k_chain;
        if (i + 1 < n) {
            s->K[i * n + i + 1] = s->K[(i + 1) * n + i] = -k_chain;
        }
    }
    s->K[(n - 1) * n + n - 1] = k_chain;
    /* load link: eps = q_dt,last - root pitch */
    for (i = 0; i < nm; ++i) {
        s->joint_c[i] = -s->root_row[i];
    }
    s->joint_c[n - 1] = 1.0;
    if (!with_joint) {
        for (i = 0; i < n; ++i) {
            for (k = 0; k < n; ++k) {
                s->K[i * n + k] += k_link * s->joint_c[i] * s->joint_c[k];
            }
        }
    }
    /* inputs: motor torque on the first drive-train DOF, root moment */
    s->B[nm * 2 + 0] = 1.0;
    for (i = 0; i < nm; ++i) {
        s->B[i * 2 + 1] = s->root_row[i];
    }
    /* aerodynamics: stiffening and damping on the diagonal, coupling off it */
    for (i = 0; i < nm; ++i) {
        for (k = 0; k < nm; ++k) {
            double diag = (i == k) ? 1.0 : 0.0;
            s->A0[i * nm + k] = -0.05 * diag + 0.01 * aef_test_uniform(&seed);
            s->A1[i * nm + k] = -0.2 * diag + 0.02 * aef_test_uniform(&seed);
            s->A2[i * nm + k] = -0.01 * diag;
        }
        for (k = 0; k < nl; ++k) {
            s->D[i * nl + k] = 0.02 * aef_test_uniform(&seed);
            s->E[k * nm + i] = 0.5 * aef_test_uniform(&seed);
        }
    }
    for (k = 0; k < nl; ++k) {
        s->R[k] = -0.05 * pow(2.0, (double)k);
    }
    m->nm = nm;
    m->na = AEF_SYNTH_NA;
    m->nl = nl;
    m->nu = 2;
    m->nj = with_joint ? 1u : 0u;
    m->b_ref = 0.1;
    m->mach = 0.7;
    m->k_min = 0.0;
    m->k_max = 2.0;
    m->M = s->M;
    m->C = s->C;
    m->K = s->K;
    m->B = s->B;
    m->root_row = s->root_row;
    m->A0 = s->A0;
    m->A1 = s->A1;
    m->A2 = s->A2;
    m->D = s->D;
    m->E = s->E;
    m->R = s->R;
    if (with_joint) {
        s->joint_k[0] = k_link;
        s->joint_delta[0] = 0.002;
        m->joint_c = s->joint_c;
        m->joint_k = s->joint_k;
        m->joint_k_gap = s->joint_k_gap;
        m->joint_delta = s->joint_delta;
        m->joint_offset = s->joint_offset;
        m->joint_preload = s->joint_preload;
    }
    strcpy(m->tool_version, "synthetic");
    return aef_model_seal(m);
}
