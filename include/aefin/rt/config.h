/*
 * aefin runtime: compile-time maxima.
 *
 * Every runtime object is sized by these constants, so it can be allocated
 * statically by the caller (`static aef_sim_t sim;`). Override any of them
 * on the compiler command line (e.g. -DAEF_MAX_MODES=20); the runtime and
 * everything that includes its headers must be built with the same values.
 * Init functions check the actual dimensions of a model against them and
 * return AEF_ERR_DIM when a model does not fit.
 */
#ifndef AEFIN_RT_CONFIG_H
#define AEFIN_RT_CONFIG_H

/* Structural (fin) modes in the modal block, nm. */
#ifndef AEF_MAX_MODES
#define AEF_MAX_MODES 12
#endif

/* Extra mechanical DOFs (actuator drive train), na. */
#ifndef AEF_MAX_EXTRA_DOFS
#define AEF_MAX_EXTRA_DOFS 4
#endif

/* Aerodynamic lag states of the minimum-state or Roger fit, nl. */
#ifndef AEF_MAX_LAGS
#define AEF_MAX_LAGS 6
#endif

/* Piecewise-linear joints (freeplay springs), nj. The integrator keeps one
 * discrete transition matrix per gap/contact combination, 2^nj of them:
 * memory grows as 2^AEF_MAX_JOINTS * AEF_MAX_STATES^2 * 8 bytes. */
#ifndef AEF_MAX_JOINTS
#define AEF_MAX_JOINTS 2
#endif

/* Inputs (generalized forces per unit input: actuator command torque,
 * external root moment, ...), nu. */
#ifndef AEF_MAX_INPUTS
#define AEF_MAX_INPUTS 2
#endif

/* Joint switches (gap <-> contact) located inside one integrator step; a
 * step needing more finishes in the last configuration and is counted. */
#ifndef AEF_MAX_SWITCHES_PER_STEP
#define AEF_MAX_SWITCHES_PER_STEP 4
#endif

/* Points of one LCO monitoring branch table. */
#ifndef AEF_MAX_LCO_POINTS
#define AEF_MAX_LCO_POINTS 64
#endif

/* Generalized coordinates n = nm + na. */
#define AEF_MAX_DOFS (AEF_MAX_MODES + AEF_MAX_EXTRA_DOFS)

/* First-order states: displacements, velocities, lag states. */
#define AEF_MAX_STATES (2 * AEF_MAX_DOFS + AEF_MAX_LAGS)

/* Gap/contact combinations of the joints. */
#define AEF_MAX_CONFIGS (1 << AEF_MAX_JOINTS)

#if AEF_MAX_MODES < 1 || AEF_MAX_EXTRA_DOFS < 0 || AEF_MAX_LAGS < 0 || \
    AEF_MAX_JOINTS < 0 || AEF_MAX_JOINTS > 8 || AEF_MAX_INPUTS < 0 ||     \
    AEF_MAX_LCO_POINTS < 2 || AEF_MAX_SWITCHES_PER_STEP < 1
#error "aefin: invalid compile-time maxima in aefin/rt/config.h"
#endif

#endif /* AEFIN_RT_CONFIG_H */
