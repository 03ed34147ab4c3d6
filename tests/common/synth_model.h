/*
 * A synthetic fin model of the size the runtime is sized for: 12 modes,
 * 4 drive-train DOFs, 6 aerodynamic lags, 2 inputs and one freeplay joint
 * in the actuator load link (between the last drive-train DOF and the fin
 * root). Deterministic (fixed-seed generator), physically plausible
 * (modes 20..405 Hz, 1% damping, aerodynamic stiffening and damping,
 * stable lags), stable at the condition aef_synth_condition() gives.
 * For tests and benchmarks of the runtime; not a real fin.
 */
#ifndef AEF_SYNTH_MODEL_H
#define AEF_SYNTH_MODEL_H

#include "aefin/rt/model.h"

#define AEF_SYNTH_NM 12
#define AEF_SYNTH_NA 4
#define AEF_SYNTH_NL 6
#define AEF_SYNTH_N (AEF_SYNTH_NM + AEF_SYNTH_NA)

typedef struct aef_synth {
    double M[AEF_SYNTH_N * AEF_SYNTH_N], C[AEF_SYNTH_N * AEF_SYNTH_N];
    double K[AEF_SYNTH_N * AEF_SYNTH_N], B[AEF_SYNTH_N * 2];
    double root_row[AEF_SYNTH_N], joint_c[AEF_SYNTH_N];
    double joint_k[1], joint_k_gap[1], joint_delta[1], joint_offset[1],
        joint_preload[1];
    double A0[AEF_SYNTH_NM * AEF_SYNTH_NM], A1[AEF_SYNTH_NM * AEF_SYNTH_NM];
    double A2[AEF_SYNTH_NM * AEF_SYNTH_NM];
    double D[AEF_SYNTH_NM * AEF_SYNTH_NL], E[AEF_SYNTH_NL * AEF_SYNTH_NM];
    double R[AEF_SYNTH_NL];
    aef_model_t model;
} aef_synth_t;

/* Build it; with_joint = 0 leaves the load link linear (spring in K). The
 * object must not be moved afterwards (model points into it). Returns
 * the status of aef_model_seal (the model is sealed). */
aef_status_t aef_synth_build(aef_synth_t *s, int with_joint);

/* A flight condition at which the model is stable: U (m/s), rho (kg/m^3). */
void aef_synth_condition(double *U, double *rho);

#endif /* AEF_SYNTH_MODEL_H */
